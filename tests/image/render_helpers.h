// Shared by the image tests: render a scene given as JSON in-process and read
// pixels of its layers.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/sampler.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"

namespace pf::imagetest {

struct Rendered {
  SceneDesc desc;
  BuiltScene built;
  RenderJobResult result;

  const ImageLayer& layer(const std::string& name) const {
    for (const ImageLayer& l : result.image.layers)
      if (l.name == name) return l;
    throw std::runtime_error("no layer '" + name + "'");
  }
  // Channel `c` of pixel (x, y) of the full frame (the tests render whole frames).
  float at(const std::string& name, int x, int y, int c) const {
    const ImageLayer& l = layer(name);
    const size_t n = l.channels.size();
    return l.pixels[(static_cast<size_t>(y) * result.image.dataWindow.width() + x) * n + c];
  }
  Color rgb(const std::string& name, int x, int y) const {
    return Color(at(name, x, y, 0), at(name, x, y, 1), at(name, x, y, 2), 0.f);
  }
  int width() const { return result.image.dataWindow.width(); }
  int height() const { return result.image.dataWindow.height(); }

  // The camera ray of pixel sample `s` of pixel (x, y): the renderer jitters
  // camera samples inside the pixel with this pattern, so this is where that
  // sample really shaded.
  CameraRay cameraRay(int x, int y, uint32_t s = 0) const {
    const Vec2 j = sample2D(SampleKey::forPixel(x, y).with(SamplePurpose::PixelFilter), s);
    return built.scene->camera().generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
  }
};

// Builds and renders (2 threads) a parsed scene. Heap-allocated: the built
// scene may point into the desc, so the pair never moves.
inline std::unique_ptr<Rendered> render(SceneDesc desc) {
  auto r = std::make_unique<Rendered>();
  r->desc = std::move(desc);
  r->built = buildScene(r->desc, builtinShaders());
  r->result = renderBuiltScene(r->desc, r->built, RenderJobOptions{std::nullopt, 2, false, false});
  return r;
}

// The same for a scene given as JSON; relative paths resolve against `dir`.
inline std::unique_ptr<Rendered> render(const nlohmann::json& scene, const std::string& dir = ".") {
  return render(
      parseSceneText(scene.dump(), "image-test.json", dir, {}, builtinShaders(), builtinLights()));
}

// |actual - expected| <= rel * |expected| + abs.
inline ::testing::AssertionResult nearRel(double actual, double expected, double rel, double abs) {
  const double tol = rel * std::abs(expected) + abs;
  if (std::abs(actual - expected) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " vs expected " << expected << " (diff "
                                       << actual - expected << ", tolerance " << tol << ")";
}

}  // namespace pf::imagetest
