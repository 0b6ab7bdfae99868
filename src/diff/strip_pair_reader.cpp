// Compares stored chunks before decoding: sizes first (from the chunk leaders, a few bytes
// each), bytes only when every size matches, so chunks that differ cost almost nothing.
#include "diff/strip_pair_reader.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <string_view>

#include "io/exr_window_read.h"

namespace pf {
namespace {

// The reference part stored as `newPart` is: the same index under the same name, else the
// only part with that name. -1 when there is none.
int matchingPart(const ExrFile& reference, const ExrFile& actual, int newPart) {
  const std::string& name = actual.parts()[size_t(newPart)].name;
  if (newPart < int(reference.parts().size()) && reference.parts()[size_t(newPart)].name == name)
    return newPart;
  int found = -1;
  for (size_t p = 0; p < reference.parts().size(); ++p)
    if (reference.parts()[p].name == name) {
      if (found >= 0) return -1;  // ambiguous
      found = int(p);
    }
  return found;
}

}  // namespace

StripPairReader::StripPairReader(const ExrFile& reference, const ExrFile& actual,
                                 std::vector<const ChannelInfo*> referenceChannels,
                                 std::vector<const ChannelInfo*> newChannels, const Box2i& frame,
                                 bool compareChunks)
    : reference_(reference),
      actual_(actual),
      referenceChannels_(std::move(referenceChannels)),
      newChannels_(std::move(newChannels)),
      frame_(frame) {
  if (!compareChunks) return;
  // Reference slots by (part, channel name), once: a search per channel was quadratic in
  // the channel count (30 000 channels: 4.5e8 name comparisons).
  std::map<std::pair<int, std::string_view>, size_t> referenceSlot;
  for (size_t r = 0; r < referenceChannels_.size(); ++r)
    if (const ChannelInfo* candidate = referenceChannels_[r])
      referenceSlot.emplace(std::pair<int, std::string_view>{candidate->part, candidate->fullName},
                            r);
  for (size_t slot = 0; slot < newChannels_.size(); ++slot) {
    const ChannelInfo* channel = newChannels_[slot];
    if (!channel || channel->part < 0 || channel->part >= int(actual.parts().size())) continue;
    auto pair = std::find_if(pairs_.begin(), pairs_.end(),
                             [&](const PartPair& p) { return p.newPart == channel->part; });
    if (pair == pairs_.end()) {
      const int referencePart = matchingPart(reference, actual, channel->part);
      if (referencePart < 0) continue;
      const std::string layout = actual.storageLayout(channel->part);
      if (layout.empty() || layout != reference.storageLayout(referencePart)) continue;
      const Box2i& window = actual.parts()[size_t(channel->part)].dataWindow;
      if (window != reference.parts()[size_t(referencePart)].dataWindow) continue;
      pairs_.push_back({referencePart, channel->part, window, {}});
      pair = pairs_.end() - 1;
    }
    // The same channel of the matching part, if the reference reads it too.
    const auto r = referenceSlot.find({pair->referencePart, channel->fullName});
    if (r != referenceSlot.end()) pair->copies.push_back({slot, r->second});
  }
  std::erase_if(pairs_, [](const PartPair& p) { return p.copies.empty(); });
}

bool StripPairReader::storedAlike(const PartPair& pair, int y0, int y1, Scratch& scratch) const {
  // The strip's rows in the parts' own coordinates; none: both read as 0 there.
  const int top = std::max(frame_.minY + y0, pair.window.minY) - pair.window.minY;
  const int bottom = std::min(frame_.minY + y1, pair.window.maxY) - pair.window.minY;
  if (top >= bottom) return true;
  ++compared_;
  if (!reference_.storedChunks(pair.referencePart, top, bottom, scratch.referenceSizes, nullptr) ||
      !actual_.storedChunks(pair.newPart, top, bottom, scratch.newSizes, nullptr) ||
      scratch.referenceSizes != scratch.newSizes)
    return false;
  if (!reference_.storedChunks(pair.referencePart, top, bottom, scratch.referenceSizes,
                               &scratch.referenceBytes) ||
      !actual_.storedChunks(pair.newPart, top, bottom, scratch.newSizes, &scratch.newBytes) ||
      scratch.referenceSizes != scratch.newSizes || scratch.referenceBytes != scratch.newBytes)
    return false;
  ++identical_;
  return true;
}

void StripPairReader::read(int y0, int y1, std::vector<float>& referenceOut,
                           std::vector<float>& newOut) const {
  readChannelsInWindow(reference_, referenceChannels_, frame_, y0, y1, referenceOut);
  if (pairs_.empty()) {
    readChannelsInWindow(actual_, newChannels_, frame_, y0, y1, newOut);
    return;
  }
  Scratch& scratch = scratch_.local();
  std::vector<uint8_t>& copied = scratch.copied;
  copied.assign(newChannels_.size(), 0);
  std::vector<std::pair<size_t, size_t>> copies;
  for (const PartPair& pair : pairs_)
    if (storedAlike(pair, y0, y1, scratch))
      for (const auto& c : pair.copies) {
        copies.push_back(c);
        copied[c.first] = 1;
      }
  if (copies.empty()) {
    readChannelsInWindow(actual_, newChannels_, frame_, y0, y1, newOut);
    return;
  }

  const size_t pixels = size_t(frame_.width()) * size_t(y1 - y0);
  const size_t referenceCount = referenceChannels_.size(), newCount = newChannels_.size();
  newOut.resize(pixels * newCount);
  // Decode only what was not copied, then place both.
  scratch.decodeList.clear();
  scratch.decodeSlots.clear();
  for (size_t slot = 0; slot < newCount; ++slot)
    if (!copied[slot]) {
      scratch.decodeList.push_back(newChannels_[slot]);
      scratch.decodeSlots.push_back(slot);
    }
  if (!scratch.decodeList.empty()) {
    readChannelsInWindow(actual_, scratch.decodeList, frame_, y0, y1, scratch.decoded);
    const size_t k = scratch.decodeSlots.size();
    for (size_t p = 0; p < pixels; ++p)
      for (size_t i = 0; i < k; ++i)
        newOut[p * newCount + scratch.decodeSlots[i]] = scratch.decoded[p * k + i];
  }
  for (size_t p = 0; p < pixels; ++p)
    for (const auto& [to, from] : copies)
      newOut[p * newCount + to] = referenceOut[p * referenceCount + from];
}

}  // namespace pf
