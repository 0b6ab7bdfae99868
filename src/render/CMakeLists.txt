target_sources(passforge_lib PRIVATE
  camera.cpp
  embree_scene.cpp
  environment.cpp
  latlong_environment.cpp
  film.cpp
  final_gather.cpp
  pass_layout.cpp
  pass_registry.cpp
  pixel_renderer.cpp
  progress.cpp
  render_job.cpp
  render_stats.cpp
  render_scene.cpp
  tile_renderer.cpp
  uv_baker.cpp
)
pf_add_test(render_core_test render_core_test.cpp camera_test.cpp pass_registry_test.cpp)
pf_add_test(environment_test environment_test.cpp)
# Lights (one file per type) and their factory.
target_sources(passforge_lib PRIVATE
  lights/light_factory.cpp
  lights/light_common.cpp
  lights/area_light.cpp
  lights/point_light.cpp
  lights/spot_light.cpp
  lights/directional_light.cpp
  lights/rect_light.cpp
  lights/disc_light.cpp
  lights/sphere_light.cpp
  lights/user_light.cpp
)
pf_add_test(lights_test lights/lights_test.cpp)
pf_add_test(final_gather_test final_gather_test.cpp)
pf_add_test(uv_baker_test uv_baker_test.cpp)
