bendlab_add_test_binary(test_mesh
  topology.cpp
  validate.cpp
  generators.cpp
  quad_grid_detection.cpp
  obj_io.cpp
  vtk_writer.cpp
  curvature.cpp
  deformation_transfer.cpp
  unstructured.cpp
)
target_link_libraries(test_mesh PRIVATE bendlab_mesh)
