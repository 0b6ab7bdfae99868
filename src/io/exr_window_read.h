// Reads channels of parts with different data windows into one frame: each channel in its
// own part's window, 0 outside it (the union rule of comp and diff, docs/exr-layout.md
// "Parts").
#pragma once

#include <algorithm>
#include <vector>

#include "core/box2i.h"
#include "io/exr_reader.h"

namespace pf {

// The smallest box holding both; an empty box adds nothing.
inline Box2i unite(const Box2i& a, const Box2i& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.minX, b.minX), std::min(a.minY, b.minY), std::max(a.maxX, b.maxX),
          std::max(a.maxY, b.maxY)};
}

// Rows [y0, y1) of `frame` (relative to frame.minY) of `channels`, interleaved in the
// given order, 0 where a channel's part has no pixels. Throws RuntimeError as readChannels.
void readChannelsInWindow(const ExrFile& file, const std::vector<const ChannelInfo*>& channels,
                          const Box2i& frame, int y0, int y1, std::vector<float>& out);

// The union of the data windows of `channels`' parts (empty for no channels).
Box2i unionOfWindows(const ExrFile& file, const std::vector<const ChannelInfo*>& channels);

// The union of the data windows of every part of `file`.
Box2i unionOfDataWindows(const ExrFile& file);

}  // namespace pf
