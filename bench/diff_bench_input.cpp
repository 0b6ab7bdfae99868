// Writes the diff benchmark's inputs: two passforge-style 1920x1080 float EXRs (zip) with
// 12 layers (beauty, seven lighting passes, depth, N, P, uv); beauty is the float sum of
// the lighting passes in order. Scenario "regression": in NEW, diffuse and specular carry
// fresh low-amplitude noise and a few fireflies (beauty follows), the other nine layers are
// unchanged. Scenario "all": every layer of NEW differs slightly from REF. Scenario "same":
// NEW is REF rendered again unchanged (byte-identical pixels). "multipart": one part per layer.
// Usage: diff_bench_input REF.exr NEW.exr [regression|all|same] [WIDTH HEIGHT] [multipart]
#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "io/exr_writer.h"

namespace {

const std::vector<std::string> kLighting = {"ambient",  "diffuse",           "specular",
                                            "indirect", "glossy_reflection", "glossy_refraction",
                                            "emission"};

// Deterministic noise in [0, 1) per (seed, pixel, channel).
float noise(uint32_t seed, uint32_t p, uint32_t c) {
  uint32_t h = seed * 0x9E3779B9u ^ p * 0x85EBCA6Bu ^ c * 0xC2B2AE35u;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return float(h >> 8) / float(1u << 24);
}

pf::ImageLayer layer(const std::string& name, std::vector<std::string> channels,
                     pf::PassClass passClass, size_t n) {
  pf::ImageLayer l{name, std::move(channels), pf::PixelType::Float, passClass, {}};
  l.pixels.assign(n * l.channels.size(), 0.f);
  return l;
}

// A render-like frame: smooth shading plus a little sampling noise (`seed` picks it).
pf::RenderImage makeFrame(int width, int height, uint32_t seed, bool perturbAll) {
  pf::RenderImage image;
  image.displayWindow = image.dataWindow = pf::Box2i::fromOriginSize(0, 0, width, height);
  image.colorInteropId = "lin_ap1_scene";
  const size_t n = size_t(width) * size_t(height);
  auto smooth = [&](size_t l, size_t p, size_t c) {
    const float x = float(p % size_t(width)) / float(width);
    const float y = float(p / size_t(width)) / float(height);
    return 0.05f + 0.4f * (0.5f + 0.5f * std::sin(6.f * x + 1.3f * float(l) + float(c))) *
                       (0.6f + 0.4f * std::cos(4.f * y * float(l + 1)));
  };
  image.layers.push_back(layer("beauty", {"R", "G", "B", "A"}, pf::PassClass::Beauty, n));
  for (size_t l = 0; l < kLighting.size(); ++l) {
    pf::ImageLayer pass = layer(kLighting[l], {"R", "G", "B"}, pf::PassClass::Lighting, n);
    // Only diffuse and specular are re-rendered in the regression scenario.
    const bool changes = perturbAll || kLighting[l] == "diffuse" || kLighting[l] == "specular";
    const uint32_t s = changes ? seed : 0;
    for (size_t p = 0; p < n; ++p)
      for (size_t c = 0; c < 3; ++c) {
        float v = smooth(l, p, c) *
                  (0.98f + 0.04f * noise(100 + s + uint32_t(l), uint32_t(p), uint32_t(c)));
        if (changes && s != 0 && noise(200 + s, uint32_t(p), 0) < 2e-5f) v += 4.f;  // fireflies
        pass.pixels[p * 3 + c] = v;
      }
    image.layers.push_back(std::move(pass));
  }
  for (size_t p = 0; p < n; ++p) {
    float* beauty = &image.layers[0].pixels[p * 4];
    for (size_t c = 0; c < 3; ++c) {
      float sum = 0.f;
      for (size_t l = 0; l < kLighting.size(); ++l) sum += image.layers[1 + l].pixels[p * 3 + c];
      beauty[c] = sum;
    }
    beauty[3] = 1.f;
  }
  pf::ImageLayer depth = layer("depth", {"Z"}, pf::PassClass::Data, n);
  pf::ImageLayer normal = layer("N", {"X", "Y", "Z"}, pf::PassClass::Data, n);
  pf::ImageLayer position = layer("P", {"X", "Y", "Z"}, pf::PassClass::Data, n);
  pf::ImageLayer uv = layer("uv", {"U", "V"}, pf::PassClass::Data, n);
  const float jitter = perturbAll ? 1e-6f * float(seed) : 0.f;
  for (size_t p = 0; p < n; ++p) {
    const float x = float(p % size_t(width)) / float(width);
    const float y = float(p / size_t(width)) / float(height);
    const float z = 2.f + smooth(9, p, 0) + jitter;
    depth.pixels[p] = z;
    float nx = smooth(10, p, 0) - 0.25f, ny = smooth(10, p, 1) - 0.25f, nz = 0.5f + jitter;
    const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
    normal.pixels[p * 3] = nx / len, normal.pixels[p * 3 + 1] = ny / len;
    normal.pixels[p * 3 + 2] = nz / len;
    position.pixels[p * 3] = (x - 0.5f) * z, position.pixels[p * 3 + 1] = (y - 0.5f) * z;
    position.pixels[p * 3 + 2] = -z;
    uv.pixels[p * 2] = x + jitter, uv.pixels[p * 2 + 1] = y;
  }
  image.layers.push_back(std::move(depth));
  image.layers.push_back(std::move(normal));
  image.layers.push_back(std::move(position));
  image.layers.push_back(std::move(uv));
  image.metadata.strings["software"] = "passforge diff benchmark input";
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool multipart = !args.empty() && args.back() == "multipart";
  if (multipart) args.pop_back();
  if (args.size() != 2 && args.size() != 3 && args.size() != 5) {
    fmt::print(stderr,
               "usage: {} REF.exr NEW.exr [regression|all|same] [WIDTH HEIGHT] [multipart]\n",
               argv[0]);
    return 2;
  }
  const std::string scenario = args.size() >= 3 ? args[2] : "regression";
  if (scenario != "regression" && scenario != "all" && scenario != "same") {
    fmt::print(stderr, "unknown scenario '{}' (regression, all or same)\n", scenario);
    return 2;
  }
  const int width = args.size() == 5 ? std::atoi(args[3].c_str()) : 1920;
  const int height = args.size() == 5 ? std::atoi(args[4].c_str()) : 1080;
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    fmt::print(stderr, "bad size {}x{}\n", width, height);
    return 2;
  }
  const bool all = scenario == "all";
  pf::ExrWriteOptions options;
  options.multipart = multipart;  // one part per layer, as Nuke writes them
  try {
    pf::writeExr(args[0], makeFrame(width, height, 1, all), options);
    pf::writeExr(args[1], makeFrame(width, height, scenario == "same" ? 1 : 2, all), options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
  return 0;
}
