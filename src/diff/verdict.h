// Pass / warn / fail of one compared layer from its statistics and threshold.
#pragma once

#include "diff/diff_result.h"

namespace pf {

// Sets `layer.status` and appends one sentence per reached level to `layer.reasons`,
// naming the pixel, channel and values (e.g. "max error 0.5 at (3, 7) channel R:
// reference 0.1, new 0.6"). Uses layer.threshold, counts and channels from finish().
void evaluateLayer(LayerResult& layer);

// "(x, y) channel R: reference 0.1, new 0.6" for a worst pixel.
std::string describeWorstPixel(const WorstPixel& w, const std::string& referenceLabel = "reference",
                               const std::string& actualLabel = "new");

}  // namespace pf
