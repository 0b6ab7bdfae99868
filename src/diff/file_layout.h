// What a diff compares before any pixel: the files' summaries, their windows and their
// part layout.
#pragma once

#include <vector>

#include "core/box2i.h"
#include "diff/diff_result.h"
#include "diff/thresholds.h"
#include "io/exr_reader.h"

namespace pf {

// The frame a file is compared in: the union of its parts' data windows (each layer is 0
// outside its own), in part 0's display window. The file must have a part.
struct DiffFrame {
  Box2i dataWindow, displayWindow;
  bool operator==(const DiffFrame&) const = default;
};
DiffFrame frameOf(const ExrFile& file);

FileSummary summarize(const ExrFile& file);

// Sets layout.sizeMatch and sizeMessage: both files must have the same frame, and every
// part of a file its part 0's display window.
void compareFrames(const ExrFile& reference, const ExrFile& actual, LayoutReport& layout);

// Part 0's header attributes (diffMetadata), then the part layout ("compression",
// "parts") as metadata lines, so single- vs multi-part shows up in the listing.
std::vector<MetadataDifference> compareFileMetadata(const ExrFile& reference, const ExrFile& actual,
                                                    const MetadataRules& rules);

}  // namespace pf
