// Checks beauty RGB against the float sum of its lighting passes.
#include "diff/recombination.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"
#include "diff/layer_match.h"
#include "passes/pass_manifest.h"

namespace pf {

std::vector<std::string> beautySumTerms(const ImageMetadata& metadata, std::string& note) {
  auto it = metadata.strings.find(kPassManifestAttribute);
  if (it == metadata.strings.end()) {
    note = "no passforge/passes attribute";
    return {};
  }
  std::vector<std::string> terms;
  try {
    terms = readPassManifest(it->second).lightingNames();
  } catch (const InputError& e) {
    note = std::string("unreadable passforge/passes attribute: ") + e.what();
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
  std::vector<const ChannelInfo*> all = plan.beauty;
  for (const auto& term : plan.termChannels) all.insert(all.end(), term.begin(), term.end());
  for (const ChannelInfo* c : all) {
    const std::string& compression = file.parts()[size_t(c->part)].compression;
    const double error = lossyRelativeError(compression, c->type);
    if (error > plan.lossyRelativeError) {
      plan.lossyRelativeError = error;
      plan.lossyCompression = compression;
    }
  }
  return plan;
}

double lossyRelativeError(const std::string& compression, PixelType type) {
  // DWA is lossy for float colour channels too (OpenEXR 3.1 quantizes them through half).
  if (compression == "dwaa" || compression == "dwab") return 0.1;
  if (compression == "b44" || compression == "b44a") return type == PixelType::Half ? 0.05 : 0;
  if (compression == "pxr24") return type == PixelType::Float ? 1e-4 : 0;
  return 0;
}

LayerThreshold recombinationThreshold(const Tolerance& fail, const Tolerance& warn,
                                      const RecombinationPlan& plan) {
  LayerThreshold t{CompareMode::Tolerance, fail, warn, false};
  if (plan.lossyRelativeError <= 0) return t;
  // Absolute floor: what half storage of values near 1 already differs by.
  t.fail.abs = std::max(t.fail.abs, 1e-3);
  t.fail.relative = std::max(t.fail.relative, plan.lossyRelativeError);
  // Block codecs (DWA's DCT, B44) ring next to edges, where a dark pixel beside a bright one
  // takes a large relative error: up to 1 % of the pixels may exceed it.
  if (plan.lossyRelativeError >= 0.05) t.fail.percent = std::max(t.fail.percent, 1.0);
  t.warn = t.fail;
  return t;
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
