// The benchmark scenes, built as plain SceneDesc from ../shared.
#include "bench_scenes.h"

#include <sys/resource.h>

namespace pf::bench {

SceneDesc cornellBunny(const std::string& sharedDir, int width, int height, int samples) {
  SceneDesc d;
  d.file = "bench:cornell-bunny";
  d.directory = sharedDir;
  d.options.width = width;
  d.options.height = height;
  d.options.samples = samples;
  d.camera.eye = Vec3(0.f, 1.f, 3.9f);
  d.camera.target = Vec3(0.f, 1.f, 0.f);
  d.camera.fovDegrees = 38.f;

  ObjectDesc box;
  box.name = "cornell";
  box.type = "mesh";
  box.file = sharedDir + "/scenes/cornell/CornellBox-Original.obj";
  ObjectDesc bunny;
  bunny.name = "bunny";
  bunny.type = "mesh";
  bunny.file = sharedDir + "/scenes/bunny/bunny.obj";
  d.objects = {box, bunny};

  InstanceDesc boxInst;
  boxInst.name = "cornell";
  boxInst.object = "cornell";
  InstanceDesc bunnyInst;
  bunnyInst.name = "bunny";
  bunnyInst.object = "bunny";
  bunnyInst.label = 1;
  Mat4 scale, translate;
  scale.setScale(4.f);
  translate.setTranslation(Vec3(-0.25f, 0.13f, 0.25f));
  bunnyInst.transform = scale * translate;
  d.instances = {boxInst, bunnyInst};
  return d;
}

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace pf::bench
