// Checks beauty RGB against the float sum of its lighting passes.
#include "diff/recombination.h"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "diff/layer_match.h"

namespace pf {

std::vector<std::string> beautySumTerms(const ImageMetadata& metadata, std::string& note) {
  auto it = metadata.strings.find("passforge/passes");
  if (it == metadata.strings.end()) {
    note = "no passforge/passes attribute";
    return {};
  }
  std::vector<std::string> terms;
  try {
    const nlohmann::json passes = nlohmann::json::parse(it->second);
    for (const auto& p : passes)
      if (p.value("class", "") == "lighting") terms.push_back(p.at("name").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    note = fmt::format("unreadable passforge/passes attribute: {}", e.what());
    return {};
  }
  if (terms.empty()) note = "no lighting passes listed in passforge/passes";
  return terms;
}

namespace {

// R, G, B of a layer, or empty when it lacks one.
std::vector<const ChannelInfo*> rgb(const LayerInfo& layer) {
  std::vector<const ChannelInfo*> out;
  for (const char* name : {"R", "G", "B"}) {
    for (const ChannelInfo& c : layer.channels)
      if (c.shortName == name) out.push_back(&c);
  }
  return out.size() == 3 ? out : std::vector<const ChannelInfo*>{};
}

}  // namespace

RecombinationPlan planRecombination(const ExrFile& file) {
  RecombinationPlan plan;
  if (file.parts().empty()) {
    plan.note = "no parts";
    return plan;
  }
  plan.terms = beautySumTerms(file.parts()[0].metadata, plan.note);
  if (plan.terms.empty()) return plan;
  const LayerInfo* beauty = nullptr;
  for (const LayerInfo& layer : file.layers())
    if (!beauty && layerDisplayName(layer) == "beauty") beauty = &layer;
  if (!beauty || (plan.beauty = rgb(*beauty)).empty()) {
    plan.note = "no beauty R, G, B channels";
    return plan;
  }
  for (const std::string& name : plan.terms) {
    const LayerInfo* layer = file.findLayer(name);
    std::vector<const ChannelInfo*> channels;
    if (!layer || (channels = rgb(*layer)).empty()) {
      plan.note = fmt::format("lighting pass '{}' listed in passforge/passes has no R, G, B", name);
      return plan;
    }
    plan.termChannels.push_back(std::move(channels));
  }
  plan.possible = true;
  return plan;
}

void sumTerms(const std::vector<StripChannels>& terms, size_t pixelCount, float* sumRgb) {
  // Pixel by pixel, so an interleaved strip is read once, not once per term.
  for (size_t i = 0; i < pixelCount; ++i) {
    float r = 0.f, g = 0.f, b = 0.f;
    for (const StripChannels& t : terms) {
      r += t.channel[0][i * t.stride[0]];
      g += t.channel[1][i * t.stride[1]];
      b += t.channel[2][i * t.stride[2]];
    }
    sumRgb[3 * i] = r;
    sumRgb[3 * i + 1] = g;
    sumRgb[3 * i + 2] = b;
  }
}

}  // namespace pf
