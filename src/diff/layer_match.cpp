// Pairs the layers of two EXRs by name, whatever their part layout.
#include "diff/layer_match.h"

#include <algorithm>
#include <map>

namespace pf {

std::string layerConfigName(const LayerInfo& layer) {
  // Bare R,G,B,A form "beauty" in the first part but are named after their part
  // ("rgba") elsewhere: a reordered multi-part file must still match.
  const bool bare = std::all_of(layer.channels.begin(), layer.channels.end(), [](const auto& c) {
    return c.fullName.find('.') == std::string::npos;
  });
  if (layer.name.empty() || (layer.passClass == PassClass::Beauty && bare)) return "beauty";
  return layer.name;
}

std::string layerDisplayName(const LayerInfo& layer) {
  return layerLabel(layerConfigName(layer), layer.view);
}

namespace {

// The name a channel is matched by. passforge 0.1 first wrote its id passes as a lone
// `id` channel, which Blender drops; they are now `X`, and an old reference still
// matches a new render (docs/diff.md).
std::string matchName(const LayerInfo& layer, const ChannelInfo& channel) {
  if (layer.channels.size() == 1 && channel.shortName == "id") return "X";
  return channel.shortName;
}

std::vector<std::string> sortedChannelNames(const LayerInfo& layer) {
  std::vector<std::string> names;
  for (const ChannelInfo& c : layer.channels) names.push_back(matchName(layer, c));
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> channelNames(const LayerInfo& layer) {
  std::vector<std::string> names;
  for (const ChannelInfo& c : layer.channels) names.push_back(c.shortName);
  return names;
}

}  // namespace

LayerMatching matchLayers(const std::vector<LayerInfo>& reference,
                          const std::vector<LayerInfo>& actual) {
  LayerMatching m;
  std::map<std::string, const LayerInfo*> byName;
  for (const LayerInfo& l : actual) byName.emplace(layerDisplayName(l), &l);

  for (const LayerInfo& ref : reference) {
    const std::string name = layerDisplayName(ref);
    auto it = byName.find(name);
    if (it == byName.end()) {
      m.missing.push_back(name);
      continue;
    }
    const LayerInfo& act = *it->second;
    byName.erase(it);
    if (sortedChannelNames(ref) != sortedChannelNames(act)) {
      m.channelMismatches.push_back({name, channelNames(ref), channelNames(act)});
      continue;
    }
    LayerPair pair{name, layerConfigName(ref), &ref, &act, {}};
    for (const ChannelInfo& rc : ref.channels) {
      auto ac = std::find_if(act.channels.begin(), act.channels.end(), [&](const ChannelInfo& c) {
        return matchName(act, c) == matchName(ref, rc);
      });
      pair.channels.emplace_back(&rc, &*ac);
    }
    m.pairs.push_back(std::move(pair));
  }
  for (const LayerInfo& l : actual)
    if (byName.count(layerDisplayName(l))) m.added.push_back(layerDisplayName(l));
  return m;
}

}  // namespace pf
