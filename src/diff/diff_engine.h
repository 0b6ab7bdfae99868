// `passforge diff` without the command line: open two EXRs, match their layers, stream
// the needed channels strip by strip (strips in parallel), and gather the results.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "diff/diff_result.h"
#include "diff/strip_pair_reader.h"
#include "diff/thresholds.h"
#include "diff/thumbnail.h"
#include "io/image_types.h"

namespace pf {

struct DiffOptions {
  std::string referencePath, newPath;
  std::string thresholdsSource = "built-in";  // reported only
  bool thumbnails = false;                    // for the HTML report
  int thumbnailSize = 192;                    // longest side, pixels
  bool differenceImage = false;               // new - reference per layer, for --diff-exr
  int stripRows = 0;                          // rows read per strip; 0 = whole chunks, about 4 MiB
  bool progress = false;                      // rows compared, on stderr (core/progress.h)
  ProgressCallback onProgress = nullptr;      // also told the rows compared
  // Compare stored chunks and decode the new file's byte-identical ones only once
  // (diff/strip_pair_reader.h). Off only to check that it changes no figure.
  bool compareStoredChunks = true;
};

struct DiffOutputs {
  DiffResult result;
  ThumbnailGeometry thumbnailGeometry;
  std::vector<LayerThumbnail> thumbnails;  // one per compared layer, in result.layers order
  std::optional<RenderImage> difference;   // float layers: new - reference
  StoredChunkCounts storedChunks;          // how often compareStoredChunks paid off
};

// Never throws for unreadable inputs: result.readable is false and result.error says
// which file and why (exit code 4). Layers are compared only when the windows match.
DiffOutputs runDiff(const DiffOptions& options, const DiffThresholds& thresholds);

}  // namespace pf
