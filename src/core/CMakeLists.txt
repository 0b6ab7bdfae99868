# core: math, the deterministic sampler, errors with locations, the located JSON reader,
# checked input files.
# Links no other room.
pf_add_room(core SOURCES
  error.cpp
  input_file.cpp
  json_source.cpp
  sampler.cpp
  sampling.cpp
)
pf_add_test(core_test LINKS pf_core SOURCES sampler_test.cpp json_source_test.cpp box2i_test.cpp
  input_file_test.cpp)
