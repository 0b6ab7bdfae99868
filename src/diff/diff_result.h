// What `passforge diff` found: plain data shared by the engine and the reports.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "diff/thresholds.h"
#include "io/image_types.h"

namespace pf {

enum class DiffStatus { Pass, Warn, Fail, Skipped };
const char* toString(DiffStatus s);

struct ChannelResult {
  std::string name;
  bool identical = true;  // every value bit-for-bit the same
  uint64_t compared = 0;  // value pairs where both are finite
  double maxAbs = 0;
  int maxX = -1, maxY = -1;  // pixel of maxAbs, display-window coordinates; -1 = none
  float refAtMax = 0, newAtMax = 0;
  double meanAbs = 0;
  double rmse = 0;
  double psnr = kUnlimited;  // 20 log10(peak / rmse), peak = max finite |value| of both files
  double smape = 0;          // mean of |a-b| / ((|a|+|b|)/2), 0 where both are 0; in [0, 2]
  uint64_t overFail = 0;     // pixels where this channel alone is over the fail level
  uint64_t overWarn = 0;
  uint64_t nanRef = 0, nanNew = 0, infRef = 0, infNew = 0;
  // A NaN or Inf in one file where the other has something else: always a failure.
  uint64_t nonFiniteMismatches = 0;
  int mismatchX = -1, mismatchY = -1;  // the first such pixel
  float refAtMismatch = 0, newAtMismatch = 0;
};

struct WorstPixel {
  int x = -1, y = -1;
  std::string channel;  // a channel name, or "angle" in angular mode
  // The values there: one for a channel, the three components in angular mode.
  std::vector<float> reference, actual;
  double error = 0;  // absolute error, degrees in angular mode, inf for a NaN mismatch
};

struct LayerResult {
  std::string name;  // "beauty" for the bare R,G,B,A layer
  PassClass passClass = PassClass::Lighting;
  LayerThreshold threshold;
  std::string refType, newType;  // "half" / "float" (of the first channel)
  std::vector<ChannelResult> channels;
  uint64_t pixels = 0;
  uint64_t failPixels = 0;  // pixels over the fail level in any channel (or by angle)
  uint64_t warnPixels = 0;
  double maxAngle = 0;  // angular mode only, degrees
  int angleX = -1, angleY = -1;
  bool identical = true;
  WorstPixel worst;
  DiffStatus status = DiffStatus::Pass;
  std::vector<std::string> reasons;  // why it warns or fails, one sentence each
  std::vector<std::string> notes;    // differences that do not count (half vs float, ...)
  // How the two sides are named in the reasons ("beauty" / "sum" for recombination).
  std::string referenceLabel = "reference", actualLabel = "new";
};

struct ChannelMismatch {
  std::string layer;
  std::vector<std::string> reference, actual;  // channel names in each file
};

struct LayoutReport {
  bool sizeMatch = true;
  std::string sizeMessage;                 // what differs when !sizeMatch
  std::vector<std::string> missingLayers;  // in the reference only
  std::vector<std::string> addedLayers;    // in the new file only
  std::vector<ChannelMismatch> channelMismatches;
  bool mismatch(bool allowAddedLayers) const {
    return !sizeMatch || !missingLayers.empty() || !channelMismatches.empty() ||
           (!allowAddedLayers && !addedLayers.empty());
  }
};

struct MetadataDifference {
  std::string key;
  std::optional<std::string> reference, actual;  // printed values; nullopt = absent
  bool failing = false;                          // listed in thresholds.metadata.failOn
};

// beauty RGB - sum of the lighting passes, for one file.
struct RecombinationResult {
  std::string file;  // "reference" or "new"
  bool checked = false;
  std::string note;                         // why it was not checked
  std::vector<std::string> lightingLayers;  // summed, in this order
  LayerResult residual;                     // channels R,G,B: beauty vs the sum
};

struct FileSummary {
  std::string path;
  Box2i displayWindow;  // of the first part
  Box2i dataWindow;
  int parts = 0;
  int layers = 0;
};

// Exit codes of `passforge diff` (docs/diff.md).
enum DiffExitCode : int {
  kDiffPass = 0,
  kDiffWarn = 1,  // only with --warn
  kDiffFail = 2,
  kDiffLayoutMismatch = 3,
  kDiffUnreadable = 4,
  // A usage error, a bad --config, an output that cannot be written as asked: nothing was
  // compared. Its own code, so a script never mistakes it for a regression (2).
  kDiffUsage = 5,
};

struct DiffResult {
  FileSummary reference, actual;
  std::string thresholdsSource;  // config path or "built-in"
  bool readable = true;
  std::string error;  // why an input could not be read
  LayoutReport layout;
  std::vector<MetadataDifference> metadata;
  std::vector<LayerResult> layers;  // in reference order
  std::vector<RecombinationResult> recombination;
  DiffStatus status = DiffStatus::Pass;  // of the layers, recombination and metadata
  bool allowAddedLayers = false;
  std::vector<std::string> fastPathNotes;  // reads that left the EXR fast path (--verbose)
  std::string storedChunkNote;  // how many strips were stored alike in both files (--verbose)
};

// 4 unreadable > 3 layout > 2 failure > 1 warnings (only when warnIsError) > 0.
int diffExitCode(const DiffResult& r, bool warnIsError);

}  // namespace pf
