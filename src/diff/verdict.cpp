// Pass, warn or fail of one compared layer from its statistics.
#include "diff/verdict.h"
#include "core/enum_names.h"

#include <fmt/core.h>

#include <cmath>

namespace pf {

const char* toString(DiffStatus s) {
  static constexpr EnumName<DiffStatus> kNames[] = {{DiffStatus::Pass, "pass"},
                                                    {DiffStatus::Warn, "warn"},
                                                    {DiffStatus::Fail, "fail"},
                                                    {DiffStatus::Skipped, "skipped"}};
  return nameOf(kNames, s, "pass");
}

int diffExitCode(const DiffResult& r, bool warnIsError) {
  if (!r.readable) return kDiffUnreadable;
  if (r.layout.mismatch(r.allowAddedLayers)) return kDiffLayoutMismatch;
  if (r.status == DiffStatus::Fail) return kDiffFail;
  if (r.status == DiffStatus::Warn && warnIsError) return kDiffWarn;
  return kDiffPass;
}

namespace {

std::string value(float v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  return fmt::format("{:.7g}", v);
}

std::string values(const std::vector<float>& v) {
  if (v.size() == 1) return value(v[0]);
  std::string s = "(";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + value(v[i]);
  return s + ")";
}

std::string describeLevel(const Tolerance& t, CompareMode mode) {
  if (mode == CompareMode::Exact) return "exact";
  if (mode == CompareMode::Angular) return fmt::format("{:g} degrees", t.abs);
  if (t.relative > 0) return fmt::format("abs {:g} and relative {:g}", t.abs, t.relative);
  return fmt::format("abs {:g}", t.abs);
}

// The worst pixel among finite errors (layer.worst may be a NaN mismatch).
WorstPixel largestFiniteError(const LayerResult& layer) {
  if (std::isfinite(layer.worst.error)) return layer.worst;
  WorstPixel w;
  if (layer.threshold.mode == CompareMode::Angular) {
    w.x = layer.angleX;
    w.y = layer.angleY;
    w.channel = "angle";
    w.error = layer.maxAngle;
    return w;
  }
  for (const ChannelResult& c : layer.channels)
    if (c.maxAbs > w.error) w = {c.maxX, c.maxY, c.name, {c.refAtMax}, {c.newAtMax}, c.maxAbs};
  return w;
}

// Appends the reasons of one level; returns whether the level is reached.
bool checkLevel(LayerResult& layer, const Tolerance& t, uint64_t overPixels, const char* level,
                const char* hardKey) {
  bool reached = false;
  const double percent = layer.pixels ? 100.0 * double(overPixels) / double(layer.pixels) : 0;
  const WorstPixel worst = largestFiniteError(layer);
  const double maxError = worst.error;
  if (double(overPixels) > t.percent / 100.0 * double(layer.pixels)) {
    reached = true;
    std::string allowed = t.percent > 0 ? fmt::format(", {:g}% allowed", t.percent) : "";
    std::string what = layer.threshold.mode == CompareMode::Angular ? "max angle" : "max error";
    layer.reasons.push_back(fmt::format(
        "{} pixel{} ({:.4g}%) over the {} level ({}{}); {} {:.7g} at {}", overPixels,
        overPixels == 1 ? "" : "s", percent, level, describeLevel(t, layer.threshold.mode), allowed,
        what, maxError, describeWorstPixel(worst, layer.referenceLabel, layer.actualLabel)));
  }
  if (std::isfinite(maxError) && maxError > t.hard) {
    reached = true;
    layer.reasons.push_back(fmt::format(
        "{} {:.7g} at {} exceeds {} {:g}",
        layer.threshold.mode == CompareMode::Angular ? "max angle" : "max error", maxError,
        describeWorstPixel(worst, layer.referenceLabel, layer.actualLabel), hardKey, t.hard));
  }
  return reached;
}

}  // namespace

std::string describeWorstPixel(const WorstPixel& w, const std::string& referenceLabel,
                               const std::string& actualLabel) {
  if (w.x < 0) return "no pixel";
  return fmt::format("({}, {}) {}: {} {}, {} {}", w.x, w.y,
                     w.channel == "angle" ? std::string("vector") : "channel " + w.channel,
                     referenceLabel, values(w.reference), actualLabel, values(w.actual));
}

void evaluateLayer(LayerResult& layer) {
  bool fails = false;
  for (const ChannelResult& c : layer.channels) {
    if (c.nonFiniteMismatches == 0) continue;
    fails = true;
    const char* kind = std::isnan(c.refAtMismatch) || std::isnan(c.newAtMismatch) ? "NaN" : "Inf";
    layer.reasons.push_back(fmt::format(
        "{} mismatch in channel {}: {} pixel{}, first at ({}, {}): {} {}, {} {}", kind, c.name,
        c.nonFiniteMismatches, c.nonFiniteMismatches == 1 ? "" : "s", c.mismatchX, c.mismatchY,
        layer.referenceLabel, value(c.refAtMismatch), layer.actualLabel, value(c.newAtMismatch)));
  }
  const LayerThreshold& t = layer.threshold;
  // Mismatched NaNs are already counted as pixels over; do not repeat them as a level.
  uint64_t mismatchPixels = 0;
  for (const ChannelResult& c : layer.channels)
    mismatchPixels = std::max(mismatchPixels, c.nonFiniteMismatches);
  const bool onlyMismatches = fails && layer.failPixels <= mismatchPixels;
  if (!onlyMismatches)
    fails = checkLevel(layer, t.fail, layer.failPixels, "fail", "hardFail") || fails;
  bool warns = false;
  if (!fails) warns = checkLevel(layer, t.warn, layer.warnPixels, "warn", "hardWarn");
  layer.status = fails ? DiffStatus::Fail : warns ? DiffStatus::Warn : DiffStatus::Pass;
}

}  // namespace pf
