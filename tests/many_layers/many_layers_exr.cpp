// Writes an EXR of many small layers (issue #31: 10 000 layers of 16x16 RGB half are 16 MB),
// for the tests and measurements of commands that read every layer.
// Usage: many_layers_exr OUT.exr LAYERS [SIZE]: layers layer00000..., R, G, B half, zip.
#include <fmt/core.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/exr_strip_writer.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: many_layers_exr OUT.exr LAYERS [SIZE]\n");
    return 2;
  }
  const std::string out = argv[1];
  const int layers = std::atoi(argv[2]);
  const int size = argc > 3 ? std::atoi(argv[3]) : 16;
  if (layers < 1 || size < 1) return 2;
  pf::ExrStripSpec spec;
  spec.dataWindow = spec.displayWindow = pf::Box2i::fromOriginSize(0, 0, size, size);
  for (int l = 0; l < layers; ++l)
    for (const char* c : {"R", "G", "B"}) {
      spec.channelNames.push_back(fmt::format("layer{:05}.{}", l, c));
      spec.channelTypes.push_back(pf::PixelType::Half);
    }
  const size_t channels = spec.channelNames.size();
  pf::ExrStripWriter writer(out, spec);
  std::vector<float> row(size_t(size) * channels);
  for (int y = 0; y < size; ++y) {
    // Hashed values: every thumbnail has something to show, and zip cannot shrink the file
    // (10 000 layers of 16x16 are 16 MB, as a real render's would be).
    for (int x = 0; x < size; ++x)
      for (size_t c = 0; c < channels; ++c) {
        uint32_t h = uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^ uint32_t(c) * 83492791u;
        h ^= h >> 13;
        h *= 0x5bd1e995u;
        h ^= h >> 15;
        row[size_t(x) * channels + c] = float(h & 0xffff) / 65536.f;
      }
    writer.writeRows(y, y + 1, row.data());
  }
  writer.commit();
  return 0;
}
