target_sources(passforge_lib PRIVATE
  error.cpp
  json_source.cpp
  sampler.cpp
  sampling.cpp
)
pf_add_test(core_test sampler_test.cpp json_source_test.cpp)
