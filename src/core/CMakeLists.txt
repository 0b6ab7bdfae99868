target_sources(passforge_lib PRIVATE
  error.cpp
  sampler.cpp
  sampling.cpp
)
pf_add_test(core_test sampler_test.cpp box2i_test.cpp)
