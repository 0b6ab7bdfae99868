// Shared by the diff tests: a temp directory and a small passforge-like render.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "io/exr_writer.h"
#include "io/image_types.h"
#include "support/temp_dir.h"

namespace pf::difftest {

using TempDir = pf::test::TempDir;

// A deterministic value in [0, 1) per (layer seed, pixel, channel).
inline float hash01(uint32_t seed, uint32_t pixel, uint32_t channel) {
  uint32_t h = seed * 0x9E3779B9u ^ pixel * 0x85EBCA6Bu ^ channel * 0xC2B2AE35u;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return float(h >> 8) / float(1u << 24);
}

inline ImageLayer makeLayer(const std::string& name, std::vector<std::string> channels,
                            PassClass passClass, size_t pixels) {
  ImageLayer l;
  l.name = name;
  l.channels = std::move(channels);
  l.type = PixelType::Float;
  l.passClass = passClass;
  l.pixels.assign(pixels * l.channels.size(), 0.f);
  return l;
}

inline ImageLayer* findLayer(RenderImage& image, const std::string& name) {
  for (ImageLayer& l : image.layers)
    if (l.name == name) return &l;
  return nullptr;
}

// Beauty RGB is the float sum diffuse + specular, as the renderer writes it.
inline void recomputeBeauty(RenderImage& image) {
  ImageLayer* beauty = findLayer(image, "beauty");
  const ImageLayer* diffuse = findLayer(image, "diffuse");
  const ImageLayer* specular = findLayer(image, "specular");
  const size_t n = size_t(image.dataWindow.width()) * size_t(image.dataWindow.height());
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) {
      float sum = 0.f;
      sum += diffuse->pixels[i * 3 + c];
      sum += specular->pixels[i * 3 + c];
      beauty->pixels[i * 4 + c] = sum;
    }
}

// beauty, diffuse, specular (lighting), occlusion (utility), depth, N, P, uv,
// instance_id (data) over a width x height frame whose data window starts at (dx, dy).
inline RenderImage makeRender(int width = 32, int height = 24, int dx = 0, int dy = 0,
                              int fullWidth = 0, int fullHeight = 0) {
  RenderImage image;
  image.displayWindow = Box2i::fromOriginSize(0, 0, fullWidth ? fullWidth : width + dx,
                                              fullHeight ? fullHeight : height + dy);
  image.dataWindow = Box2i::fromOriginSize(dx, dy, width, height);
  image.colorInteropId = "lin_ap1_scene";
  const size_t n = size_t(width) * size_t(height);
  image.layers.push_back(makeLayer("beauty", {"R", "G", "B", "A"}, PassClass::Beauty, n));
  image.layers.push_back(makeLayer("diffuse", {"R", "G", "B"}, PassClass::Lighting, n));
  image.layers.push_back(makeLayer("specular", {"R", "G", "B"}, PassClass::Lighting, n));
  image.layers.push_back(makeLayer("occlusion", {"R", "G", "B", "A"}, PassClass::Utility, n));
  image.layers.push_back(makeLayer("depth", {"Z"}, PassClass::Data, n));
  image.layers.push_back(makeLayer("N", {"X", "Y", "Z"}, PassClass::Data, n));
  image.layers.push_back(makeLayer("P", {"X", "Y", "Z"}, PassClass::Data, n));
  image.layers.push_back(makeLayer("uv", {"U", "V"}, PassClass::Data, n));
  image.layers.push_back(makeLayer("instance_id", {"id"}, PassClass::Data, n));
  for (size_t i = 0; i < n; ++i) {
    const uint32_t p = uint32_t(i);
    const float x = float(i % size_t(width)), y = float(i / size_t(width));
    for (uint32_t c = 0; c < 3; ++c) {
      findLayer(image, "diffuse")->pixels[i * 3 + c] = 0.2f + 0.5f * hash01(1, p, c);
      findLayer(image, "specular")->pixels[i * 3 + c] = 0.05f * hash01(2, p, c);
    }
    findLayer(image, "beauty")->pixels[i * 4 + 3] = 1.f;
    for (uint32_t c = 0; c < 4; ++c)
      findLayer(image, "occlusion")->pixels[i * 4 + c] = c == 3 ? 1.f : hash01(3, p, 0);
    const float depth = 5.f + 10.f * hash01(4, p, 0);
    findLayer(image, "depth")->pixels[i] = depth;
    float nx = hash01(5, p, 0) - 0.5f, ny = hash01(5, p, 1) - 0.5f, nz = hash01(5, p, 2) + 0.1f;
    const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
    float* N = &findLayer(image, "N")->pixels[i * 3];
    N[0] = nx / len, N[1] = ny / len, N[2] = nz / len;
    float* P = &findLayer(image, "P")->pixels[i * 3];
    P[0] = 0.1f * x - 1.f, P[1] = 0.1f * y - 1.f, P[2] = -depth;
    float* uv = &findLayer(image, "uv")->pixels[i * 2];
    uv[0] = (x + 0.5f) / float(width), uv[1] = (y + 0.5f) / float(height);
    findLayer(image, "instance_id")->pixels[i] = std::floor(hash01(6, p, 0) * 5.f);
  }
  recomputeBeauty(image);
  image.metadata.strings["software"] = "passforge test";
  image.metadata.ints["passforge/spp"] = 16;
  return image;
}

// The value of a layer's channel at display-window pixel (x, y).
inline float& at(RenderImage& image, const std::string& layer, int x, int y, size_t channel) {
  ImageLayer* l = findLayer(image, layer);
  if (!l) throw std::runtime_error("no layer " + layer);
  const size_t i = size_t(y - image.dataWindow.minY) * size_t(image.dataWindow.width()) +
                   size_t(x - image.dataWindow.minX);
  return l->pixels[i * l->channels.size() + channel];
}

inline void write(const std::string& path, const RenderImage& image, bool multipart = false,
                  const std::string& compression = "zip") {
  ExrWriteOptions options;
  options.multipart = multipart;
  options.compression = compression;
  writeExr(path, image, options);
}

}  // namespace pf::difftest
