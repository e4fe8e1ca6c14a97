add_subdirectory(mesh)
add_subdirectory(energies)
add_subdirectory(solvers)
add_subdirectory(scene)
