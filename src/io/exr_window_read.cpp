// Channels of several data windows read into one frame, a group of same-window channels at a
// time.
#include "io/exr_window_read.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "core/error.h"

namespace pf {
namespace {

const Box2i& windowOf(const ExrFile& file, const ChannelInfo& c) {
  if (c.part < 0 || c.part >= int(file.parts().size()))
    throw RuntimeError(fmt::format("EXR '{}' has no channel '{}'", file.path(), c.fullName));
  return file.parts()[size_t(c.part)].dataWindow;
}

}  // namespace

Box2i unionOfWindows(const ExrFile& file, const std::vector<const ChannelInfo*>& channels) {
  Box2i all{};
  for (const ChannelInfo* c : channels)
    if (c) all = unite(all, windowOf(file, *c));
  return all;
}

Box2i unionOfDataWindows(const ExrFile& file) {
  Box2i all{};
  for (const PartInfo& part : file.parts()) all = unite(all, part.dataWindow);
  return all;
}

void readChannelsInWindow(const ExrFile& file, const std::vector<const ChannelInfo*>& channels,
                          const Box2i& frame, int y0, int y1, std::vector<float>& out) {
  if (y0 < 0 || y1 > frame.height() || y0 > y1)
    throw RuntimeError(fmt::format("EXR '{}': rows {}-{} are outside the frame (0-{})", file.path(),
                                   y0, y1, frame.height()));
  // Slots per data window, in the order the windows first appear.
  std::vector<std::pair<Box2i, std::vector<size_t>>> groups;
  for (size_t i = 0; i < channels.size(); ++i) {
    if (!channels[i])
      throw RuntimeError(fmt::format("EXR '{}' has no channel '<null>'", file.path()));
    const Box2i& window = windowOf(file, *channels[i]);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& group) { return group.first == window; });
    if (g == groups.end()) {
      groups.push_back({window, {}});
      g = groups.end() - 1;
    }
    g->second.push_back(i);
  }
  const size_t n = channels.size();
  if (groups.size() == 1 && groups[0].first == frame) {
    file.readChannels(channels, y0, y1, out);  // the usual case: nothing to place
    return;
  }
  out.assign(size_t(frame.width()) * size_t(y1 - y0) * n, 0.f);
  const Box2i rows{frame.minX, frame.minY + y0, frame.maxX, frame.minY + y1};
  std::vector<const ChannelInfo*> group;
  std::vector<float> strip;
  for (const auto& [window, slots] : groups) {
    const Box2i overlap = intersect(rows, window);
    if (overlap.empty()) continue;
    group.clear();
    for (size_t slot : slots) group.push_back(channels[slot]);
    file.readChannels(group, overlap.minY - window.minY, overlap.maxY - window.minY, strip);
    const size_t k = slots.size();
    for (int y = overlap.minY; y < overlap.maxY; ++y)
      for (int x = overlap.minX; x < overlap.maxX; ++x) {
        const float* src =
            &strip[(size_t(y - overlap.minY) * size_t(window.width()) + size_t(x - window.minX)) *
                   k];
        float* dst =
            &out[(size_t(y - rows.minY) * size_t(frame.width()) + size_t(x - frame.minX)) * n];
        for (size_t s = 0; s < k; ++s) dst[slots[s]] = src[s];
      }
  }
}

}  // namespace pf
