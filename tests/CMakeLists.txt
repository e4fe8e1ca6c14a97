find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 binary per source layer keeps the binary count (and link time) low; ctest sees every TEST_CASE.
# Test files mirror the source tree: tests/mesh/topology.cpp tests src/mesh/topology.hpp, and so on.
function(bendlab_add_test_binary name)
  # catch_discover_tests cannot run a test whose name holds ';' (ctest splits it into two tests that match
  # nothing and "pass") or ']' (Catch reads a tag): refuse such names here instead of skipping them silently.
  foreach(source ${ARGN})
    file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"[^\"]*[];]")
    if(bad_names)
      message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}/${source}: a TEST_CASE name contains ';' or ']', which ctest "
                          "cannot run; rephrase it")
    endif()
  endforeach()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain bendlab_options)
  # The tests are run from their source directory so that data files are found by relative path.
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
endfunction()

add_subdirectory(mesh)
add_subdirectory(energies)
add_subdirectory(solvers)
add_subdirectory(scene)
add_subdirectory(study)
add_subdirectory(install)

# The calibration tables in docs/models.md are what `bendlab calibrate` prints now (scripts/calibration_tables
# regenerates them all; --check fails on a stale one).
add_test(NAME docs_calibration_tables_are_current
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/calibration_tables --check --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(docs_calibration_tables_are_current PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
add_subdirectory(cli)
