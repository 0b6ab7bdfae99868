include(${CMAKE_CURRENT_LIST_DIR}/GTestSuites.cmake)

# pf_add_test(NAME LINKS room-libraries... SOURCES files...): one GoogleTest executable per
# room, registered with CTest suite by suite (cmake/GTestSuites.cmake: one process per
# suite, not per case, since every process start costs ~0.5 s of dynamic loading). It links
# the room library it tests (which brings the rooms below it) and the shared test support.
# Tests run from the repo root so relative paths like ../shared work.
# Under PASSFORGE_SANITIZE, GCC 12 reports false -Wmaybe-uninitialized in libstdc++'s <regex>
# (std::function moves in _NFA::_M_insert_subexpr_*), which only tests include: tests build
# without that warning there; libraries and the Release build keep it.
function(pf_sanitized_test_options target)
  if(PASSFORGE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

function(pf_add_test name)
  if(NOT PASSFORGE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS;SOURCES")
  find_package(GTest REQUIRED)
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} passforge_test_support GTest::gtest
    GTest::gmock GTest::gtest_main)
  pf_sanitized_test_options(${name})
  # Only the tests that call libOpenImageIO themselves load it (passforge_test_support).
  target_link_options(${name} PRIVATE -Wl,--as-needed)
  # Test code compiles at -O1 in Release: about a third less compile time than -O3 for the
  # gtest-heavy sources, while the rooms they test keep the release optimization.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${name} PRIVATE
    PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}"
    PASSFORGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  pf_discover_gtest_suites(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()
