// Scene build: how long a 1M-triangle OBJ takes from file to a traceable scene and what
// it costs in memory, against embree_limit's load+build of the same file in the same run;
// the same mesh with normals and uvs; and the ball instanced 10x (10M instanced
// triangles): build time, peak memory and a render. Each measurement runs in a fresh
// child process (this binary again with --one), so memory figures start from zero.
//
// usage: scene_build_bench [SHARED_DIR] [BUMPY_OBJ] [EMBREE_LIMIT]
#include <fmt/core.h>
#include <malloc.h>
#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "bench_scenes.h"
#include "render/render_job.h"
#include "render/render_stats.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

size_t residentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      size_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    std::getline(status, key);
  }
  return 0;
}

std::string run(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::array<char, 512> line{};
  std::string out;
  while (fgets(line.data(), static_cast<int>(line.size()), pipe.get())) out += line.data();
  return out;
}

// The ball with a normal and a uv per vertex (`f a/a/a`), written once next to it.
std::string withNormalsAndUvs(const std::string& bumpy) {
  const fs::path out = fs::temp_directory_path() / "passforge-bench-bumpy-1000x500-nuv.obj";
  if (fs::exists(out)) return out.string();
  std::ifstream in(bumpy);
  std::ofstream o(out.string() + ".tmp");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      float x = 0, y = 0, z = 0;
      std::sscanf(line.c_str(), "v %f %f %f", &x, &y, &z);
      const float len = std::sqrt(x * x + y * y + z * z);
      o << line << '\n';
      o << fmt::format("vn {:.6f} {:.6f} {:.6f}\n", x / len, y / len, z / len);
      o << fmt::format("vt {:.6f} {:.6f}\n", std::atan2(z, x) / 6.2831853f + 0.5f,
                       std::acos(y / len) / 3.1415927f);
    } else if (line.rfind("f ", 0) == 0) {
      unsigned a = 0, b = 0, c = 0;
      std::sscanf(line.c_str(), "f %u %u %u", &a, &b, &c);
      o << fmt::format("f {0}/{0}/{0} {1}/{1}/{1} {2}/{2}/{2}\n", a, b, c);
    } else {
      o << line << '\n';
    }
  }
  o.close();
  fs::rename(out.string() + ".tmp", out);
  return out.string();
}

// A one-quad OBJ, for what a build costs before its first triangle.
std::string writeOneQuadObj() {
  const fs::path out = fs::temp_directory_path() / "passforge-bench-one-quad.obj";
  std::ofstream(out) << "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 2 3 4\n";
  return out.string();
}

pf::SceneDesc ballScene(const std::string& obj, int copies) {
  pf::SceneDesc d;
  d.file = "bench:scene-build";
  d.options.width = 640;
  d.options.height = 360;
  d.options.samples = 1;
  d.camera.eye = pf::Vec3(0.f, 1.f, 6.f);
  d.camera.target = pf::Vec3(0.f, 1.f, 0.f);
  d.camera.fovDegrees = 40.f;
  pf::ObjectDesc ball;
  ball.name = "bumpy";
  ball.type = "mesh";
  ball.file = obj;
  d.objects = {ball};
  for (int i = 0; i < copies; ++i) {
    pf::InstanceDesc inst;
    inst.name = fmt::format("bumpy{}", i);
    inst.object = "bumpy";
    pf::Mat4 scale, translate;
    scale.setScale(0.35f);
    translate.setTranslation(pf::Vec3(-1.8f + 0.8f * static_cast<float>(i % 5),
                                      0.6f + 0.8f * static_cast<float>(i / 5), 0.f));
    inst.transform = copies == 1 ? scale : scale * translate;
    d.instances.push_back(inst);
  }
  pf::ShaderDesc ao{"ao", "mib_amb_occlusion", {}, {}};
  ao.params["samples"].value = pf::ParamValue::ofInteger(16);
  d.shaders = {ao};
  d.materials = {pf::MaterialDesc{"ao", "ao", "", {}}};
  for (pf::InstanceDesc& i : d.instances) i.material = "ao";
  d.outputs.passes = {"occlusion"};
  return d;
}

// One measurement in this process: prints "build S rss B peak B triangles N mesh B render S".
int measureOne(const std::string& obj, int copies, bool render) {
  const size_t rssBefore = residentBytes();
  const auto start = Clock::now();
  pf::SceneDesc desc = ballScene(obj, copies);
  pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());
  const double build = std::chrono::duration<double>(Clock::now() - start).count();
  malloc_trim(0);  // the OBJ parser's freed buffers would otherwise stay counted as resident
  const size_t rssAfter = residentBytes();
  const pf::TriangleMesh& m = built.scene->object(0).mesh;
  const size_t meshBytes =
      m.positions.capacity() * sizeof(pf::Vec3) + m.indices.capacity() * sizeof(uint32_t) +
      m.normals.capacity() * sizeof(pf::Vec3) + m.uvs.capacity() * sizeof(pf::Vec2) +
      m.tangents.capacity() * sizeof(pf::Vec3) + m.materialSlots.capacity() * sizeof(int);
  double renderSeconds = 0.0;
  if (render) {
    pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
    renderSeconds = r.stats.renderSeconds();
  }
  fmt::print("build {:.3f} rss {} peak {} triangles {} mesh {} render {:.3f} flattened {}\n", build,
             rssAfter - rssBefore, pf::peakResidentBytes(), m.triangleCount() * copies, meshBytes,
             renderSeconds, built.scene->embree().flattenedInstances());
  return 0;
}

struct One {
  double build = 0, render = 0;
  double rss = 0, peak = 0, mesh = 0;
  unsigned long long triangles = 0;
  int flattened = 0;
};

One childRun(const std::string& self, const std::string& obj, int copies, bool render) {
  const std::string out =
      run(fmt::format("'{}' --one '{}' {} {}", self, obj, copies, render ? 1 : 0));
  One r;
  if (std::sscanf(out.c_str(),
                  "build %lf rss %lf peak %lf triangles %llu mesh %lf render %lf "
                  "flattened %d",
                  &r.build, &r.rss, &r.peak, &r.triangles, &r.mesh, &r.render, &r.flattened) != 7)
    throw std::runtime_error("child run failed: " + out);
  return r;
}

double limitBuild(const std::string& limit, const std::string& obj) {
  const std::string out = run(fmt::format("'{}' 8 8 0 0 1 6 0 1 0 40 '{}:0.35:0:0:0'", limit, obj));
  unsigned long tris = 0;
  double build = 0;
  if (std::sscanf(out.c_str(), "triangles %lu load+build %lf", &tris, &build) != 2) return -1.0;
  return build;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "--one")
    return measureOne(argv[2], std::atoi(argv[3]), std::atoi(argv[4]) != 0);
  const std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  std::string bumpy = argc > 2 ? argv[2] : "";
  const std::string limit = argc > 3 ? argv[3] : PASSFORGE_EMBREE_LIMIT;
  if (bumpy.empty()) {
    bumpy = (fs::temp_directory_path() / "passforge-bench-bumpy-1000x500.obj").string();
    if (!fs::exists(bumpy) &&
        std::system(
            fmt::format("python3 '{}/scenes/gen_bumpy.py' 1000 500 '{}'", shared, bumpy).c_str()) !=
            0)
      return 1;
  }
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string nuv = withNormalsAndUvs(bumpy);
  const int repeats = 3;
  constexpr double kMiB = 1024.0 * 1024.0;

  fmt::print("scene build, {} (1M triangles), best of {} alternating, fresh process each\n", bumpy,
             repeats);
  One best, bestNuv;
  double bestLimit = 1e30;
  for (int i = 0; i < repeats; ++i) {
    One a = childRun(self, bumpy, 1, false);
    if (i == 0 || a.build < best.build) best = a;
    One b = childRun(self, nuv, 1, false);
    if (i == 0 || b.build < bestNuv.build) bestNuv = b;
    if (!limit.empty() && limit != "none") {
      const double l = limitBuild(limit, bumpy);
      if (l > 0) bestLimit = std::min(bestLimit, l);
    }
  }
  // What any scene costs, whatever its size (the Embree device, worker threads, the shader
  // tables): a one-quad OBJ's build. B/tri net is the rest, per triangle.
  const One fixed = childRun(self, writeOneQuadObj(), 1, false);
  auto row = [&](const char* what, const One& r) {
    const double tris = static_cast<double>(r.triangles);
    fmt::print("{:<34} {:>8.3f} {:>10.1f} {:>10.1f} {:>9.1f} {:>9.1f} {:>9.1f}\n", what, r.build,
               r.rss / kMiB, r.peak / kMiB, r.rss / tris, (r.rss - fixed.rss) / tris,
               r.mesh / tris);
  };
  fmt::print("{:<34} {:>8} {:>10} {:>10} {:>9} {:>9} {:>9}\n", "", "build s", "+RSS MiB",
             "peak MiB", "B/tri", "B/tri net", "ours B/t");
  row("1M triangles, positions only", best);
  row("1M triangles, normals + uvs", bestNuv);
  if (bestLimit < 1e30)
    fmt::print("{:<34} {:>8.3f}   (load+build, same file, ratio ours/limit {:.2f})\n",
               "embree_limit", bestLimit, best.build / bestLimit);
  fmt::print(
      "  flattened instances: {}; a one-quad OBJ's build: +RSS {:.1f} MiB (net = less that)\n",
      best.flattened, fixed.rss / kMiB);

  const One ten = childRun(self, bumpy, 10, true);
  fmt::print(
      "10 instances of the ball ({} instanced triangles): build {:.3f} s, +RSS {:.1f} MiB, "
      "peak {:.1f} MiB, {:.1f} B per instanced triangle, render 640x360 AO 16 probes {:.3f} s\n",
      ten.triangles, ten.build, ten.rss / kMiB, ten.peak / kMiB,
      ten.rss / static_cast<double>(ten.triangles), ten.render);
  return 0;
}
