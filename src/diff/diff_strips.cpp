// The strip loop of a diff: read, scan, hand each strip to every job; merge in order.
#include "diff/diff_strips.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace pf {

void runDiffJobs(const DiffJobs& jobs, const DiffReads& reads, const StripPairReader& reader,
                 const StripRun& run, DiffResult& result) {
  const int width = run.frame.width(), height = run.frame.height();
  const int stripCount = height > 0 ? (height + run.stripRows - 1) / run.stripRows : 0;
  // partials[strip][job]
  std::vector<std::vector<std::unique_ptr<DiffPartial>>> partials(static_cast<size_t>(stripCount));
  const bool anythingToRead = !reads.reference.channels.empty() || !reads.actual.channels.empty();

  // Per-thread buffers, reused from strip to strip.
  struct Scratch {
    std::vector<float> ref, actual, job;
    std::vector<IdenticalStats> stats;
    std::vector<uint8_t> same;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;

  ProgressReporter progress("diff", size_t(std::max(height, 0)), run.progress, "rows");
  progress.setCallback(run.onProgress);
  auto processStrip = [&](int s) {
    const int y0 = s * run.stripRows, y1 = std::min(height, y0 + run.stripRows);
    struct Advance {  // however the strip ends
      ProgressReporter& p;
      size_t rows;
      ~Advance() { p.advance(rows); }
    } advance{progress, size_t(y1 - y0)};
    const int rows = y1 - y0;
    const size_t pixelCount = size_t(width) * size_t(rows);
    Scratch& local = scratch.local();
    reader.read(y0, y1, local.ref, local.actual);
    DiffStrip strip;
    strip.reference = local.ref.data();
    strip.actual = local.actual.data();
    strip.referenceSlots = reads.reference.channels.size();
    strip.actualSlots = reads.actual.channels.size();
    strip.row0 = y0;
    strip.geometry = {run.frame.minX, run.frame.minY + y0, width, rows};
    // One pass finds the channels that are bit-identical in this strip: their layers skip
    // the metrics.
    strip.scanned = run.scanIdentical && local.ref.size() == local.actual.size();
    if (strip.scanned) {
      scanStrip(local.ref.data(), local.actual.data(), pixelCount, strip.referenceSlots,
                local.stats, local.same);
      strip.same = local.same.data();
      strip.stats = local.stats.data();
    }
    strip.identical = strip.scanned && std::all_of(local.same.begin(), local.same.end(),
                                                   [](uint8_t v) { return v; });
    strip.scratch = &local.job;
    std::vector<std::unique_ptr<DiffPartial>>& mine = partials[size_t(s)];
    for (const auto& job : jobs) {
      mine.push_back(job->emptyPartial());
      job->accumulate(strip, *mine.back());
    }
  };
  if (anythingToRead) tbb::parallel_for(0, stripCount, processStrip);
  progress.finish();

  // Merge strips in order, so the figures do not depend on thread scheduling.
  for (size_t j = 0; j < jobs.size(); ++j) {
    std::unique_ptr<DiffPartial> total = jobs[j]->emptyPartial();
    for (const auto& strip : partials)
      if (j < strip.size()) jobs[j]->merge(*total, *strip[j]);
    jobs[j]->finish(*total, result);
  }
}

}  // namespace pf
