# Benchmarks: each prints its figures beside a baseline measured in the same
# run (bare Embree, oiiotool, idiff). Results go to bench/RESULTS.md.
add_library(passforge_bench_scenes STATIC bench_scenes.cpp)
target_link_libraries(passforge_bench_scenes PUBLIC pf_passes)

add_executable(primary_rays_bench primary_rays_bench.cpp)
target_link_libraries(primary_rays_bench PRIVATE passforge_bench_scenes)
target_compile_definitions(primary_rays_bench PRIVATE PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")

# Shading (3 lights, 16-sample area light) against bare Embree on the same camera and shadow rays.
add_executable(shading_bench shading_bench.cpp)
target_link_libraries(shading_bench PRIVATE passforge_bench_scenes)
target_compile_definitions(shading_bench PRIVATE PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")

add_executable(glossy_bench glossy_bench.cpp)
target_link_libraries(glossy_bench PRIVATE passforge_bench_scenes)
target_compile_definitions(glossy_bench PRIVATE PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")

add_executable(occlusion_bench occlusion_bench.cpp)
target_link_libraries(occlusion_bench PRIVATE passforge_bench_scenes)
target_compile_definitions(occlusion_bench PRIVATE PASSFORGE_SHARED_DIR="${PASSFORGE_SHARED_DIR}")

# passforge comp against the equivalent oiiotool command line: `cmake --build . --target bench_comp`
add_executable(comp_bench_input comp_bench_input.cpp)
target_link_libraries(comp_bench_input PRIVATE pf_comp)
add_custom_target(bench_comp
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/comp_vs_oiiotool.sh $<TARGET_FILE:passforge>
          $<TARGET_FILE:comp_bench_input> ${CMAKE_CURRENT_BINARY_DIR}/comp-bench
  DEPENDS passforge comp_bench_input
  USES_TERMINAL
  COMMENT "passforge comp vs oiiotool (1920x1080, 7 float passes)")

# passforge diff against idiff -a on two 1920x1080 12-layer EXRs: `cmake --build . --target bench_diff`
add_executable(diff_bench_input diff_bench_input.cpp)
target_link_libraries(diff_bench_input PRIVATE pf_diff)
add_custom_target(bench_diff
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diff_vs_idiff.sh $<TARGET_FILE:passforge>
          $<TARGET_FILE:diff_bench_input> ${CMAKE_CURRENT_BINARY_DIR}/diff-bench
  DEPENDS passforge diff_bench_input
  USES_TERMINAL
  COMMENT "passforge diff vs idiff -a (1920x1080, 12 float layers)")
