# Read by ctest (a TEST_INCLUDE_FILE, after the Catch2-discovered tests of one binary; tests/CMakeLists.txt):
# labels the binary's test cases — `slow` for those tagged [slow], `fast` for every other one. Set here rather
# than at discovery so that the labels follow the binary's tags whenever ctest reads the tests, with no
# re-configure or re-discovery. The including file sets `test_binary` and `test_list` (the name of the variable
# in which the discovered file lists the binary's tests). Nothing happens while the binary is not built.
if(EXISTS "${test_binary}")
  execute_process(COMMAND "${test_binary}" "[slow]" --list-test-names-only
                  OUTPUT_VARIABLE slow_names RESULT_VARIABLE listing_status)
  # Catch2 2 exits with the number of tests listed; anything else is a failure to run the binary.
  if(NOT listing_status MATCHES "^[0-9]+$")
    message(WARNING "${test_binary} [slow] --list-test-names-only failed (${listing_status}): all labelled fast")
    set(slow_names "")
  endif()
  # Without the listing's last newline: an empty last element makes list(FIND) warn (policy CMP0007) under ctest.
  string(STRIP "${slow_names}" slow_names)
  string(REPLACE "\n" ";" slow_names "${slow_names}")
  # One label per test: ctest adds to LABELS rather than replacing them.
  foreach(test_name IN LISTS ${test_list})
    list(FIND slow_names "${test_name}" slow_index)  # not IN_LIST: ctest reads this file without policy CMP0057
    if(slow_index GREATER -1)
      set_tests_properties("${test_name}" PROPERTIES LABELS slow)
    else()
      set_tests_properties("${test_name}" PROPERTIES LABELS fast)
    endif()
  endforeach()
endif()
