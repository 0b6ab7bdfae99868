// A 48-frame turntable rendered as a sequence (the scene read and built once, each frame
// updated) against 48 times the render of one frame, and against reading and building
// the scene for every frame (what a shot costs without sequences). No files are written.
// Usage: sequence_bench [SCENE] [FRAMES]   (default examples/turntable.json, 48)
#include <fmt/core.h>

#include <chrono>
#include <string>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/frame_motion.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

pf::RenderJobOptions quietOptions() {
  pf::RenderJobOptions o;
  o.progress = false;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : PASSFORGE_SOURCE_DIR "/examples/turntable.json";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 48;
  const pf::ShaderRegistry& shaders = pf::builtinShaders();

  // One frame alone: load, build, render (the render time is the unit).
  auto t0 = Clock::now();
  pf::SceneFile single = pf::SceneFile::load(path, {}, shaders, pf::builtinLights());
  const double loadSeconds = since(t0);
  const int middle = single.stillFrame() + frames / 2;
  pf::SceneDesc desc = single.at(middle);
  auto t1 = Clock::now();
  pf::ShotBuilder alone(shaders);
  pf::BuiltScene built = alone.build(desc, pf::frameMotion(single, desc, true));
  const double buildSeconds = since(t1);
  auto t2 = Clock::now();
  pf::renderBuiltScene(desc, built, quietOptions());
  const double frameRender = since(t2);

  // The sequence: the file read once, the first frame built, later frames updated.
  auto s0 = Clock::now();
  pf::SceneFile shot = pf::SceneFile::load(path, {}, shaders, pf::builtinLights());
  pf::ShotBuilder builder(shaders);
  std::optional<pf::BuiltScene> scene;
  double renderSum = 0.0, updateSum = 0.0;
  for (int k = 0; k < frames; ++k) {
    pf::SceneDesc d = shot.at(shot.stillFrame() + k);
    auto u = Clock::now();
    const pf::FrameMotion motion = pf::frameMotion(shot, d, true);
    if (!scene)
      scene = builder.build(d, motion);
    else
      builder.update(*scene, d, motion, true);
    updateSum += since(u);
    auto r = Clock::now();
    pf::renderBuiltScene(d, *scene, quietOptions());
    renderSum += since(r);
  }
  const double sequence = since(s0);

  const double budget = 1.1 * frames * frameRender + loadSeconds + buildSeconds;
  const double naive = frames * (loadSeconds + buildSeconds) + renderSum;
  fmt::print("scene {} ({} frames)\n", path, frames);
  fmt::print("one frame alone: load {:.3f} s, build {:.3f} s, render {:.3f} s\n", loadSeconds,
             buildSeconds, frameRender);
  fmt::print(
      "sequence: {:.2f} s total = renders {:.2f} s + evaluate/update {:.3f} s "
      "(first build included) + other {:.3f} s\n",
      sequence, renderSum, updateSum, sequence - renderSum - updateSum);
  fmt::print(
      "{} x one frame's render: {:.2f} s; budget 1.1 x that + one load and build: {:.2f} s\n",
      frames, frames * frameRender, budget);
  fmt::print("sequence / ({} x render): {:.3f}   (goal <= 1.1 plus one load)\n", frames,
             sequence / (frames * frameRender));
  fmt::print("per-frame load + build instead: {:.2f} s ({:.1f}x the sequence's overhead)\n", naive,
             (naive - renderSum) / std::max(1e-9, sequence - renderSum));
  fmt::print("within the budget: {}\n", sequence <= budget ? "yes" : "no");
  return 0;
}
