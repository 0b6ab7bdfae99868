// The value-by-value comparison of one layer, strip by strip.
#include "diff/layer_job.h"

#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "diff/verdict.h"
#include "io/exr_window_read.h"

namespace pf {

namespace {

const char* typeName(const LayerInfo& l) {
  return l.channels.empty() ? "" : toString(l.channels.front().type);
}

std::string boxText(const Box2i& b) {
  return fmt::format("{}x{} at ({}, {})", b.width(), b.height(), b.minX, b.minY);
}

// The metrics of a layer over the rows of one strip that cross its region, row by row: the
// pixels outside the region (0 in both files) count for nothing.
void addRegionRows(LayerAccumulator& acc, const StripChannels& ref, const StripChannels& actual,
                   const StripGeometry& strip, const Box2i& region, float* pixelError) {
  if (pixelError) std::fill_n(pixelError, size_t(strip.width) * size_t(strip.rows), 0.f);
  const int y0 = std::max(strip.y0, region.minY), y1 = std::min(strip.y0 + strip.rows, region.maxY);
  if (region.empty() || y0 >= y1) return;
  for (int y = y0; y < y1; ++y) {
    const size_t first =
        size_t(y - strip.y0) * size_t(strip.width) + size_t(region.minX - strip.x0);
    StripChannels r = ref, a = actual;
    for (size_t c = 0; c < r.channel.size(); ++c) {
      r.channel[c] += first * r.stride[c];
      a.channel[c] += first * a.stride[c];
    }
    acc.add(r, a, StripGeometry{region.minX, y, region.width(), 1},
            pixelError ? pixelError + first : nullptr);
  }
}

struct LayerPartial final : DiffPartial {
  explicit LayerPartial(const LayerThreshold& threshold, size_t channels)
      : accumulator(threshold, channels) {}
  LayerAccumulator accumulator;
};

class LayerJob final : public DiffJob {
 public:
  LayerJob(const LayerPair& pair, size_t result, const LayerThreshold& threshold,
           const Box2i& frame)
      : pair_(pair), result_(result), threshold_(threshold) {
    region_ = intersect(unite(pair.reference->dataWindow, pair.actual->dataWindow), frame);
    wholeFrame_ = region_ == frame;
    for (auto [rc, ac] : pair.channels) channelNames_.push_back(rc->shortName);
  }

  const std::vector<std::string>& channelNames() const { return channelNames_; }

  void addThumbnail(DiffOutputs& out) {
    out.thumbnails.push_back(makeLayerThumbnail(pair_.name, pair_.reference->passClass,
                                                channelNames_, out.thumbnailGeometry));
    thumbnails_ = &out.thumbnails;
    thumbnail_ = out.thumbnails.size() - 1;
    thumbnailGeometry_ = out.thumbnailGeometry;
  }

  void addDifferenceLayer(RenderImage& difference, const Box2i& frame) {
    ImageLayer d;
    d.name = pair_.name;
    d.channels = channelNames_;
    d.type = PixelType::Float;
    d.passClass = pair_.reference->passClass;
    d.pixels.assign(size_t(frame.width()) * size_t(frame.height()) * channelNames_.size(), 0.f);
    difference.layers.push_back(std::move(d));
    difference_ = &difference;
    differenceLayer_ = difference.layers.size() - 1;
  }

  void plan(DiffReads& reads) override {
    for (auto [rc, ac] : pair_.channels) {
      refSlots_.push_back(reads.reference.add(rc));
      newSlots_.push_back(reads.actual.add(ac));
    }
  }

  std::unique_ptr<DiffPartial> emptyPartial() const override {
    return std::make_unique<LayerPartial>(threshold_, channelNames_.size());
  }

  void accumulate(const DiffStrip& strip, DiffPartial& partial) const override {
    LayerAccumulator& acc = static_cast<LayerPartial&>(partial).accumulator;
    const StripChannels r = strip.referenceChannels(refSlots_);
    const StripChannels a = strip.actualChannels(newSlots_);
    const StripGeometry& g = strip.geometry;
    const size_t pixelCount = strip.pixelCount();
    float* errorOut = nullptr;  // the thumbnail's heat map
    if (thumbnails_) {
      strip.scratch->resize(pixelCount);
      errorOut = strip.scratch->data();
    }
    const bool layerIdentical =
        strip.scanned && std::all_of(refSlots_.begin(), refSlots_.end(),
                                     [&](size_t slot) { return strip.same[slot] != 0; });
    if (!wholeFrame_) {
      addRegionRows(acc, r, a, g, region_, errorOut);
    } else if (layerIdentical) {
      std::vector<const IdenticalStats*> stats;
      for (size_t slot : refSlots_) stats.push_back(&strip.stats[slot]);
      acc.addIdentical(stats, g, errorOut);
    } else {
      acc.add(r, a, g, errorOut);
    }
    // Both images take the strip's own rows only, so strips may run at once.
    if (thumbnails_)
      accumulateThumbnail((*thumbnails_)[thumbnail_], thumbnailGeometry_, r, a, errorOut,
                          strip.row0, g.rows, g.width);
    if (difference_) {
      ImageLayer& d = difference_->layers[differenceLayer_];
      const size_t nc = channelNames_.size();
      float* dst = d.pixels.data() + size_t(strip.row0) * size_t(g.width) * nc;
      for (size_t i = 0; i < pixelCount; ++i)
        for (size_t c = 0; c < nc; ++c)
          dst[i * nc + c] = a.channel[c][i * a.stride[c]] - r.channel[c][i * r.stride[c]];
    }
  }

  void merge(DiffPartial& total, const DiffPartial& later) const override {
    static_cast<LayerPartial&>(total).accumulator.merge(
        static_cast<const LayerPartial&>(later).accumulator);
  }

  void finish(const DiffPartial& total, DiffResult& result) const override {
    const LayerAccumulator& acc = static_cast<const LayerPartial&>(total).accumulator;
    LayerResult& layer = result.layers[result_];
    acc.finish(channelNames_, layer);
    if (acc.angularFallback())
      layer.notes.push_back(
          fmt::format("angular mode needs 3 channels, not {}; compared in "
                      "tolerance mode",
                      channelNames_.size()));
    evaluateLayer(layer);
  }

 private:
  const LayerPair& pair_;
  size_t result_;  // index in DiffResult::layers
  LayerThreshold threshold_;
  std::vector<std::string> channelNames_;
  std::vector<size_t> refSlots_, newSlots_;
  Box2i region_;            // where either file's layer has pixels (its windows' union)
  bool wholeFrame_ = true;  // region is the frame: whole strips go to the metrics
  std::vector<LayerThumbnail>* thumbnails_ = nullptr;
  size_t thumbnail_ = 0;  // index in *thumbnails_
  ThumbnailGeometry thumbnailGeometry_;
  RenderImage* difference_ = nullptr;
  size_t differenceLayer_ = 0;  // index in difference_->layers
};

// The result of a pair before its figures: names, types, threshold and the notes on how the
// two files store it.
LayerResult describePair(const LayerPair& pair, const DiffThresholds& thresholds) {
  LayerResult layer;
  layer.name = pair.name;
  layer.passClass = pair.reference->passClass;
  layer.refType = typeName(*pair.reference);
  layer.newType = typeName(*pair.actual);
  layer.threshold = thresholds.forLayer(pair.configName, layer.passClass);
  if (pair.reference->dataWindow != pair.actual->dataWindow)
    layer.notes.push_back(fmt::format(
        "data window {} in the reference, {} in the new file: compared over both, 0 outside "
        "each",
        boxText(pair.reference->dataWindow), boxText(pair.actual->dataWindow)));
  if (layer.refType != layer.newType)
    layer.notes.push_back(fmt::format("stored as {} in the reference, {} in the new file",
                                      layer.refType, layer.newType));
  if (pair.actual->passClass != pair.reference->passClass)
    layer.notes.push_back(fmt::format("class {} in the reference, {} in the new file",
                                      toString(pair.reference->passClass),
                                      toString(pair.actual->passClass)));
  return layer;
}

}  // namespace

RenderImage emptyDifferenceImage(const DiffFrame& frame, const ExrFile& reference,
                                 const ExrFile& actual) {
  RenderImage d;
  // The writer's display window starts at (0, 0), as the difference image always did.
  d.displayWindow =
      Box2i::fromOriginSize(0, 0, frame.displayWindow.width(), frame.displayWindow.height());
  d.dataWindow = frame.dataWindow;
  d.metadata.strings["software"] = "passforge " PASSFORGE_VERSION " diff";
  d.metadata.strings["passforge/diff/reference"] = reference.path();
  d.metadata.strings["passforge/diff/new"] = actual.path();
  return d;
}

DiffJobs planLayerJobs(const std::vector<const LayerPair*>& pairs, const DiffThresholds& thresholds,
                       const Box2i& frame, bool thumbnails, DiffOutputs& out) {
  DiffJobs jobs;
  std::vector<LayerResult>& results = out.result.layers;
  for (const LayerPair* pair : pairs) {
    LayerResult layer = describePair(*pair, thresholds);
    if (layer.threshold.skip) {
      layer.status = DiffStatus::Skipped;
      results.push_back(std::move(layer));
      continue;
    }
    auto job = std::make_unique<LayerJob>(*pair, results.size(), layer.threshold, frame);
    if (thumbnails) job->addThumbnail(out);
    if (out.difference) job->addDifferenceLayer(*out.difference, frame);
    jobs.push_back(std::move(job));
    results.push_back(std::move(layer));
  }
  return jobs;
}

}  // namespace pf
