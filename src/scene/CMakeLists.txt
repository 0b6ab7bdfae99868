target_sources(passforge_lib PRIVATE
  obj_loader.cpp
  primitives.cpp
  scene_builder.cpp
  scene_parser.cpp
  shader_params_parser.cpp
)
pf_add_test(scene_parser_test scene_parser_test.cpp)
