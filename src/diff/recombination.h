// The recombination check: beauty RGB against the float sum of its lighting passes.
#pragma once

#include <string>
#include <vector>

#include "diff/metrics.h"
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
};

RecombinationPlan planRecombination(const ExrFile& file);

// sumRgb[3*i + c] = the terms' channel c at pixel i, added in float in term order.
void sumTerms(const std::vector<StripChannels>& terms, size_t pixelCount, float* sumRgb);

}  // namespace pf
