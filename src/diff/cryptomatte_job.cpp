// The by-name comparison of one Cryptomatte type, strip by strip.
#include "diff/cryptomatte_job.h"

#include <fmt/core.h>

#include <algorithm>
#include <memory>

#include "diff/verdict.h"

namespace pf {

namespace {

struct CryptomattePartial final : DiffPartial {
  CryptomattePartial(const CryptomattePlan& plan, const LayerThreshold& threshold)
      : accumulator(plan, threshold) {}
  CryptomatteAccumulator accumulator;
};

class CryptomatteJob final : public DiffJob {
 public:
  CryptomatteJob(const CryptomattePlan& plan, size_t result, const LayerThreshold& threshold)
      : plan_(plan), result_(result), threshold_(threshold) {}

  void plan(DiffReads& reads) override {
    for (const ChannelInfo* c : plan_.referenceChannels)
      refSlots_.push_back(reads.reference.add(c));
    for (const ChannelInfo* c : plan_.actualChannels) newSlots_.push_back(reads.actual.add(c));
  }

  std::unique_ptr<DiffPartial> emptyPartial() const override {
    return std::make_unique<CryptomattePartial>(plan_, threshold_);
  }

  void accumulate(const DiffStrip& strip, DiffPartial& partial) const override {
    static_cast<CryptomattePartial&>(partial).accumulator.add(
        strip.referenceChannels(refSlots_), strip.actualChannels(newSlots_), strip.geometry);
  }

  void merge(DiffPartial& total, const DiffPartial& later) const override {
    static_cast<CryptomattePartial&>(total).accumulator.merge(
        static_cast<const CryptomattePartial&>(later).accumulator);
  }

  void finish(const DiffPartial& total, DiffResult& result) const override {
    LayerResult& layer = result.layers[result_];
    static_cast<const CryptomattePartial&>(total).accumulator.finish(layer);
    evaluateLayer(layer);
  }

 private:
  CryptomattePlan plan_;  // its own: the accumulators point to it
  size_t result_;         // index in DiffResult::layers
  LayerThreshold threshold_;
  std::vector<size_t> refSlots_, newSlots_;
};

LayerResult describePlan(const CryptomattePlan& plan, const DiffThresholds& thresholds) {
  LayerResult layer;
  layer.name = plan.name;
  layer.passClass = PassClass::Data;
  layer.refType = layer.newType = "float";
  layer.threshold = thresholds.forLayer(plan.name, PassClass::Data);
  if (layer.threshold.mode == CompareMode::Angular) layer.threshold.mode = CompareMode::Tolerance;
  layer.notes.push_back(
      fmt::format("Cryptomatte: coverage per name ({} ranks in the reference, {} in the new file)",
                  plan.referenceChannels.size() / 2, plan.actualChannels.size() / 2));
  for (const CryptomatteType* t : {&plan.reference, &plan.actual})
    if (!t->manifestError.empty())
      layer.notes.push_back(
          fmt::format("{} manifest of {}: {}; ids without a name are "
                      "compared as [hex]",
                      t == &plan.reference ? "reference" : "new", t->name, t->manifestError));
  return layer;
}

}  // namespace

bool isCryptomatteRankLayer(const std::vector<CryptomattePlan>& plans,
                            const std::string& layerName) {
  return std::any_of(plans.begin(), plans.end(), [&](const CryptomattePlan& c) {
    return std::find(c.layers.begin(), c.layers.end(), layerName) != c.layers.end();
  });
}

DiffJobs planCryptomatteJobs(const std::vector<CryptomattePlan>& plans,
                             const DiffThresholds& thresholds, DiffResult& result) {
  DiffJobs jobs;
  for (const CryptomattePlan& plan : plans) {
    LayerResult layer = describePlan(plan, thresholds);
    if (layer.threshold.skip) {
      layer.status = DiffStatus::Skipped;
      result.layers.push_back(std::move(layer));
      continue;
    }
    jobs.push_back(std::make_unique<CryptomatteJob>(plan, result.layers.size(), layer.threshold));
    result.layers.push_back(std::move(layer));
  }
  return jobs;
}

}  // namespace pf
