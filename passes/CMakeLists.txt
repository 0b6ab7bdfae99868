# passes: one file per shader; registry.cpp lists them explicitly.
pf_add_room(passes ROOMS render scene shading io core SOURCES
  registry.cpp
  illumination.cpp
  mib_illum_lambert.cpp
  mib_illum_phong.cpp
  mib_illum_ward.cpp
  mib_illum_ward_deriv.cpp
  mib_illum_cooktorr.cpp
  mib_illum_blinn.cpp
  texture_lookup.cpp
  glossy_sampling.cpp
  glossy_inputs.cpp
  mib_glossy_reflection.cpp
  mib_glossy_refraction.cpp
  passforge_environment.cpp
  passforge_emitter.cpp
  mib_amb_occlusion.cpp
  mib_fg_occlusion.cpp
  mib_bent_normal_env.cpp
)
# The occlusion probes' direction loop and the glossy disc offsets vectorize only when the
# compiler may evaluate both sides of a select and call sqrt without errno; neither changes
# a value (no FP traps are enabled, errno is never read). core/CMakeLists.txt does the same
# for the warps.
set_source_files_properties(mib_amb_occlusion.cpp glossy_sampling.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
pf_add_test(passes_test LINKS pf_passes SOURCES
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
