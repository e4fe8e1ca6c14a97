# The tool's exit code and output: on bad input a clear message naming what is wrong, exit code 2
# (apps/bendlab/main.cpp), no crash; on good input exit 0 and the expected report.
function(bendlab_cli_test name exit message)
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:bendlab>;${ARGN}" -DEXIT=${exit} "-DMESSAGE=${message}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS fast)
endfunction()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
bendlab_cli_test(run_unknown_model 2 "energies\\[1\\]\\.model.*GH03.*GH\\+03" run ${dir}/bad_model.json --out ${out})
bendlab_cli_test(run_out_of_range 2 "material\\.poisson_ratio.*0\\.7" run ${dir}/bad_range.json --out ${out})
bendlab_cli_test(run_truncated_json 2 "not valid JSON" run ${dir}/truncated.json --out ${out})
bendlab_cli_test(run_missing_file 2 "cannot read the scene file" run ${dir}/no_such_scene.json --out ${out})
# The grid (thread) models on an OBJ: `bendlab energy` recognises make_rectangle's vertex layout (find_quad_grid).
foreach(model BHW94 EWS96 EB00 CK02)
  bendlab_cli_test(energy_grid_model_${model} 0 "model ${model}: energy [0-9]"
                   energy --model ${model} --rest ${dir}/grid_rest.obj --mesh ${dir}/grid_bent.obj)
endforeach()
# A scene without an equilibrium (a sheet that falls) ends unconverged, exit 1 — never "converged" with exit 0.
bendlab_cli_test(run_falling_sheet_not_converged 1 "status: (line-search-failed|iteration-limit)"
                 run ${dir}/falling_sheet.json --out ${out}/falling)
# The closing line names only the files the scene's `outputs` asked for (here no final.vtk).
bendlab_cli_test(run_names_written_files 0 "wrote [^\n]*/\\{rest\\.obj, final\\.obj, result\\.json\\}"
                 run ${dir}/clamped_disk_no_vtk.json --out ${out}/no_vtk)
# Hostile input and faults (issue 19): one test per case of hostile.py, each asserting the exit code, a message
# fragment and the state of the output directory afterwards. Each runs in seconds (label fast).
execute_process(COMMAND /usr/bin/python3 -c
                "import sys; sys.path.insert(0, '${dir}'); import hostile; print(';'.join(sorted(hostile.CASES)))"
                OUTPUT_VARIABLE hostile_cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE hostile_rc)
if(NOT hostile_rc EQUAL 0 OR hostile_cases STREQUAL "")
  message(FATAL_ERROR "tests/cli/hostile.py: cannot list its cases")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/hostile.py)
foreach(case ${hostile_cases})
  add_test(NAME cli_hostile_${case}
           COMMAND /usr/bin/python3 ${dir}/hostile.py --bendlab $<TARGET_FILE:bendlab> --work ${out}/hostile ${case})
  set_tests_properties(cli_hostile_${case} PROPERTIES LABELS fast SKIP_RETURN_CODE 77 TIMEOUT 120
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=1")
endforeach()
