// Writes the compositor benchmark's input: a passforge-style float EXR (zip) with beauty,
// seven lighting passes and two data passes; beauty = the float sum of the seven in order.
// Usage: comp_bench_input OUT.exr [WIDTH HEIGHT [multipart]]
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/exr_writer.h"
#include "passes/default_recipe.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4 && argc != 5) {
    fmt::print(stderr, "usage: {} OUT.exr [WIDTH HEIGHT [multipart]]\n", argv[0]);
    return 2;
  }
  const int width = argc == 4 ? std::atoi(argv[2]) : 1920;
  const int height = argc == 4 ? std::atoi(argv[3]) : 1080;
  const std::vector<std::string> lighting = {"ambient",  "diffuse",           "specular",
                                             "indirect", "glossy_reflection", "glossy_refraction",
                                             "emission"};
  pf::RenderImage image;
  image.displayWindow = image.dataWindow = pf::Box2i::fromOriginSize(0, 0, width, height);
  image.colorInteropId = "lin_ap1_scene";
  const size_t n = size_t(width) * size_t(height);

  // Smooth, image-like content so zip compresses as it would on a render.
  auto value = [&](size_t layer, size_t p, size_t c) {
    const float x = float(p % width) / float(width), y = float(p / width) / float(height);
    return 0.05f + 0.4f * (0.5f + 0.5f * std::sin(6.f * x + 1.3f * float(layer) + float(c))) *
                       (0.6f + 0.4f * std::cos(4.f * y * float(layer + 1)));
  };
  pf::ImageLayer beauty{"beauty",
                        {"R", "G", "B", "A"},
                        pf::PixelType::Float,
                        pf::PassClass::Beauty,
                        std::vector<float>(n * 4, 0.f)};
  for (size_t p = 0; p < n; ++p) beauty.pixels[p * 4 + 3] = 1.f;
  image.layers.push_back(beauty);
  for (size_t l = 0; l < lighting.size(); ++l) {
    pf::ImageLayer pass{lighting[l],
                        {"R", "G", "B"},
                        pf::PixelType::Float,
                        pf::PassClass::Lighting,
                        std::vector<float>(n * 3)};
    for (size_t p = 0; p < n; ++p)
      for (size_t c = 0; c < 3; ++c) {
        pass.pixels[p * 3 + c] = value(l, p, c);
        image.layers[0].pixels[p * 4 + c] += pass.pixels[p * 3 + c];
      }
    image.layers.push_back(std::move(pass));
  }
  pf::ImageLayer depth{
      "depth", {"Z"}, pf::PixelType::Float, pf::PassClass::Data, std::vector<float>(n)};
  pf::ImageLayer normal{
      "N", {"X", "Y", "Z"}, pf::PixelType::Float, pf::PassClass::Data, std::vector<float>(n * 3)};
  for (size_t p = 0; p < n; ++p) {
    depth.pixels[p] = 2.f + value(9, p, 0);
    for (size_t c = 0; c < 3; ++c) normal.pixels[p * 3 + c] = value(10, p, c) * 2.f - 0.5f;
  }
  image.layers.push_back(std::move(depth));
  image.layers.push_back(std::move(normal));
  image.metadata.strings["software"] = "passforge comp benchmark input";
  image.metadata.strings["passforge/recipe"] = pf::defaultRecipeJson(lighting);
  try {
    pf::ExrWriteOptions options;
    options.multipart = argc == 5 && std::string(argv[4]) == "multipart";
    pf::writeExr(argv[1], image, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
  return 0;
}
