# render: SceneDesc -> RenderScene (Embree), camera, lights, tiles and the Film.
file(GLOB light_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lights/*.cpp)
list(FILTER light_sources EXCLUDE REGEX "_test\\.cpp$")
pf_add_room(render ROOMS merge scene shading io passes core
  LIBS embree TBB::tbb passforge_oiio_util fmt::fmt
  SOURCES
  camera.cpp
  embree_scene.cpp
  environment.cpp
  latlong_environment.cpp
  latlong_map.cpp
  film.cpp
  motion_vectors.cpp
  object_builders.cpp
  final_gather.cpp
  pixel_renderer.cpp
  render_job.cpp
  render_memory.cpp
  render_outputs.cpp
  render_stats.cpp
  render_scene.cpp
  scene_builder.cpp
  shot_render.cpp
  tile_renderer.cpp
  uv_baker.cpp
  # Lights: one file per type (its table and light), the list of types, the factory; globbed
  # above, so a new type is its file plus its entry in lights/light_registry.cpp.
  ${light_sources}
)
# The render tests use the built-in shaders, so they link shaders (which links render).
pf_add_test(render_test LINKS pf_shaders SOURCES
  embree_scene_test.cpp
  shot_render_test.cpp
  render_core_test.cpp
  camera_test.cpp
  object_builders_test.cpp
  environment_test.cpp
  latlong_map_test.cpp
  lights/lights_test.cpp
  final_gather_test.cpp
  uv_baker_test.cpp
  trace_batch_test.cpp
)
# The area-light batch's distance/direction loops and the camera's ray batch vectorize only
# when GCC may evaluate both sides of a select and inline sqrt; neither flag changes a value.
set_source_files_properties(lights/light_bases.cpp camera.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
