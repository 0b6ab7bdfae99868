# Fuzz targets (fuzz/README.md, docs/reliability.md). With PASSFORGE_FUZZ (clang) each is a
# libFuzzer binary; otherwise each is built with replay_main.cpp, a plain main that runs
# every file of its committed corpus, and CTest replays fuzz/corpus/<target> (seeds and
# every crash reproducer) so GCC builds, with or without sanitizers, check them too.
set(PF_FUZZ_TARGETS
  scene      pf_passes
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
