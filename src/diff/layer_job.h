// A layer present in both files, compared value by value: the metrics, and, when asked
// for, its thumbnails and its new - reference difference layer.
#pragma once

#include <vector>

#include "core/box2i.h"
#include "diff/diff_engine.h"
#include "diff/diff_job.h"
#include "diff/file_layout.h"
#include "diff/layer_match.h"
#include "diff/thresholds.h"

namespace pf {

// One job per pair, in order, each with its LayerResult appended to out.result.layers (and,
// with `thumbnails`, its LayerThumbnail to out.thumbnails; when out.difference is set, its
// layer there). A layer its threshold skips gets its result, Skipped, and no job. `frame`
// is the data window compared; out.thumbnailGeometry must be set before, for thumbnails.
DiffJobs planLayerJobs(const std::vector<const LayerPair*>& pairs, const DiffThresholds& thresholds,
                       const Box2i& frame, bool thumbnails, DiffOutputs& out);

// The difference image's header, before planLayerJobs adds a layer per job: the frame's data
// window, a display window of the frame's size at (0, 0), and both files' paths.
RenderImage emptyDifferenceImage(const DiffFrame& frame, const ExrFile& reference,
                                 const ExrFile& actual);

}  // namespace pf
