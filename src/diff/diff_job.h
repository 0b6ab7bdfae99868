// The comparisons of a diff as jobs of one protocol: a layer compared value by value
// (layer_job.h), a Cryptomatte type compared by name (cryptomatte_job.h), the
// recombination check (recombination_job.h). runDiff plans them, runs them over the strips
// of both files (diff_strips.h) and lets each write what it found.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "diff/diff_result.h"
#include "diff/metrics.h"
#include "io/exr_reader.h"
#include "io/strip_channels.h"

namespace pf {

// The channels read from one file per strip, interleaved in slot order; a channel needed
// twice is read once.
struct ReadList {
  std::vector<const ChannelInfo*> channels;
  std::map<const ChannelInfo*, size_t> slots;
  size_t add(const ChannelInfo* c) {
    auto [it, inserted] = slots.emplace(c, channels.size());
    if (inserted) channels.push_back(c);
    return it->second;
  }
};

struct DiffReads {
  ReadList reference, actual;
};

// One strip of both files, as every job sees it.
struct DiffStrip {
  const float* reference = nullptr;  // reads.reference.channels.size() floats a pixel
  const float* actual = nullptr;     // reads.actual.channels.size() floats a pixel
  size_t referenceSlots = 0, actualSlots = 0;
  int row0 = 0;            // its first row, from the top of the frame
  StripGeometry geometry;  // display-window coordinates, the frame's width
  // When `scanned`, slot s holds the same bits in both files where same[s] is non-zero,
  // and stats[s] describes the reference's slot s; `identical`: every slot is the same.
  bool scanned = false, identical = false;
  const uint8_t* same = nullptr;
  const IdenticalStats* stats = nullptr;
  std::vector<float>* scratch = nullptr;  // this thread's, for one accumulate() at a time

  size_t pixelCount() const { return size_t(geometry.width) * size_t(geometry.rows); }
  StripChannels referenceChannels(const std::vector<size_t>& slots) const {
    return interleavedChannels(reference, referenceSlots, slots);
  }
  StripChannels actualChannels(const std::vector<size_t>& slots) const {
    return interleavedChannels(actual, actualSlots, slots);
  }
};

// What some strips added to one job's figures; each job knows its own kind.
class DiffPartial {
 public:
  virtual ~DiffPartial() = default;
};

class DiffJob {
 public:
  virtual ~DiffJob() = default;
  // Adds the channels the job reads to `reads`, once, before the strips.
  virtual void plan(DiffReads& reads) = 0;
  // Figures of no strip: what each strip adds to and the merge starts from.
  virtual std::unique_ptr<DiffPartial> emptyPartial() const = 0;
  // Adds one strip. Called for several strips at once, from several threads.
  virtual void accumulate(const DiffStrip& strip, DiffPartial& partial) const = 0;
  // Appends a later strip's figures: strips merge in order, so no figure depends on which
  // thread ran which strip.
  virtual void merge(DiffPartial& total, const DiffPartial& later) const = 0;
  // Writes the figures of every strip and their status into the job's place in `result`.
  virtual void finish(const DiffPartial& total, DiffResult& result) const = 0;
};

using DiffJobs = std::vector<std::unique_ptr<DiffJob>>;

}  // namespace pf
