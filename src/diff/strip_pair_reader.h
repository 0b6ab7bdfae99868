// Reads the same rows of both files for the diff engine. Where a part of the new file stores
// those rows in the same bytes as the matching part of the reference (the same storage
// layout, equal stored chunks), its channels are copied from the decoded reference instead
// of being decoded a second time: equal bytes of an equal layout decode to equal values, so
// every figure the diff reports stays the same bit for bit (docs/diff.md, "Speed").
#pragma once

#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box2i.h"
#include "io/exr_reader.h"

namespace pf {

// Parts × strips whose stored chunks were compared, and how many were byte-identical.
struct StoredChunkCounts {
  uint64_t compared = 0, identical = 0;
};

class StripPairReader {
 public:
  // `compareChunks` false: decode both files everywhere (the reference behaviour, for tests).
  StripPairReader(const ExrFile& reference, const ExrFile& actual,
                  std::vector<const ChannelInfo*> referenceChannels,
                  std::vector<const ChannelInfo*> newChannels, const Box2i& frame,
                  bool compareChunks);

  // Rows [y0, y1) of the frame (relative to its top) of both channel lists, each as
  // readChannelsInWindow would read it. Safe to call from several threads at once; throws
  // RuntimeError as readChannelsInWindow.
  void read(int y0, int y1, std::vector<float>& referenceOut, std::vector<float>& newOut) const;

  StoredChunkCounts counts() const { return {compared_.load(), identical_.load()}; }

 private:
  // A part of the new file with the same storage layout as a part of the reference, and the
  // slots it could fill from the reference's values: (new slot, reference slot).
  struct PartPair {
    int referencePart = 0, newPart = 0;
    Box2i window;  // the parts' common data window
    std::vector<std::pair<size_t, size_t>> copies;
  };
  struct Scratch {
    std::vector<uint64_t> referenceSizes, newSizes;
    std::vector<uint8_t> referenceBytes, newBytes;
    std::vector<float> decoded;
    std::vector<const ChannelInfo*> decodeList;
    std::vector<size_t> decodeSlots;
    std::vector<uint8_t> copied;
  };

  bool storedAlike(const PartPair& pair, int y0, int y1, Scratch& scratch) const;

  const ExrFile& reference_;
  const ExrFile& actual_;
  std::vector<const ChannelInfo*> referenceChannels_, newChannels_;
  Box2i frame_;
  std::vector<PartPair> pairs_;
  mutable tbb::enumerable_thread_specific<Scratch> scratch_;
  mutable std::atomic<uint64_t> compared_{0}, identical_{0};
};

}  // namespace pf
