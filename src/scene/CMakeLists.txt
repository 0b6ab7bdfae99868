# scene: JSON, OBJ/MTL and glTF into SceneDesc, plain data checked against the parameter tables.
pf_add_room(scene ROOMS shading io core
  LIBS Imath::Imath TBB::tbb TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader fmt::fmt
       nlohmann_json::nlohmann_json
  SOURCES
  gltf_file.cpp
  gltf_json.cpp
  gltf_scene.cpp
  obj_fast_reader.cpp
  obj_fast_syntax.cpp
  obj_loader.cpp
  obj_materials.cpp
  obj_tinyobj_reader.cpp
  object_types.cpp
  primitives.cpp
  scene_animation.cpp
  scene_file.cpp
  frame_motion.cpp
  scene_parser.cpp
  shader_params_parser.cpp
)
# Its numbers and quad splits must round as tinyobjloader's (compiled without contraction).
set_source_files_properties(obj_fast_reader.cpp obj_fast_syntax.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The parser tests read scenes against the built-in shader tables (passes links scene).
pf_add_test(scene_test LINKS pf_shaders SOURCES scene_parser_test.cpp obj_loader_test.cpp obj_fast_reader_test.cpp gltf_file_test.cpp
  scene_animation_test.cpp)
