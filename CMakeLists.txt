cmake_minimum_required(VERSION 3.25)
project(passforge VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every static library is position-independent, so the Python module (python/) can link them.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PASSFORGE_BUILD_TESTS "Build the test suite" ON)
option(PASSFORGE_BUILD_BENCH "Build the benchmarks" ON)
option(PASSFORGE_WERROR "Treat warnings as errors" OFF)
option(PASSFORGE_BUILD_PYTHON "Build the Python module when pybind11 is found (docs/python.md)" ON)
# Sanitizers for every target, e.g. -DPASSFORGE_SANITIZE=address,undefined (scripts/test-sanitized.sh,
# docs/reliability.md). Undefined behaviour aborts instead of printing and going on, so it fails tests.
set(PASSFORGE_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
option(PASSFORGE_FUZZ "Build the fuzz targets with libFuzzer (clang only; fuzz/README.md)" OFF)

include(cmake/Dependencies.cmake)

add_compile_options(-Wall -Wextra)
# gold links the ~50 executables several times faster than GNU ld's default bfd
# (passforge: 0.2 s against 1.7 s of CPU), which matters on CI's two cores.
option(PASSFORGE_GOLD_LINKER "Link with gold when the toolchain has it" ON)
if(PASSFORGE_GOLD_LINKER)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold PASSFORGE_HAS_GOLD)
  if(PASSFORGE_HAS_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()
# GCC 12 reports a false -Wrestrict in std::string operator+ at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# clang's -Wmissing-braces wants extra braces around OpenEXRCore's union members (exr_attr_v2i_t)
# where GCC wants none; GCC's -Wall keeps checking the rest.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-Wno-missing-braces)
endif()
if(PASSFORGE_WERROR)
  add_compile_options(-Werror)
endif()
if(PASSFORGE_SANITIZE)
  add_compile_options(-fsanitize=${PASSFORGE_SANITIZE} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${PASSFORGE_SANITIZE})
endif()
if(PASSFORGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PASSFORGE_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every library gets coverage instrumentation; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Where the read-only shared data lives (scenes, textures, envmaps).
set(PASSFORGE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared test data")

if(PASSFORGE_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# One static library per room, linked in one direction (cmake/Rooms.cmake, docs/architecture.md).
include(cmake/Rooms.cmake)
include(cmake/Testing.cmake)

add_subdirectory(src/core)
add_subdirectory(passes)
add_subdirectory(src/io)
add_subdirectory(src/shading)
add_subdirectory(src/scene)
add_subdirectory(src/merge)
add_subdirectory(src/render)
add_subdirectory(shaders)
add_subdirectory(src/comp)
add_subdirectory(src/diff)
add_subdirectory(src/farm)

if(PASSFORGE_BUILD_TESTS)
  # Test-only shaders and scenes shared by the tests of several rooms.
  add_library(passforge_test_support STATIC tests/support/test_shaders.cpp)
  target_include_directories(passforge_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
  # Test code may call libOpenImageIO itself (reading files back, foreign files); test
  # executables link with --as-needed (cmake/Testing.cmake), so only those that do load it.
  target_link_libraries(passforge_test_support PUBLIC pf_scene PkgConfig::OIIO)
  target_compile_definitions(passforge_test_support PRIVATE
    PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")
endif()

add_subdirectory(src/cmd)
if(PASSFORGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(PASSFORGE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Fuzz targets: libFuzzer binaries with PASSFORGE_FUZZ, else corpus-replay tests (fuzz/README.md).
if(PASSFORGE_FUZZ OR PASSFORGE_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(PASSFORGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
