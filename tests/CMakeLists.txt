find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 binary per source layer keeps the binary count (and link time) low; ctest sees every TEST_CASE.
# Test files mirror the source tree: tests/mesh/topology.cpp tests src/mesh/topology.hpp, and so on.
#
# Labels: every test is `fast` or `slow`. `ctest -L fast` is the quick subset (every binary's quick cases; under
# 2 minutes at -j2 on a 2-core machine, README); `ctest -L slow` the rest. A TEST_CASE is slow when it carries the
# Catch2 tag [slow] (the rule of thumb: more than about 10 s on its own in a Release build on this loaded 2-core
# machine, measured with `test_x -d yes`); the tests added with add_test set their label where they are added.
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
  # Then, when ctest reads the tests, test_labels.cmake labels them (included after the discovered list, whose
  # names it reads from ${name}_TESTS), asking the binary for its [slow] cases each time.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(GENERATE OUTPUT ${labels_file} CONTENT
       "set(test_binary \"$<TARGET_FILE:${name}>\")\nset(test_list ${name}_TESTS)\n\
include(\"${PROJECT_SOURCE_DIR}/tests/test_labels.cmake\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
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
set_tests_properties(docs_calibration_tables_are_current PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive" LABELS slow)
add_subdirectory(cli)
