// Some channels of one image over a strip of rows, wherever each channel's values sit in
// memory: what the strip-by-strip consumers (diff metrics, downsampling) read.
#pragma once

#include <cstddef>
#include <vector>

namespace pf {

// value(c, i) = channel[c][i * stride[c]], pixel i = row * width + column.
struct StripChannels {
  std::vector<const float*> channel;
  std::vector<size_t> stride;  // in floats
};

// Channels `slots` of a buffer of `slotCount` interleaved floats a pixel.
inline StripChannels interleavedChannels(const float* pixels, size_t slotCount,
                                         const std::vector<size_t>& slots) {
  StripChannels v;
  for (size_t s : slots) {
    v.channel.push_back(pixels + s);
    v.stride.push_back(slotCount);
  }
  return v;
}

}  // namespace pf
