# The install and a downstream find_package(bendlab) build of examples/custom_energy (issue 6).
add_test(NAME install_and_build_downstream_custom_energy
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
set_tests_properties(install_and_build_downstream_custom_energy PROPERTIES TIMEOUT 900
                     ENVIRONMENT "OMP_WAIT_POLICY=passive" LABELS slow)
