// EXR channel names of a layer, and what the writers ask of a layer list.
#include "io/image_types.h"

#include <algorithm>

namespace pf {

std::string ImageLayer::exrChannelName(size_t c) const {
  if (passClass == PassClass::Beauty) return channels[c];
  return name + "." + channels[c];
}

std::vector<std::string> lightingLayerNames(const std::vector<ImageLayer>& layers) {
  std::vector<std::string> names;
  for (const ImageLayer& layer : layers)
    if (layer.passClass == PassClass::Lighting) names.push_back(layer.name);
  return names;
}

std::vector<std::string> dropBlackLayers(std::vector<ImageLayer>& layers,
                                         const std::vector<std::string>& candidates) {
  std::vector<std::string> dropped;
  auto black = [&](const ImageLayer& layer) {
    if (std::find(candidates.begin(), candidates.end(), layer.name) == candidates.end())
      return false;
    // Exactly 0, not "small": a pass that is faint somewhere is still written.
    if (std::any_of(layer.pixels.begin(), layer.pixels.end(), [](float v) { return v != 0.f; }))
      return false;
    dropped.push_back(layer.name);
    return true;
  };
  layers.erase(std::remove_if(layers.begin(), layers.end(), black), layers.end());
  return dropped;
}

}  // namespace pf
