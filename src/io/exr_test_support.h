// Shared by the EXR I/O tests: a temp directory and a small RenderImage with every pass kind.
#pragma once

#include <Imath/half.h>

#include <filesystem>
#include <random>
#include <string>

#include "io/image_types.h"
#include "support/temp_dir.h"

namespace pf::exr_test {

using TempDir = pf::test::TempDir;

// What a float becomes once stored as half.
inline float halfRounded(float v) {
  return float(Imath::half(v));
}

// A distinct value per layer, pixel and channel; most are not representable as half.
inline float sampleValue(int layer, size_t pixel, size_t channel) {
  return 0.1f * float(layer + 1) + 0.0137f * float(pixel) - 0.003f * float(channel);
}

inline ImageLayer makeLayer(int index, const std::string& name, std::vector<std::string> channels,
                            PixelType type, PassClass passClass, size_t pixelCount) {
  ImageLayer layer;
  layer.name = name;
  layer.channels = std::move(channels);
  layer.type = type;
  layer.passClass = passClass;
  layer.pixels.resize(pixelCount * layer.channels.size());
  for (size_t p = 0; p < pixelCount; ++p)
    for (size_t c = 0; c < layer.channels.size(); ++c)
      layer.pixels[p * layer.channels.size() + c] = sampleValue(index, p, c);
  return layer;
}

inline Mat4 testMatrix(float offset) {
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = offset + float(r * 4 + c) * 0.25f;
  return m;
}

// A 10x7 region at (3,2) of a 16x12 frame: half beauty and diffuse, float data passes.
inline RenderImage makeTestImage() {
  RenderImage image;
  image.displayWindow = Box2i::fromOriginSize(0, 0, 16, 12);
  image.dataWindow = Box2i::fromOriginSize(3, 2, 10, 7);
  image.colorInteropId = "lin_ap1_scene";
  const size_t n = size_t(image.dataWindow.width()) * size_t(image.dataWindow.height());
  image.layers.push_back(
      makeLayer(0, "beauty", {"R", "G", "B", "A"}, PixelType::Half, PassClass::Beauty, n));
  image.layers.push_back(
      makeLayer(1, "diffuse", {"R", "G", "B"}, PixelType::Half, PassClass::Lighting, n));
  image.layers.push_back(makeLayer(2, "depth", {"Z"}, PixelType::Float, PassClass::Data, n));
  image.layers.push_back(makeLayer(3, "N", {"X", "Y", "Z"}, PixelType::Float, PassClass::Data, n));
  // Asked for half on purpose: the writer keeps data passes float.
  image.layers.push_back(makeLayer(4, "instance_id", {"X"}, PixelType::Half, PassClass::Data, n));
  image.metadata.strings["software"] = "passforge test";
  image.metadata.ints["passforge/nonFinite"] = 2;
  image.metadata.floats["passforge/exposure"] = 1.5f;
  image.metadata.matrices["worldToCamera"] = testMatrix(1.f);
  image.metadata.matrices["worldToNDC"] = testMatrix(-2.f);
  return image;
}

}  // namespace pf::exr_test
