// Pass buffers for the data window; terms become pass values here.
#include "render/film.h"

namespace pf {
namespace {

void putRgb(float* dst, const Color& c) {
  dst[0] = c.r;
  dst[1] = c.g;
  dst[2] = c.b;
}

void putColor(float* dst, const Color& c, size_t channels) {
  putRgb(dst, c);
  if (channels > 3) dst[3] = c.a;
}

void putData(float* dst, DataField field, const DataSample& d) {
  switch (field) {
    case DataField::Depth:
      dst[0] = d.depth;
      break;
    case DataField::Normal:
      dst[0] = d.normal.x;
      dst[1] = d.normal.y;
      dst[2] = d.normal.z;
      break;
    case DataField::Position:
      dst[0] = d.position.x;
      dst[1] = d.position.y;
      dst[2] = d.position.z;
      break;
    case DataField::Uv:
      dst[0] = d.uv.x;
      dst[1] = d.uv.y;
      dst[2] = d.hit ? 1.f : 0.f;  // Blender's UV.A: which pixels have a uv at all
      break;
    case DataField::InstanceId:
      dst[0] = static_cast<float>(d.instanceId);
      break;
    case DataField::MaterialId:
      dst[0] = static_cast<float>(d.materialId);
      break;
    case DataField::Motion:
      dst[0] = d.motion.x;
      dst[1] = d.motion.y;
      dst[2] = 0.f;  // screen-space motion has no Z; the channel keeps Blender reading X, Y
      break;
    case DataField::MotionBack:
      dst[0] = d.motionBack.x;
      dst[1] = d.motionBack.y;
      dst[2] = 0.f;
      break;
  }
}

// Ranks 2*layer and 2*layer+1 as R, G (id, coverage) and B, A; missing ranks stay 0.
void putCrypto(float* dst, const std::vector<std::pair<float, float>>& ranked, int layer) {
  for (int r = 0; r < 2; ++r) {
    const size_t rank = static_cast<size_t>(2 * layer + r);
    dst[2 * r] = rank < ranked.size() ? ranked[rank].first : 0.f;
    dst[2 * r + 1] = rank < ranked.size() ? ranked[rank].second : 0.f;
  }
}

}  // namespace

Film::Film(const PassLayout& layout, int x0, int y0, int width, int height)
    : layout_(layout),
      x0_(x0),
      y0_(y0),
      width_(width),
      height_(height),
      lightingSumOrder_(lightingTermsInSumOrder()) {
  for (const PassDef& p : layout.passes())
    buffers_.emplace_back(static_cast<size_t>(width) * height * p.channels.size(), 0.f);
}

void Film::store(int x, int y, const TermSink& terms, float alpha, const DataSample& data,
                 const CryptoPixel& crypto) {
  size_t pixel = static_cast<size_t>(y - y0_) * width_ + (x - x0_);
  for (int t = 0; t < kLightingTermCount; ++t)
    if (!terms.get(static_cast<Term>(t)).isBlack() && !nonzero_[t].load(std::memory_order_relaxed))
      nonzero_[t].store(true, std::memory_order_relaxed);

  const std::vector<PassDef>& passes = layout_.passes();
  for (size_t i = 0; i < passes.size(); ++i) {
    const PassDef& p = passes[i];
    float* dst = buffers_[i].data() + pixel * p.channels.size();
    switch (p.source) {
      case PassDef::Source::Beauty: {
        // Summed in the registry's lighting order: comp's default recipe adds
        // the same float passes in the same order and gets the same bits.
        Color sum = terms.get(lightingSumOrder_[0]);
        for (size_t t = 1; t < lightingSumOrder_.size(); ++t)
          sum += terms.get(lightingSumOrder_[t]);
        sum.a = alpha;
        putColor(dst, sum, p.channels.size());
        break;
      }
      case PassDef::Source::Term:
        putColor(dst, terms.get(p.term), p.channels.size());
        break;
      case PassDef::Source::GroupTerm:
        putRgb(dst, terms.groupTerms(p.term)[p.group]);
        break;
      case PassDef::Source::Data:
        putData(dst, p.field, data);
        break;
      case PassDef::Source::Crypto:
        putCrypto(dst, crypto.ranked[static_cast<size_t>(p.crypto)], p.cryptoLayer);
        break;
    }
  }
}

std::vector<ImageLayer> Film::takeLayers() {
  std::vector<ImageLayer> layers;
  const std::vector<PassDef>& passes = layout_.passes();
  for (size_t i = 0; i < passes.size(); ++i) {
    ImageLayer layer;
    layer.name = passes[i].name;
    layer.channels = passes[i].channels;
    layer.type = passes[i].defaultType;
    layer.passClass = passes[i].passClass;
    layer.pixels = std::move(buffers_[i]);
    layers.push_back(std::move(layer));
  }
  buffers_.clear();
  return layers;
}

}  // namespace pf
