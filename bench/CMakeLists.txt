# Benchmarks: each prints its figures beside a baseline measured in the same
# run (bare Embree, oiiotool, idiff). Results go to bench/RESULTS.md.

# JsonSource on a one-line and a pretty-printed scene of 200 000 instances: parse, index and
# locate every value, against the old per-lookup column count (docs/reliability.md).
add_executable(json_locate_bench json_locate_bench.cpp)
target_link_libraries(json_locate_bench PRIVATE pf_core)

# The 2D sampler in ns per point: the textbook form against the fast one (bit-identical).
add_executable(sampler_bench sampler_bench.cpp)
target_link_libraries(sampler_bench PRIVATE pf_core)

add_library(passforge_bench_scenes STATIC bench_scenes.cpp ray_replay.cpp)
target_link_libraries(passforge_bench_scenes PUBLIC pf_shaders)

# A render bench: links the shared bench scenes and reads ../shared.
function(pf_add_render_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE passforge_bench_scenes)
  target_compile_definitions(${name} PRIVATE PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")
endfunction()

pf_add_render_bench(primary_rays_bench)
# Shading (3 lights, 16-sample area light) against bare Embree on the same camera and shadow rays.
pf_add_render_bench(shading_bench)
pf_add_render_bench(glossy_bench)
pf_add_render_bench(occlusion_bench)
# A 1M-triangle OBJ to a traceable scene (time, bytes per triangle) against embree_limit's
# load+build; the ball instanced 10x (docs/performance.md).
pf_add_render_bench(scene_build_bench)
# The independent bare-Embree loop in ../shared/tools/embree_limit, the speed of light the
# occlusion bench reports against; built with its own flags (it is not our code).
set(PASSFORGE_EMBREE_LIMIT_SOURCE "${PASSFORGE_SHARED_DIR}/tools/embree_limit/main.cpp")
if(EXISTS "${PASSFORGE_EMBREE_LIMIT_SOURCE}")
  add_executable(embree_limit "${PASSFORGE_EMBREE_LIMIT_SOURCE}")
  target_link_libraries(embree_limit PRIVATE embree TBB::tbb)
  target_compile_options(embree_limit PRIVATE -O3 -march=native -w)
  foreach(bench occlusion_bench scene_build_bench)
    add_dependencies(${bench} embree_limit)
    target_compile_definitions(${bench} PRIVATE PASSFORGE_EMBREE_LIMIT="$<TARGET_FILE:embree_limit>")
  endforeach()
else()
  target_compile_definitions(occlusion_bench PRIVATE PASSFORGE_EMBREE_LIMIT="")
  target_compile_definitions(scene_build_bench PRIVATE PASSFORGE_EMBREE_LIMIT="")
endif()
# A 48-frame turntable as a sequence against 48 single-frame renders (docs/cli.md, Sequences).
pf_add_render_bench(sequence_bench)
target_compile_definitions(sequence_bench PRIVATE PASSFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A bench against a reference tool: INPUT writes the input files, SCRIPT times passforge and
# the tool on them (`cmake --build . --target NAME`).
function(pf_add_tool_bench name input library script comment)
  add_executable(${input} ${input}.cpp)
  target_link_libraries(${input} PRIVATE ${library})
  add_custom_target(${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:passforge>
            $<TARGET_FILE:${input}> ${CMAKE_CURRENT_BINARY_DIR}/${name}-data
    DEPENDS passforge ${input}
    USES_TERMINAL
    COMMENT "${comment}")
endfunction()

pf_add_tool_bench(bench_comp comp_bench_input pf_comp comp_vs_oiiotool.sh
                  "passforge comp vs oiiotool (1920x1080, 7 float passes)")
pf_add_tool_bench(bench_diff diff_bench_input pf_diff diff_vs_idiff.sh
                  "passforge diff vs idiff -a (1920x1080, 12 float layers)")

# The equal-noise race against Blender 3.4 Cycles (issue 14): the occlusion scene at 640x360,
# Cycles 64 spp (CPU, 2 threads, AO pass) against the cheapest passforge setting that
# reaches its noise, wall time from process start to file written. Not a test: about 2
# minutes of Blender plus a cached converged passforge render; exits 77 without Blender.
# `cmake --build . --target bench_ao_cycles`; set PASSFORGE_BENCH_BUMPY_OBJ to reuse a generated ball.
set(PASSFORGE_BENCH_BUMPY_OBJ "" CACHE FILEPATH
    "gen_bumpy.py 1000 500 OBJ for bench_ao_cycles (empty: generated into its work dir)")
add_custom_target(bench_ao_cycles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ao_vs_cycles.sh $<TARGET_FILE:passforge>
          ${PASSFORGE_SHARED_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ao_vs_cycles-data
          ${PASSFORGE_BENCH_BUMPY_OBJ}
  DEPENDS passforge
  USES_TERMINAL
  COMMENT "passforge occlusion vs Blender Cycles AO pass at equal noise (640x360)")

# Parsing an EXR header through OpenEXRCore (ExrFile::open's path) against OpenImageIO's
# ImageInput, alternately on one file (issue #14).
add_executable(exr_header_bench exr_header_bench.cpp)
target_link_libraries(exr_header_bench PRIVATE pf_io)
