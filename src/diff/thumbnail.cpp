// Reference, new and error-heat-map thumbnails, built while the diff streams.
#include "diff/thumbnail.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "io/id_palette.h"
#include "io/layer_class.h"
#include "io/strip_downsampler.h"

namespace pf {

ThumbnailGeometry thumbnailGeometry(int dataWidth, int dataHeight, int maxSize) {
  ThumbnailGeometry g;
  const int longest = std::max(dataWidth, dataHeight);
  g.factor = std::max(1, (longest + maxSize - 1) / std::max(1, maxSize));
  g.width = (dataWidth + g.factor - 1) / g.factor;
  g.height = (dataHeight + g.factor - 1) / g.factor;
  return g;
}

ThumbnailStyle thumbnailStyle(const std::string& layer, PassClass passClass,
                              const std::vector<std::string>& channels) {
  switch (layerContent(layer, passClass, channels)) {
    case LayerContent::Color:
      return ThumbnailStyle::Display;
    case LayerContent::Utility:
    case LayerContent::Uv:
      return ThumbnailStyle::Unit;
    case LayerContent::Normal:
      return ThumbnailStyle::Normal;
    case LayerContent::Id:
      return ThumbnailStyle::Id;
    case LayerContent::Cryptomatte:
      return ThumbnailStyle::CryptoId;
    case LayerContent::OtherData:
      break;
  }
  return ThumbnailStyle::Range;
}

LayerThumbnail makeLayerThumbnail(const std::string& layer, PassClass passClass,
                                  const std::vector<std::string>& channels,
                                  const ThumbnailGeometry& g) {
  LayerThumbnail t;
  t.layer = layer;
  t.style = thumbnailStyle(layer, passClass, channels);
  t.channels = int(std::min<size_t>(channels.size(), 3));
  const size_t n = size_t(g.width) * size_t(g.height);
  t.reference.assign(n * 4, 0.f);
  t.actual.assign(n * 4, 0.f);
  t.error.assign(n, 0.f);
  return t;
}

namespace {

DownsampleRule thumbnailRule(ThumbnailStyle style) {
  DownsampleRule rule;
  const bool pointSample = style == ThumbnailStyle::Id || style == ThumbnailStyle::CryptoId;
  rule.value = pointSample ? BoxValue::First : BoxValue::Mean;
  rule.floatSums = true;
  return rule;
}

}  // namespace

void accumulateThumbnail(LayerThumbnail& t, const ThumbnailGeometry& g, const StripChannels& ref,
                         const StripChannels& actual, const float* pixelError, int row0, int rows,
                         int width) {
  // The strip holds whole boxes: downsampled on its own, its boxes are the thumbnail's rows
  // from row0 / factor on.
  const DownsampleGrid grid = DownsampleGrid::boxes(width, rows, g.factor);
  StripDownsampler reference(grid, t.channels, thumbnailRule(t.style));
  StripDownsampler actualBoxes(grid, t.channels, thumbnailRule(t.style));
  DownsampleRule maxRule;
  maxRule.value = BoxValue::Max;
  StripDownsampler error(grid, 1, maxRule);
  reference.add(ref, 0, rows);
  actualBoxes.add(actual, 0, rows);
  if (pixelError) error.add(StripChannels{{pixelError}, {1}}, 0, rows);
  const std::vector<float> r = reference.pixels(), a = actualBoxes.pixels(), e = error.pixels();
  const size_t shown = size_t(t.channels);
  const size_t first = size_t(row0 / g.factor) * size_t(g.width);
  for (size_t i = 0; i < e.size(); ++i) {
    const size_t out = first + i;
    for (size_t c = 0; c < 3; ++c) {
      const size_t src = shown == 1 ? 0 : c;  // one channel shows as grey
      const bool present = src < shown;
      t.reference[out * 4 + c] = present ? r[i * shown + src] : 0.f;
      t.actual[out * 4 + c] = present ? a[i * shown + src] : 0.f;
    }
    t.reference[out * 4 + 3] = t.actual[out * 4 + 3] = 1.f;
    t.error[out] = e[i];
  }
}

void heatColor(float e, float rgb[3]) {
  if (std::isinf(e) || std::isnan(e)) {
    rgb[0] = 1.f, rgb[1] = 0.f, rgb[2] = 1.f;
    return;
  }
  if (e <= 0.f) {
    rgb[0] = rgb[1] = rgb[2] = 0.f;
  } else if (e < 1.f) {
    const float t = std::sqrt(e);
    rgb[0] = 0.f, rgb[1] = 0.8f * t, rgb[2] = 0.3f + 0.7f * t;
  } else {
    const float u = std::min(std::log10(e) / 2.f, 1.f);  // 1x .. 100x
    rgb[0] = 1.f;
    rgb[1] = std::min(1.f, 2.f * u);
    rgb[2] = std::max(0.f, 2.f * u - 1.f);
  }
}

DisplayImage renderThumbnail(const LayerThumbnail& t, const ThumbnailGeometry& g, bool reference,
                             const ColorConversion& displayView) {
  const std::vector<float>& src = reference ? t.reference : t.actual;
  const size_t n = size_t(g.width) * size_t(g.height);
  std::vector<float> rgba(src);
  const NoColorConversion identity;
  switch (t.style) {
    case ThumbnailStyle::Display:
      return makeDisplayImage(rgba.data(), g.width, g.height, displayView);
    case ThumbnailStyle::Unit:
      break;
    case ThumbnailStyle::Normal:
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgba[i * 4 + c] = 0.5f * rgba[i * 4 + c] + 0.5f;
      break;
    case ThumbnailStyle::Range: {
      // The same range for both files, so their thumbnails compare.
      float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
      for (const std::vector<float>* v : {&t.reference, &t.actual})
        for (size_t i = 0; i < n; ++i)
          for (int c = 0; c < t.channels; ++c) {
            const float x = (*v)[i * 4 + c];
            if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
          }
      const float scale = hi > lo ? 1.f / (hi - lo) : 0.f;
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgba[i * 4 + c] = (rgba[i * 4 + c] - lo) * scale;
      break;
    }
    case ThumbnailStyle::Id:
      for (size_t i = 0; i < n; ++i) {
        const std::array<float, 3> rgb = idColor(src[i * 4]);
        std::copy(rgb.begin(), rgb.end(), &rgba[i * 4]);
      }
      break;
    case ThumbnailStyle::CryptoId:
      for (size_t i = 0; i < n; ++i) {
        const std::array<float, 3> rgb = cryptomatteIdColor(src[i * 4]);
        std::copy(rgb.begin(), rgb.end(), &rgba[i * 4]);
      }
      break;
  }
  return makeDisplayImage(rgba.data(), g.width, g.height, identity);
}

DisplayImage renderHeatMap(const LayerThumbnail& t, const ThumbnailGeometry& g) {
  const size_t n = size_t(g.width) * size_t(g.height);
  std::vector<float> rgba(n * 4, 1.f);
  for (size_t i = 0; i < n; ++i) heatColor(t.error[i], &rgba[i * 4]);
  return makeDisplayImage(rgba.data(), g.width, g.height, NoColorConversion());
}

}  // namespace pf
