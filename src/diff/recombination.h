// The recombination check: beauty RGB against the float sum of its lighting passes.
#pragma once

#include <string>
#include <vector>

#include "diff/metrics.h"
#include "diff/thresholds.h"
#include "io/exr_reader.h"

namespace pf {

// The lighting passes whose float sum is beauty RGB, in summation order: the layers of
// class "lighting" listed in the `passforge/passes` attribute, in that order. Empty with
// `note` set when the attribute is missing or unreadable.
// This is the one place to switch to evaluating the recorded `passforge/recipe` once
// src/comp offers that evaluation.
std::vector<std::string> beautySumTerms(const ImageMetadata& metadata, std::string& note);

struct RecombinationPlan {
  bool possible = false;
  std::string note;                                           // why not, when !possible
  std::vector<std::string> terms;                             // layer names, summation order
  std::vector<const ChannelInfo*> beauty;                     // R, G, B
  std::vector<std::vector<const ChannelInfo*>> termChannels;  // R, G, B of each term
  // The first lossy compression that stores one of those channels ("" when none): the
  // stored beauty and passes then differ from the rendered ones, so they cannot sum exactly.
  std::string lossyCompression;
  double lossyRelativeError = 0;  // what that compression may change, relative
};

RecombinationPlan planRecombination(const ExrFile& file);

// The relative error a compression may leave in a channel of this type: 0 when it is
// lossless for it. DWA (a DCT of the colour channels) ~10 %, B44 (half 4x4 blocks) 5 %,
// PXR24 (floats cut to 24 bits) 1e-4.
double lossyRelativeError(const std::string& compression, PixelType type);

// The check's fail and warn levels for one file: the configured ones, widened to what the
// plan's lossy compression may leave (the same level for both: under lossy storage a
// residual is expected, not a warning).
LayerThreshold recombinationThreshold(const Tolerance& fail, const Tolerance& warn,
                                      const RecombinationPlan& plan);

// sumRgb[3*i + c] = the terms' channel c at pixel i, added in float in term order.
void sumTerms(const std::vector<StripChannels>& terms, size_t pixelCount, float* sumRgb);

}  // namespace pf
