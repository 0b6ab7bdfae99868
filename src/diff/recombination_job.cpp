// The recombination check of one or both files, strip by strip.
#include "diff/recombination_job.h"

#include <fmt/core.h>

#include "diff/verdict.h"

namespace pf {

namespace {

// One file's check: where its beauty and lighting passes sit in that file's strips.
struct Check {
  size_t result = 0;  // index in DiffResult::recombination
  bool onReference = true;
  LayerThreshold threshold;  // the configured one, widened for lossy storage
  RecombinationPlan plan;
  std::vector<size_t> beautySlots;
  std::vector<std::vector<size_t>> termSlots;
};

struct RecombinationPartial final : DiffPartial {
  std::vector<LayerAccumulator> residuals;  // one per check
};

class RecombinationJob final : public DiffJob {
 public:
  explicit RecombinationJob(std::vector<Check> checks) : checks_(std::move(checks)) {}

  void plan(DiffReads& reads) override {
    for (Check& check : checks_) {
      ReadList& list = check.onReference ? reads.reference : reads.actual;
      for (const ChannelInfo* c : check.plan.beauty) check.beautySlots.push_back(list.add(c));
      for (const auto& term : check.plan.termChannels) {
        check.termSlots.emplace_back();
        for (const ChannelInfo* c : term) check.termSlots.back().push_back(list.add(c));
      }
    }
  }

  std::unique_ptr<DiffPartial> emptyPartial() const override {
    auto partial = std::make_unique<RecombinationPartial>();
    for (const Check& check : checks_) partial->residuals.emplace_back(check.threshold, 3);
    return partial;
  }

  void accumulate(const DiffStrip& strip, DiffPartial& partial) const override {
    std::vector<LayerAccumulator>& residuals =
        static_cast<RecombinationPartial&>(partial).residuals;
    const size_t pixelCount = strip.pixelCount();
    std::vector<float>& sum = *strip.scratch;
    sum.resize(pixelCount * 3);
    for (size_t k = 0; k < checks_.size(); ++k) {
      const Check& check = checks_[k];
      // In identical strips the new file's residual is the reference's when both read
      // the same channels (under the same threshold).
      const Check& first = checks_.front();
      if (strip.identical && !check.onReference && k > 0 &&
          first.beautySlots == check.beautySlots && first.termSlots == check.termSlots &&
          first.threshold == check.threshold) {
        residuals[k] = residuals.front();
        continue;
      }
      auto view = [&](const std::vector<size_t>& slots) {
        return check.onReference ? strip.referenceChannels(slots) : strip.actualChannels(slots);
      };
      std::vector<StripChannels> terms;
      for (const auto& slots : check.termSlots) terms.push_back(view(slots));
      sumTerms(terms, pixelCount, sum.data());
      StripChannels summed;
      for (int c = 0; c < 3; ++c) {
        summed.channel.push_back(sum.data() + c);
        summed.stride.push_back(3);
      }
      residuals[k].add(view(check.beautySlots), summed, strip.geometry, nullptr);
    }
  }

  void merge(DiffPartial& total, const DiffPartial& later) const override {
    std::vector<LayerAccumulator>& into = static_cast<RecombinationPartial&>(total).residuals;
    const std::vector<LayerAccumulator>& from =
        static_cast<const RecombinationPartial&>(later).residuals;
    for (size_t k = 0; k < into.size(); ++k) into[k].merge(from[k]);
  }

  void finish(const DiffPartial& total, DiffResult& result) const override {
    const std::vector<LayerAccumulator>& residuals =
        static_cast<const RecombinationPartial&>(total).residuals;
    for (size_t k = 0; k < checks_.size(); ++k) {
      LayerResult& residual = result.recombination[checks_[k].result].residual;
      residuals[k].finish({"R", "G", "B"}, residual);
      evaluateLayer(residual);
    }
  }

 private:
  std::vector<Check> checks_;  // the reference's first
};

}  // namespace

std::unique_ptr<DiffJob> planRecombinationJob(const RecombinationPlan& reference,
                                              const RecombinationPlan& actual,
                                              const RecombinationRule& rule, DiffResult& result) {
  std::vector<Check> checks;
  for (const RecombinationPlan* plan : {&reference, &actual}) {
    const bool onReference = plan == &reference;
    RecombinationResult r;
    r.file = onReference ? "reference" : "new";
    r.note = plan->note;
    r.residual.name = "recombination";
    r.residual.passClass = PassClass::Beauty;
    r.residual.threshold = recombinationThreshold(rule.fail, rule.warn, *plan);
    if (plan->possible && !plan->lossyCompression.empty())
      r.residual.notes.push_back(fmt::format(
          "stored with lossy {} compression: checked against a relative error of {:g} (and "
          "{:g} absolute), what it may leave",
          plan->lossyCompression, r.residual.threshold.fail.relative,
          r.residual.threshold.fail.abs));
    r.residual.referenceLabel = "beauty";
    r.residual.actualLabel = "sum";
    if (plan->possible) {
      r.checked = true;
      r.lightingLayers = plan->terms;
      checks.push_back(
          {result.recombination.size(), onReference, r.residual.threshold, *plan, {}, {}});
    }
    result.recombination.push_back(std::move(r));
  }
  if (checks.empty()) return nullptr;
  return std::make_unique<RecombinationJob>(std::move(checks));
}

}  // namespace pf
