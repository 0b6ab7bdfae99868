// Cryptomatte layers compared by manifest name.
#include "diff/cryptomatte_diff.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pf {
namespace {

// The rank layers of each type the file describes, R, G, B, A per layer, in NN order.
std::map<std::string, std::pair<CryptomatteType, std::vector<const LayerInfo*>>> rankLayers(
    const ExrFile& file) {
  std::map<std::string, std::pair<CryptomatteType, std::vector<const LayerInfo*>>> out;
  if (file.parts().empty()) return out;
  const std::vector<CryptomatteType> types = cryptomatteTypes(file.parts()[0].metadata);
  std::map<std::string, std::map<int, const LayerInfo*>> byIndex;
  for (const LayerInfo& layer : file.layers()) {
    const auto rank = cryptomatteRankLayer(layer.name, types);
    if (!rank) continue;
    byIndex[types[rank->type].name][rank->index] = &layer;
    out[types[rank->type].name].first = types[rank->type];
  }
  for (auto& [name, layers] : byIndex)
    for (auto& [index, layer] : layers) out[name].second.push_back(layer);
  return out;
}

const ChannelInfo* channelNamed(const LayerInfo& layer, const char* name) {
  for (const ChannelInfo& c : layer.channels)
    if (c.shortName == name) return &c;
  return nullptr;
}

// R, G, B, A of every layer, or false when one lacks them (then it is no rank layer).
bool rgbaChannels(const std::vector<const LayerInfo*>& layers,
                  std::vector<const ChannelInfo*>& out) {
  for (const LayerInfo* layer : layers)
    for (const char* c : {"R", "G", "B", "A"}) {
      const ChannelInfo* info = channelNamed(*layer, c);
      if (!info) return false;
      out.push_back(info);
    }
  return true;
}

// name -> coverage of one pixel; ids of coverage 0 (empty ranks) are left out.
void namesOfPixel(const CryptomatteType& type, const StripChannels& s, size_t pixel,
                  std::vector<std::pair<std::string, float>>& out) {
  out.clear();
  for (size_t c = 0; c + 1 < s.channel.size(); c += 2) {
    const float id = s.channel[c][pixel * s.stride[c]];
    const float coverage = s.channel[c + 1][pixel * s.stride[c + 1]];
    if (coverage == 0.f && id == 0.f) continue;
    const std::string name = cryptomatteName(type, id);
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == name; });
    if (it == out.end())
      out.emplace_back(name, coverage);
    else
      it->second += coverage;  // one name, two ids (another file's manifest): one matte
  }
}

float coverageOf(const std::vector<std::pair<std::string, float>>& pixel, const std::string& name) {
  for (const auto& [n, c] : pixel)
    if (n == name) return c;
  return 0.f;
}

}  // namespace

std::vector<CryptomattePlan> planCryptomatteComparisons(const ExrFile& reference,
                                                        const ExrFile& actual) {
  std::vector<CryptomattePlan> plans;
  auto ref = rankLayers(reference), act = rankLayers(actual);
  for (auto& [name, refSide] : ref) {
    auto it = act.find(name);
    if (it == act.end()) continue;
    CryptomattePlan plan;
    plan.name = name.substr(name.rfind('.') + 1);
    plan.reference = refSide.first;
    plan.actual = it->second.first;
    if (!rgbaChannels(refSide.second, plan.referenceChannels) ||
        !rgbaChannels(it->second.second, plan.actualChannels))
      continue;
    for (const auto* side : {&refSide.second, &it->second.second})
      for (const LayerInfo* layer : *side)
        if (std::find(plan.layers.begin(), plan.layers.end(), layer->name) == plan.layers.end())
          plan.layers.push_back(layer->name);
    plans.push_back(std::move(plan));
  }
  return plans;
}

CryptomatteAccumulator::CryptomatteAccumulator(const CryptomattePlan& plan,
                                               const LayerThreshold& threshold)
    : plan_(&plan), threshold_(threshold) {}

void CryptomatteAccumulator::add(const StripChannels& reference, const StripChannels& actual,
                                 const StripGeometry& g) {
  std::vector<std::pair<std::string, float>> a, b;
  const bool exact = threshold_.mode == CompareMode::Exact;
  for (int row = 0; row < g.rows; ++row)
    for (int x = 0; x < g.width; ++x) {
      const size_t p = size_t(row) * size_t(g.width) + size_t(x);
      namesOfPixel(plan_->reference, reference, p, a);
      namesOfPixel(plan_->actual, actual, p, b);
      ++pixels_;
      bool overFail = false, overWarn = false;
      auto compare = [&](const std::string& name) {
        const float ra = coverageOf(a, name), nb = coverageOf(b, name);
        const double diff = std::fabs(double(nb) - double(ra));
        if (diff == 0) return;
        identical_ = false;
        NameStats& s = names_[name];
        s.sumAbs += diff;
        s.sumSquared += diff * diff;
        if (diff > s.maxAbs) {
          s.maxAbs = diff;
          s.x = g.x0 + x;
          s.y = g.y0 + row;
          s.ref = ra;
          s.act = nb;
        }
        const bool f = exact || isOver(threshold_.fail, diff, ra, nb);
        const bool w = exact || isOver(threshold_.warn, diff, ra, nb);
        s.overFail += f;
        s.overWarn += w;
        overFail = overFail || f;
        overWarn = overWarn || w;
      };
      for (const auto& [name, c] : a) compare(name);
      for (const auto& entry : b) {
        // Not a structured binding: clang 14 (the sanitized replays) cannot capture one.
        const auto& name = entry.first;
        if (std::none_of(a.begin(), a.end(), [&](const auto& e) { return e.first == name; }))
          compare(name);
      }
      failPixels_ += overFail;
      warnPixels_ += overWarn;
    }
}

void CryptomatteAccumulator::merge(const CryptomatteAccumulator& other) {
  pixels_ += other.pixels_;
  failPixels_ += other.failPixels_;
  warnPixels_ += other.warnPixels_;
  identical_ = identical_ && other.identical_;
  for (const auto& [name, o] : other.names_) {
    NameStats& s = names_[name];
    if (o.maxAbs > s.maxAbs) {  // strips merge in order: the first worst pixel stays
      s.maxAbs = o.maxAbs;
      s.x = o.x;
      s.y = o.y;
      s.ref = o.ref;
      s.act = o.act;
    }
    s.sumAbs += o.sumAbs;
    s.sumSquared += o.sumSquared;
    s.overFail += o.overFail;
    s.overWarn += o.overWarn;
  }
}

void CryptomatteAccumulator::finish(LayerResult& layer) const {
  layer.pixels = pixels_;
  layer.failPixels = failPixels_;
  layer.warnPixels = warnPixels_;
  layer.identical = identical_;
  for (const auto& [name, s] : names_) {
    ChannelResult c;
    c.name = name;
    c.identical = false;
    c.compared = pixels_;
    c.maxAbs = s.maxAbs;
    c.maxX = s.x;
    c.maxY = s.y;
    c.refAtMax = s.ref;
    c.newAtMax = s.act;
    c.meanAbs = pixels_ ? s.sumAbs / double(pixels_) : 0;
    c.rmse = pixels_ ? std::sqrt(s.sumSquared / double(pixels_)) : 0;
    c.psnr = c.rmse > 0 ? 20 * std::log10(1.0 / c.rmse) : kUnlimited;  // coverage peaks at 1
    c.overFail = s.overFail;
    c.overWarn = s.overWarn;
    layer.channels.push_back(std::move(c));
    if (s.maxAbs > layer.worst.error)
      layer.worst = {s.x, s.y, "'" + name + "' coverage", {s.ref}, {s.act}, s.maxAbs};
  }
  if (layer.threshold.mode == CompareMode::Angular) layer.threshold.mode = CompareMode::Tolerance;
}

}  // namespace pf
