# shaders: one file per shader; registry.cpp lists them explicitly.
# Every non-test source here is a shader or a shader helper: globbed, so a new shader is its
# file plus its line in registry.cpp (docs/architecture.md, "Files to touch").
file(GLOB shader_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER shader_sources EXCLUDE REGEX "_test\\.cpp$")
pf_add_room(shaders ROOMS render scene shading io passes core LIBS fmt::fmt SOURCES ${shader_sources})
# The occlusion probes' direction loop and the glossy disc offsets vectorize only when the
# compiler may evaluate both sides of a select and call sqrt without errno; neither changes
# a value (no FP traps are enabled, errno is never read). core/CMakeLists.txt does the same
# for the warps.
set_source_files_properties(mib_amb_occlusion.cpp glossy_sampling.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
pf_add_test(shaders_test LINKS pf_shaders SOURCES
  emitter_test.cpp
  illumination_test.cpp
  shaders_doc_test.cpp
  texture_lookup_test.cpp
  glossy_reflection_test.cpp
  glossy_refraction_test.cpp
  glossy_sampling_test.cpp
  glossy_noise_test.cpp
  occlusion_test.cpp
  occlusion_image_test.cpp
)
