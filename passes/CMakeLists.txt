# One file per shader; registry.cpp lists them explicitly.
target_sources(passforge_lib PRIVATE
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
  mib_amb_occlusion.cpp
  mib_fg_occlusion.cpp
  mib_bent_normal_env.cpp
)
pf_add_test(illumination_test illumination_test.cpp shaders_doc_test.cpp)
pf_add_test(texture_test texture_lookup_test.cpp)
pf_add_test(glossy_test glossy_reflection_test.cpp glossy_refraction_test.cpp
  glossy_sampling_test.cpp)
pf_add_test(glossy_noise_test glossy_noise_test.cpp)
pf_add_test(occlusion_test occlusion_test.cpp)
pf_add_test(occlusion_image_test occlusion_image_test.cpp)
