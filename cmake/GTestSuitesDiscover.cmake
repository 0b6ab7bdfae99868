# Run after a GoogleTest executable is built (cmake/GTestSuites.cmake): lists its suites
# with --gtest_list_tests and writes CTEST_FILE, one add_test per suite.
# cmake -DTEST_EXECUTABLE=exe -DTEST_WORKING_DIR=dir -DTEST_PROPERTIES=list
#       -DTEST_DISCOVERY_TIMEOUT=s -DCTEST_FILE=out.cmake -P GTestSuitesDiscover.cmake
cmake_minimum_required(VERSION 3.25)

execute_process(
  COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests
  WORKING_DIRECTORY "${TEST_WORKING_DIR}"
  TIMEOUT ${TEST_DISCOVERY_TIMEOUT}
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${result}):\n${output}${errors}")
endif()

# Each argument in a bracket argument with more '=' than it contains, so any name survives.
function(pf_bracket value out)
  set(eq "=")
  while(value MATCHES "]${eq}]")
    string(APPEND eq "=")
  endwhile()
  set(${out} "[${eq}[${value}]${eq}]" PARENT_SCOPE)
endfunction()

# A suite line starts in column 0 and ends with '.', then optionally "  # TypeParam = ..."
# for typed suites; case lines are indented. Brackets and semicolons in the output (type
# names, parameter values) would upset CMake's list splitting: they are only in comments
# and case lines, which are not kept.
string(REPLACE "[" "_" output "${output}")
string(REPLACE "]" "_" output "${output}")
string(REPLACE ";" "_" output "${output}")
string(REPLACE "\n" ";" lines "${output}")
set(suites)
foreach(line IN LISTS lines)
  if(line MATCHES "^([^ #][^ ]*)\\.( +#.*)?$")
    list(APPEND suites "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(LENGTH suites count)
if(count EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests lists no suite:\n${output}")
endif()

pf_bracket("${TEST_EXECUTABLE}" exe)
pf_bracket("${TEST_WORKING_DIR}" dir)
set(props)
foreach(p IN LISTS TEST_PROPERTIES)
  pf_bracket("${p}" b)
  string(APPEND props " ${b}")
endforeach()
# Skipped only when every case of the suite skipped and none failed: CTest's
# SKIP_REGULAR_EXPRESSION wins over the exit code, so it must not match a run with failures
# (gtest prints the FAILED list after the SKIPPED one) or with passes.
set(all_skipped "\\[  PASSED  \\] 0 tests\\.\n\\[  SKIPPED \\] [0-9]+ tests?, listed below:\n(\\[  SKIPPED \\] [^\n]*\n)*(\n *YOU HAVE [0-9]+ DISABLED TESTS?\n\n)?$")
pf_bracket("${all_skipped}" skip)
set(script "")
foreach(suite IN LISTS suites)
  pf_bracket("${suite}" name)
  pf_bracket("--gtest_filter=${suite}.*" filter)
  string(APPEND script "add_test(${name} ${exe} ${filter})\n")
  string(APPEND script "set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${dir} "
                       "SKIP_REGULAR_EXPRESSION ${skip}${props})\n")
  if(suite MATCHES "^DISABLED_|/DISABLED_")
    string(APPEND script "set_tests_properties(${name} PROPERTIES DISABLED TRUE)\n")
  endif()
endforeach()
file(WRITE "${CTEST_FILE}" "${script}")
