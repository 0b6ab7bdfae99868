// Opens two EXRs, matches their layers, and runs the comparisons as jobs over the strips of
// both files (diff_job.h).
#include "diff/diff_engine.h"

#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <numeric>

#include "core/error.h"
#include "diff/cryptomatte_job.h"
#include "diff/diff_strips.h"
#include "diff/file_layout.h"
#include "diff/layer_job.h"
#include "diff/layer_match.h"
#include "diff/recombination_job.h"
#include "diff/strip_pair_reader.h"
#include "diff/verdict.h"
#include "io/exr_compression.h"
#include "io/exr_reader.h"

namespace pf {

namespace {

// Rows per strip: whole chunks of every part (a strip never decodes a chunk another strip
// also needs), about 4 MiB of floats for both files together so strips stay in cache.
int autoStripRows(const ExrFile& ref, const ExrFile& act, int width, size_t channels) {
  int chunk = 1;
  for (const ExrFile* f : {&ref, &act})
    for (const PartInfo& p : f->parts())
      chunk = std::max(chunk, p.tiled ? 64 : chunkRows(p.compression));
  const size_t rowBytes = std::max<size_t>(1, size_t(width) * channels * sizeof(float));
  const int fit = int(std::min<size_t>(256, (size_t(4) << 20) / rowBytes));
  return std::max(chunk, fit / chunk * chunk);
}

// The worse of the layers' and checks' statuses, and of what the metadata set already.
void settleStatus(DiffResult& result) {
  auto rank = [](DiffStatus s) {
    return s == DiffStatus::Fail ? 2 : s == DiffStatus::Warn ? 1 : 0;
  };
  auto worse = [&](DiffStatus a, DiffStatus b) { return rank(b) > rank(a) ? b : a; };
  for (const LayerResult& l : result.layers) result.status = worse(result.status, l.status);
  for (const RecombinationResult& r : result.recombination)
    if (r.checked) result.status = worse(result.status, r.residual.status);
}

struct PlannedJobs {
  DiffJobs jobs;
  DiffReads reads;
  bool scanIdentical = false;  // see StripRun
};

// The jobs in result order, and what they read: layers value by value, Cryptomatte types by
// name (their rank layers are not compared value by value), then the recombination check.
PlannedJobs planJobs(const ExrFile& ref, const ExrFile& act, const LayerMatching& matching,
                     const DiffThresholds& thresholds, const Box2i& frame, bool thumbnails,
                     DiffOutputs& out) {
  PlannedJobs planned;
  const std::vector<CryptomattePlan> cryptomattes = planCryptomatteComparisons(ref, act);
  std::vector<const LayerPair*> valueByValue;
  for (const LayerPair& pair : matching.pairs)
    if (!isCryptomatteRankLayer(cryptomattes, pair.reference->name)) valueByValue.push_back(&pair);
  planned.jobs = planLayerJobs(valueByValue, thresholds, frame, thumbnails, out);
  for (auto& job : planCryptomatteJobs(cryptomattes, thresholds, out.result))
    planned.jobs.push_back(std::move(job));
  ReadList &refList = planned.reads.reference, &newList = planned.reads.actual;
  for (auto& job : planned.jobs) job->plan(planned.reads);
  // Both lists hold the same channels in the same order so far: whole strips can be
  // scanned slot by slot unless the recombination check adds channels below.
  const bool slotsCorrespond = refList.channels.size() == newList.channels.size();
  if (thresholds.recombination.enabled)
    if (auto job = planRecombinationJob(planRecombination(ref), planRecombination(act),
                                        thresholds.recombination, out.result)) {
      job->plan(planned.reads);
      planned.jobs.push_back(std::move(job));
    }
  planned.scanIdentical = slotsCorrespond && refList.channels.size() == newList.channels.size();
  return planned;
}

}  // namespace

DiffOutputs runDiff(const DiffOptions& options, const DiffThresholds& thresholds) {
  DiffOutputs out;
  DiffResult& result = out.result;
  result.thresholdsSource = options.thresholdsSource;
  result.allowAddedLayers = thresholds.allowAddedLayers;
  result.reference.path = options.referencePath;
  result.actual.path = options.newPath;

  std::unique_ptr<ExrFile> ref, act;
  try {
    ref = ExrFile::open(options.referencePath);
    act = ExrFile::open(options.newPath);
  } catch (const RuntimeError& e) {
    result.readable = false;
    result.error = e.what();
    return out;
  }
  result.reference = summarize(*ref);
  result.actual = summarize(*act);
  if (ref->parts().empty() || act->parts().empty()) {
    result.readable = false;
    result.error = fmt::format("{} has no parts", ref->parts().empty() ? ref->path() : act->path());
    return out;
  }
  const DiffFrame window = frameOf(*ref);

  // Layout: windows, then layers by name.
  LayoutReport& layout = result.layout;
  compareFrames(*ref, *act, layout);
  LayerMatching matching = matchLayers(ref->layers(), act->layers());
  layout.missingLayers = matching.missing;
  layout.addedLayers = matching.added;
  layout.channelMismatches = matching.channelMismatches;

  result.metadata = compareFileMetadata(*ref, *act, thresholds.metadata);
  for (const MetadataDifference& d : result.metadata)
    if (d.failing) result.status = DiffStatus::Fail;
  if (!layout.sizeMatch) return out;

  const int width = window.dataWindow.width(), height = window.dataWindow.height();
  if (options.thumbnails)
    out.thumbnailGeometry = thumbnailGeometry(width, height, options.thumbnailSize);
  if (options.differenceImage) out.difference = emptyDifferenceImage(window, *ref, *act);
  // The layer jobs refer to `matching`'s pairs, which outlive them.
  PlannedJobs planned =
      planJobs(*ref, *act, matching, thresholds, window.dataWindow, options.thumbnails, out);
  const DiffReads& reads = planned.reads;

  StripRun run;
  run.frame = window.dataWindow;
  run.scanIdentical = planned.scanIdentical;
  run.progress = options.progress;
  run.onProgress = options.onProgress;
  // Strips: each box of a thumbnail must lie in one strip.
  run.stripRows =
      options.stripRows > 0
          ? options.stripRows
          : autoStripRows(*ref, *act, width,
                          reads.reference.channels.size() + reads.actual.channels.size());
  if (options.thumbnails)  // whole chunks and whole thumbnail boxes
    run.stripRows = std::lcm(run.stripRows, out.thumbnailGeometry.factor);
  const StripPairReader reader(*ref, *act, reads.reference.channels, reads.actual.channels,
                               window.dataWindow, options.compareStoredChunks);
  try {
    runDiffJobs(planned.jobs, reads, reader, run, result);
  } catch (const RuntimeError& e) {
    result.readable = false;
    result.error = e.what();
    return out;
  }

  settleStatus(result);
  out.storedChunks = reader.counts();
  if (out.storedChunks.compared > 0)
    result.storedChunkNote =
        fmt::format("{} of {} part strips stored byte-identically in both files: decoded once",
                    out.storedChunks.identical, out.storedChunks.compared);
  for (const ExrFile* file : {ref.get(), act.get()})
    for (std::string& note : describeReadFallbacks(*file))
      result.fastPathNotes.push_back(std::move(note));
  return out;
}

}  // namespace pf
