# render: SceneDesc -> RenderScene (Embree), camera, lights, tiles, passes and the Film.
pf_add_room(render ROOMS scene shading io core SOURCES
  black_passes.cpp
  camera.cpp
  default_recipe.cpp
  embree_scene.cpp
  environment.cpp
  latlong_environment.cpp
  latlong_map.cpp
  film.cpp
  motion_vectors.cpp
  object_builders.cpp
  final_gather.cpp
  pass_layout.cpp
  pass_registry.cpp
  pixel_renderer.cpp
  render_job.cpp
  render_memory.cpp
  render_outputs.cpp
  render_stats.cpp
  render_scene.cpp
  scene_builder.cpp
  shot_render.cpp
  tile_merge.cpp
  tile_renderer.cpp
  uv_baker.cpp
  # Lights: one file per type (its table and light), the list of types, the factory.
  lights/light_registry.cpp
  lights/light_factory.cpp
  lights/light_bases.cpp
  lights/point_light.cpp
  lights/spot_light.cpp
  lights/directional_light.cpp
  lights/rect_light.cpp
  lights/disc_light.cpp
  lights/sphere_light.cpp
  lights/user_light.cpp
)
# The render tests use the built-in shaders, so they link passes (which links render).
pf_add_test(render_test LINKS pf_passes SOURCES
  embree_scene_test.cpp
  shot_render_test.cpp
  black_passes_test.cpp
  render_core_test.cpp
  camera_test.cpp
  object_builders_test.cpp
  pass_registry_test.cpp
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
