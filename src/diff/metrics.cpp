// Per-layer comparison statistics, accumulated strip by strip.
#include "diff/metrics.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace pf {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

uint32_t bits(float f) {
  return std::bit_cast<uint32_t>(f);
}

// Matching non-finite values (NaN with NaN, +Inf with +Inf) are not errors.
bool nonFiniteMatch(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b;  // both infinite here (or one finite: then false)
}

// The error relative to the fail level: 1 at the level.
float normalizedError(const Tolerance& t, double absDiff, float a, float b) {
  double level = std::max(t.abs, t.relative * 0.5 * (std::abs(double(a)) + std::abs(double(b))));
  if (level > 0) return float(absDiff / level);
  return absDiff > 0 ? 2.f : 0.f;
}

}  // namespace

double angleDegrees(const float* a, size_t strideA, const float* b, size_t strideB) {
  double ax = a[0], ay = a[strideA], az = a[2 * strideA];
  double bx = b[0], by = b[strideB], bz = b[2 * strideB];
  bool zeroA = ax == 0 && ay == 0 && az == 0;
  bool zeroB = bx == 0 && by == 0 && bz == 0;
  if (zeroA || zeroB) return zeroA == zeroB ? 0.0 : 180.0;
  // atan2 of |a x b| and a.b stays accurate for tiny angles, unlike acos.
  double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
  double dot = ax * bx + ay * by + az * bz;
  return std::atan2(cross, dot) * (180.0 / 3.14159265358979323846);
}

LayerAccumulator::LayerAccumulator(const LayerThreshold& threshold, size_t channelCount)
    : threshold_(threshold), sums_(channelCount) {
  if (threshold_.mode == CompareMode::Angular) {
    angular_ = channelCount == 3;
    angularFallback_ = !angular_;
    if (angularFallback_) threshold_.mode = CompareMode::Tolerance;
  }
}

void LayerAccumulator::add(const StripChannels& ref, const StripChannels& actual,
                           const StripGeometry& g, float* pixelError) {
  const size_t n = size_t(g.width) * size_t(g.rows);
  // Byte-identical data (the common case in a regression run) skips the metrics.
  bool same = true;
  for (size_t c = 0; c < sums_.size() && same; ++c) {
    const float* a = ref.channel[c];
    const float* b = actual.channel[c];
    const size_t sa = ref.stride[c], sb = actual.stride[c];
    if (sa == 1 && sb == 1) {
      same = std::memcmp(a, b, n * sizeof(float)) == 0;
    } else {
      for (size_t i = 0; i < n; ++i)
        if (bits(a[i * sa]) != bits(b[i * sb])) {
          same = false;
          break;
        }
    }
  }
  if (same) {
    addIdentical(ref, g, pixelError);
  } else {
    pixels_ += n;
    addDiffering(ref, actual, g, pixelError);
  }
}

void scanIdentical(const float* data, size_t pixelCount, size_t slots,
                   std::vector<IdenticalStats>& stats) {
  std::vector<uint8_t> same;
  scanStrip(data, data, pixelCount, slots, stats, same);
}

void scanStrip(const float* ref, const float* actual, size_t pixelCount, size_t slots,
               std::vector<IdenticalStats>& stats, std::vector<uint8_t>& same) {
  stats.assign(slots, IdenticalStats{});
  // |value| as bits: ordered like the floats, and >= 0x7f800000 exactly for NaN and Inf.
  std::vector<uint32_t> peak(slots, 0u), differ(slots, 0u);
  std::vector<uint64_t> nonFinite(slots, 0u);
  for (size_t p = 0; p < pixelCount; ++p) {
    const float* a = ref + p * slots;
    const float* b = actual + p * slots;
    for (size_t s = 0; s < slots; ++s) {
      const uint32_t bitsA = bits(a[s]);
      differ[s] |= bitsA ^ bits(b[s]);
      const uint32_t magnitude = bitsA & 0x7fffffffu;
      if (magnitude < 0x7f800000u) {
        peak[s] = std::max(peak[s], magnitude);
      } else {
        ++nonFinite[s];
        if (magnitude > 0x7f800000u) ++stats[s].nan;
      }
    }
  }
  same.resize(slots);
  for (size_t s = 0; s < slots; ++s) {
    same[s] = differ[s] == 0;
    stats[s].inf = nonFinite[s] - stats[s].nan;
    stats[s].finite = pixelCount - nonFinite[s];
    stats[s].peak = std::bit_cast<float>(peak[s]);
  }
}

void LayerAccumulator::addIdentical(const StripChannels& ref, const StripGeometry& g,
                                    float* pixelError) {
  const size_t n = size_t(g.width) * size_t(g.rows);
  std::vector<IdenticalStats> stats(sums_.size());
  std::vector<const IdenticalStats*> pointers;
  for (size_t c = 0; c < sums_.size(); ++c) {
    const float* a = ref.channel[c];
    const size_t sa = ref.stride[c];
    IdenticalStats& st = stats[c];
    for (size_t i = 0; i < n; ++i) {
      const float v = a[i * sa];
      if (std::isfinite(v)) {
        st.peak = std::max(st.peak, std::abs(v));
        ++st.finite;
      } else if (std::isnan(v)) {
        ++st.nan;
      } else {
        ++st.inf;
      }
    }
    pointers.push_back(&st);
  }
  addIdentical(pointers, g, pixelError);
}

void LayerAccumulator::addIdentical(const std::vector<const IdenticalStats*>& channels,
                                    const StripGeometry& g, float* pixelError) {
  const size_t n = size_t(g.width) * size_t(g.rows);
  pixels_ += n;
  for (size_t c = 0; c < sums_.size(); ++c) {
    Sums& s = sums_[c];
    const IdenticalStats& st = *channels[c];
    s.compared += st.finite;
    s.peak = std::max(s.peak, double(st.peak));
    s.nanRef += st.nan;
    s.nanNew += st.nan;
    s.infRef += st.inf;
    s.infNew += st.inf;
  }
  if (pixelError) std::fill(pixelError, pixelError + n, 0.f);
}

void LayerAccumulator::addDiffering(const StripChannels& ref, const StripChannels& actual,
                                    const StripGeometry& g, float* pixelError) {
  const size_t nc = sums_.size();
  const Tolerance& fail = threshold_.fail;
  const Tolerance& warn = threshold_.warn;
  size_t i = 0;
  for (int row = 0; row < g.rows; ++row) {
    const int y = g.y0 + row;
    for (int col = 0; col < g.width; ++col, ++i) {
      const int x = g.x0 + col;
      bool pixelFails = false, pixelWarns = false, pixelFinite = true;
      float error = 0;
      for (size_t c = 0; c < nc; ++c) {
        Sums& s = sums_[c];
        const float a = ref.channel[c][i * ref.stride[c]];
        const float b = actual.channel[c][i * actual.stride[c]];
        if (bits(a) != bits(b)) s.identical = false;
        const bool finiteA = std::isfinite(a), finiteB = std::isfinite(b);
        if (!finiteA || !finiteB) {
          pixelFinite = false;
          if (std::isnan(a))
            ++s.nanRef;
          else if (!finiteA)
            ++s.infRef;
          if (std::isnan(b))
            ++s.nanNew;
          else if (!finiteB)
            ++s.infNew;
          if (!nonFiniteMatch(a, b)) {
            if (s.mismatches++ == 0) {
              s.mismatchX = x;
              s.mismatchY = y;
              s.refAtMismatch = a;
              s.newAtMismatch = b;
            }
            ++s.overFail;
            ++s.overWarn;
            pixelFails = pixelWarns = true;
            error = kInf;
          }
          continue;
        }
        // Subtract in float first, as idiff does, so the max errors agree exactly.
        const double f = std::abs(double(a - b));
        ++s.compared;
        s.sumAbs += f;
        s.sumSq += f * f;
        const double mag = std::abs(double(a)) + std::abs(double(b));
        if (mag > 0) s.sumSmape += 2.0 * f / mag;
        s.peak = std::max(s.peak, std::max(std::abs(double(a)), std::abs(double(b))));
        if (f > s.maxAbs) {
          s.maxAbs = f;
          s.maxX = x;
          s.maxY = y;
          s.refAtMax = a;
          s.newAtMax = b;
        }
        if (!angular_) {
          if (isOver(fail, f, a, b)) {
            ++s.overFail;
            pixelFails = true;
          }
          if (isOver(warn, f, a, b)) {
            ++s.overWarn;
            pixelWarns = true;
          }
          if (pixelError) error = std::max(error, normalizedError(fail, f, a, b));
        }
      }
      if (angular_ && pixelFinite) {
        float va[3], vb[3];
        for (int c = 0; c < 3; ++c) {
          va[c] = ref.channel[c][i * ref.stride[c]];
          vb[c] = actual.channel[c][i * actual.stride[c]];
        }
        const double angle = angleDegrees(va, 1, vb, 1);
        if (angle > maxAngle_) {
          maxAngle_ = angle;
          angleX_ = x;
          angleY_ = y;
          std::copy(va, va + 3, angleRef_);
          std::copy(vb, vb + 3, angleNew_);
        }
        if (angle > fail.abs) pixelFails = true;
        if (angle > warn.abs) pixelWarns = true;
        if (pixelError && error != kInf)
          error = fail.abs > 0 ? float(angle / fail.abs) : (angle > 0 ? 2.f : 0.f);
      }
      failPixels_ += pixelFails;
      warnPixels_ += pixelWarns;
      if (pixelError) pixelError[i] = error;
    }
  }
}

void LayerAccumulator::merge(const LayerAccumulator& later) {
  for (size_t c = 0; c < sums_.size(); ++c) {
    Sums& s = sums_[c];
    const Sums& o = later.sums_[c];
    s.compared += o.compared;
    s.sumAbs += o.sumAbs;
    s.sumSq += o.sumSq;
    s.sumSmape += o.sumSmape;
    if (o.maxAbs > s.maxAbs) {
      s.maxAbs = o.maxAbs;
      s.maxX = o.maxX;
      s.maxY = o.maxY;
      s.refAtMax = o.refAtMax;
      s.newAtMax = o.newAtMax;
    }
    s.peak = std::max(s.peak, o.peak);
    s.overFail += o.overFail;
    s.overWarn += o.overWarn;
    s.nanRef += o.nanRef;
    s.nanNew += o.nanNew;
    s.infRef += o.infRef;
    s.infNew += o.infNew;
    if (s.mismatches == 0 && o.mismatches > 0) {
      s.mismatchX = o.mismatchX;
      s.mismatchY = o.mismatchY;
      s.refAtMismatch = o.refAtMismatch;
      s.newAtMismatch = o.newAtMismatch;
    }
    s.mismatches += o.mismatches;
    s.identical = s.identical && o.identical;
  }
  pixels_ += later.pixels_;
  failPixels_ += later.failPixels_;
  warnPixels_ += later.warnPixels_;
  if (later.maxAngle_ > maxAngle_) {
    maxAngle_ = later.maxAngle_;
    angleX_ = later.angleX_;
    angleY_ = later.angleY_;
    std::copy(later.angleRef_, later.angleRef_ + 3, angleRef_);
    std::copy(later.angleNew_, later.angleNew_ + 3, angleNew_);
  }
}

void LayerAccumulator::finish(const std::vector<std::string>& channelNames,
                              LayerResult& out) const {
  out.threshold = threshold_;
  out.pixels = pixels_;
  out.failPixels = failPixels_;
  out.warnPixels = warnPixels_;
  out.maxAngle = maxAngle_;
  out.angleX = angleX_;
  out.angleY = angleY_;
  out.identical = true;
  out.channels.clear();
  out.worst = WorstPixel{};
  bool worstIsMismatch = false;
  for (size_t c = 0; c < sums_.size(); ++c) {
    const Sums& s = sums_[c];
    ChannelResult r;
    r.name = c < channelNames.size() ? channelNames[c] : std::to_string(c);
    r.identical = s.identical;
    r.compared = s.compared;
    r.maxAbs = s.maxAbs;
    r.maxX = s.maxX;
    r.maxY = s.maxY;
    r.refAtMax = s.refAtMax;
    r.newAtMax = s.newAtMax;
    if (s.compared > 0) {
      r.meanAbs = s.sumAbs / double(s.compared);
      r.rmse = std::sqrt(s.sumSq / double(s.compared));
      r.smape = s.sumSmape / double(s.compared);
    }
    const double peak = s.peak > 0 ? s.peak : 1.0;
    r.psnr = r.rmse > 0 ? 20.0 * std::log10(peak / r.rmse) : kUnlimited;
    r.overFail = s.overFail;
    r.overWarn = s.overWarn;
    r.nanRef = s.nanRef;
    r.nanNew = s.nanNew;
    r.infRef = s.infRef;
    r.infNew = s.infNew;
    r.nonFiniteMismatches = s.mismatches;
    r.mismatchX = s.mismatchX;
    r.mismatchY = s.mismatchY;
    r.refAtMismatch = s.refAtMismatch;
    r.newAtMismatch = s.newAtMismatch;
    out.identical = out.identical && s.identical;

    // Worst pixel: the first NaN/Inf mismatch, else the largest error.
    if (s.mismatches > 0 && !worstIsMismatch) {
      worstIsMismatch = true;
      out.worst = {s.mismatchX,       s.mismatchY,       r.name,
                   {s.refAtMismatch}, {s.newAtMismatch}, kUnlimited};
    } else if (!worstIsMismatch && !angular_ && s.maxAbs > out.worst.error) {
      out.worst = {s.maxX, s.maxY, r.name, {s.refAtMax}, {s.newAtMax}, s.maxAbs};
    }
    out.channels.push_back(std::move(r));
  }
  if (angular_ && !worstIsMismatch && maxAngle_ > 0) {
    out.worst = {angleX_,
                 angleY_,
                 "angle",
                 {angleRef_[0], angleRef_[1], angleRef_[2]},
                 {angleNew_[0], angleNew_[1], angleNew_[2]},
                 maxAngle_};
  }
}

}  // namespace pf
