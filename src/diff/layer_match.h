// Pairs the layers of two EXRs by name, whatever their part layout.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "diff/diff_result.h"
#include "io/exr_reader.h"

namespace pf {

// The name a layer is configured under (thresholds): "beauty" for the bare R,G,B,A
// beauty layer wherever its part is; the same in every view.
std::string layerConfigName(const LayerInfo& layer);

// The name a layer is matched and reported under: its config name, with the view in a
// multi-view file ("diffuse (right)"), so views are compared view against view.
std::string layerDisplayName(const LayerInfo& layer);

struct LayerPair {
  std::string name;        // display name
  std::string configName;  // for thresholds
  const LayerInfo* reference = nullptr;
  const LayerInfo* actual = nullptr;
  // Matched by short channel name, in the reference's channel order.
  std::vector<std::pair<const ChannelInfo*, const ChannelInfo*>> channels;
};

struct LayerMatching {
  std::vector<LayerPair> pairs;  // in reference order
  std::vector<std::string> missing, added;
  std::vector<ChannelMismatch> channelMismatches;
};

// Layers present in both files with the same channel names become pairs (part order
// and channel order do not matter); the rest are reported as missing, added or
// channel-mismatched.
LayerMatching matchLayers(const std::vector<LayerInfo>& reference,
                          const std::vector<LayerInfo>& actual);

}  // namespace pf
