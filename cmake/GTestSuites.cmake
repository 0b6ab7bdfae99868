# pf_discover_gtest_suites(TARGET [WORKING_DIRECTORY dir] [DISCOVERY_TIMEOUT s]
#                          [PROPERTIES prop value...]): one CTest test per GoogleTest suite
# (`TARGET --gtest_filter=Suite.*`), listed after each build like gtest_discover_tests does
# (POST_BUILD, cmake/GTestSuitesDiscover.cmake). gtest_discover_tests registers one test per
# case, and every test is a process start: ~0.5 s each, almost all of it the dynamic loader
# relocating OpenImageIO's dependencies, about half of the suite's time for ~670 cases.
# Typed and parameterized suites keep their full names (Prefix/Suite/0); a failing case is
# named in its suite's output ("[  FAILED  ] Suite.Case").
function(pf_discover_gtest_suites target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "WORKING_DIRECTORY;DISCOVERY_TIMEOUT" "PROPERTIES")
  if(NOT arg_WORKING_DIRECTORY)
    set(arg_WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  if(NOT arg_DISCOVERY_TIMEOUT)
    set(arg_DISCOVERY_TIMEOUT 5)
  endif()
  set(tests_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake")
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites_include.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    BYPRODUCTS "${tests_file}"
    COMMAND "${CMAKE_COMMAND}"
            -D "TEST_EXECUTABLE=$<TARGET_FILE:${target}>"
            -D "TEST_WORKING_DIR=${arg_WORKING_DIRECTORY}"
            -D "TEST_PROPERTIES=${arg_PROPERTIES}"
            -D "TEST_DISCOVERY_TIMEOUT=${arg_DISCOVERY_TIMEOUT}"
            -D "CTEST_FILE=${tests_file}"
            -P "${PASSFORGE_GTEST_SUITES_SCRIPT}"
    VERBATIM)
  # Until the executable is built, CTest shows it as one failing TARGET_NOT_BUILT test, as
  # gtest_discover_tests does.
  file(WRITE "${include_file}"
    "if(EXISTS \"${tests_file}\")\n"
    "  include(\"${tests_file}\")\n"
    "else()\n"
    "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()
set(PASSFORGE_GTEST_SUITES_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/GTestSuitesDiscover.cmake")
