// Shared by the compositor tests: synthetic passforge renders and Blender-style files.
#pragma once

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "io/image_types.h"
#include "passes/default_recipe.h"
#include "support/temp_dir.h"

namespace pf::comp_test {

using TempDir = pf::test::TempDir;

inline const ImageLayer& layer(const RenderImage& image, const std::string& name) {
  for (const ImageLayer& l : image.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

// The lighting passes makePassforgeImage writes, in the renderer's summing order.
inline std::vector<std::string> lightingPasses() {
  return {"ambient", "diffuse", "specular", "indirect", "emission"};
}

// Beauty RGB as the renderer builds it: the float sum of the lighting passes in order
// (optionally one pass scaled by `factor`), alpha from beauty.
inline std::vector<float> beautySum(const RenderImage& image, const std::string& scaled = "",
                                    float factor = 1.f) {
  const size_t n = size_t(image.dataWindow.width()) * size_t(image.dataWindow.height());
  const std::vector<float>& beauty = layer(image, "beauty").pixels;
  std::vector<float> out(n * 4, 0.f);
  for (size_t p = 0; p < n; ++p) out[p * 4 + 3] = beauty.empty() ? 1.f : beauty[p * 4 + 3];
  for (const std::string& pass : lightingPasses()) {
    const std::vector<float>& px = layer(image, pass).pixels;
    const float f = pass == scaled ? factor : 1.f;
    for (size_t p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c) out[p * 4 + c] += px[p * 3 + c] * f;
  }
  return out;
}

// A passforge-style render: data window (2,1) in a (w+5)x(h+3) frame, five lighting passes,
// two light groups, occlusion, depth and normals, beauty = their float sum in order, and
// the metadata the renderer writes (including passforge/recipe).
inline RenderImage makePassforgeImage(int w, int h, PixelType colorType) {
  RenderImage image;
  image.displayWindow = Box2i::fromOriginSize(0, 0, w + 5, h + 3);
  image.dataWindow = Box2i::fromOriginSize(2, 1, w, h);
  image.colorInteropId = "lin_ap1_scene";
  const size_t n = size_t(w) * size_t(h);
  std::mt19937 random(1234);
  std::uniform_real_distribution<float> value(0.f, 1.7f);
  auto add = [&](const std::string& name, std::vector<std::string> channels, PixelType type,
                 PassClass passClass) {
    ImageLayer l{name, channels, type, passClass, {}};
    l.pixels.resize(n * channels.size());
    for (float& v : l.pixels) v = value(random);
    image.layers.push_back(std::move(l));
  };
  add("beauty", {"R", "G", "B", "A"}, colorType, PassClass::Beauty);
  for (const std::string& pass : lightingPasses())
    add(pass, {"R", "G", "B"}, colorType, PassClass::Lighting);
  add("diffuse_key", {"R", "G", "B"}, colorType, PassClass::LightGroup);
  add("diffuse_fill", {"R", "G", "B"}, colorType, PassClass::LightGroup);
  add("occlusion", {"R", "G", "B", "A"}, colorType, PassClass::Utility);
  add("depth", {"Z"}, PixelType::Float, PassClass::Data);
  add("N", {"X", "Y", "Z"}, PixelType::Float, PassClass::Data);
  ImageLayer& beauty = image.layers[0];
  for (float& a : beauty.pixels) a = std::min(a, 1.f);  // keep a sane alpha
  std::vector<float> sum = beautySum(image);
  for (size_t i = 0; i < sum.size(); ++i)
    if (i % 4 != 3) beauty.pixels[i] = sum[i];
  image.metadata.strings["software"] = "passforge test";
  image.metadata.strings["passforge/recipe"] = defaultRecipeJson(lightingPasses());
  image.metadata.ints["passforge/nonFinite"] = 3;
  Mat4 m;
  m[3][0] = 1.5f;
  image.metadata.matrices["worldToCamera"] = m;
  return image;
}

// Blender's naming: ViewLayer.Combined (RGBA), ViewLayer.DiffDir, ViewLayer.GlossDir (RGB)
// and ViewLayer.Depth (Z). blenderValue(l, p, c) is layer l's channel c at pixel p.
inline float blenderValue(int layer, int pixel, int channel) {
  return 0.0731f * float(layer + 1) + 0.00917f * float(pixel) + 0.1113f * float(channel);
}

inline void writeBlenderStyleExr(const std::string& path, int w, int h) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> layers = {
      {"ViewLayer.Combined", {"R", "G", "B", "A"}},
      {"ViewLayer.DiffDir", {"R", "G", "B"}},
      {"ViewLayer.GlossDir", {"R", "G", "B"}},
      {"ViewLayer.Depth", {"Z"}}};
  OIIO::ImageSpec spec(w, h, 0, OIIO::TypeFloat);
  spec.channelnames.clear();
  for (const auto& [name, channels] : layers)
    for (const std::string& c : channels) spec.channelnames.push_back(name + "." + c);
  spec.nchannels = int(spec.channelnames.size());
  spec.attribute("Software", "Blender 4.0");
  spec.attribute("compression", "zip");
  std::vector<float> pixels;
  for (int p = 0; p < w * h; ++p)
    for (size_t l = 0; l < layers.size(); ++l)
      for (size_t c = 0; c < layers[l].second.size(); ++c)
        pixels.push_back(blenderValue(int(l), p, int(c)));
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeFloat, pixels.data()) ||
      !out->close())
    throw std::runtime_error("cannot write " + path);
}

}  // namespace pf::comp_test
