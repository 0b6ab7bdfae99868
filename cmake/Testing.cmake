# pf_add_test(NAME SOURCES...): a GoogleTest executable registered with CTest.
# Tests run from the repo root so relative paths like ../shared work.
function(pf_add_test name)
  if(NOT PASSFORGE_BUILD_TESTS)
    return()
  endif()
  find_package(GTest REQUIRED)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE passforge_lib passforge_test_support GTest::gtest
    GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}"
    PASSFORGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)
endfunction()
