bendlab_add_test_binary(test_study
  heavy_elastica.cpp
  sphere_cap_problem.cpp
  study_runner.cpp
)
target_link_libraries(test_study PRIVATE bendlab_study)

# The study's quick mode (issue 9): every model, small sizes; exit 1 when a model gives no finite error or when an
# error that theory says must fall with resolution does not (OUT/checks.txt lists every check).
add_test(NAME study_quick
         COMMAND bendlab study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/study_quick
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(study_quick PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive" TIMEOUT 600 LABELS slow)
