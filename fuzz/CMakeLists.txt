# Fuzz targets (fuzz/README.md, docs/reliability.md). With PASSFORGE_FUZZ (clang) each is a
# libFuzzer binary; otherwise each is built with replay_main.cpp, a plain main that runs
# every file of its committed corpus, and CTest replays fuzz/corpus/<target> (seeds and
# every crash reproducer) so GCC builds, with or without sanitizers, check them too.
set(PF_FUZZ_TARGETS
  scene      pf_shaders
  obj        pf_scene
  gltf       pf_scene
  recipe     pf_comp
  thresholds pf_diff
  exr        pf_io)

list(LENGTH PF_FUZZ_TARGETS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET PF_FUZZ_TARGETS ${i} name)
  list(GET PF_FUZZ_TARGETS ${j} room)
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzz.cpp)
  target_link_libraries(${target} PRIVATE ${room})
  # The EXR target also feeds each input to libOpenImageIO itself.
  if(name STREQUAL "exr")
    target_link_libraries(${target} PRIVATE PkgConfig::OIIO)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(PASSFORGE_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz_replay_${name} COMMAND ${target} ${corpus}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(fuzz_replay_${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs without a crash" LABELS fuzz-replay
      TIMEOUT 300)  # a reproducer of a hang fails by timeout
  endif()
endforeach()

# fuzz_python: the Python module's argument conversion (python/arguments.cpp, convert.cpp) with
# the interpreter embedded (pybind11/embed.h), for PASSFORGE_PYTHON as the module is built;
# numpy is needed at run time. Built whether or not the module is (the sanitized builds have
# PASSFORGE_BUILD_PYTHON=OFF: an ASan extension cannot load into the plain interpreter, but
# an ASan executable embedding it can). Skipped with a message without pybind11, the
# interpreter's development files or numpy.
set(PASSFORGE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the module is built for and tested with")
if(NOT TARGET pybind11::embed)
  set(Python_EXECUTABLE ${PASSFORGE_PYTHON})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(TARGET pybind11::embed)
  execute_process(COMMAND ${PASSFORGE_PYTHON} -c "import numpy"
                  RESULT_VARIABLE pf_fuzz_numpy_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT TARGET pybind11::embed OR pf_fuzz_numpy_missing)
  message(STATUS "fuzz_python is not built: it needs pybind11-dev, python3-dev and python3-numpy "
                 "for ${PASSFORGE_PYTHON}")
  return()
endif()
add_executable(fuzz_python python_fuzz.cpp ${CMAKE_SOURCE_DIR}/python/convert.cpp
               ${CMAKE_SOURCE_DIR}/python/arguments.cpp)
target_link_libraries(fuzz_python PRIVATE pf_core pybind11::embed)
target_include_directories(fuzz_python PRIVATE ${CMAKE_SOURCE_DIR})
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/python)
if(PASSFORGE_FUZZ)
  target_link_options(fuzz_python PRIVATE -fsanitize=fuzzer)
else()
  target_sources(fuzz_python PRIVATE replay_main.cpp)
  add_test(NAME fuzz_replay_python COMMAND fuzz_python ${corpus}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz_replay_python PROPERTIES
    PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs without a crash" LABELS fuzz-replay
    TIMEOUT 300)
endif()
