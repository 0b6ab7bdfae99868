// Header attribute differences (render settings, software version, ...): listed,
// failing only for the keys the thresholds config names in metadata.failOn.
#pragma once

#include <vector>

#include "diff/diff_result.h"
#include "diff/thresholds.h"
#include "io/image_types.h"

namespace pf {

// Every key whose value differs or that only one side has, sorted by key, except
// the keys matching rules.ignore (globs).
std::vector<MetadataDifference> diffMetadata(const ImageMetadata& reference,
                                             const ImageMetadata& actual,
                                             const MetadataRules& rules);

}  // namespace pf
