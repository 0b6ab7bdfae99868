// Keyframed values: step, linear and Catmull-Rom curves; transforms per part.
#include "core/keyframe_curve.h"

#include <Imath/ImathMatrixAlgo.h>

#include <cmath>

namespace pf {
namespace {

// The segment [i, i + 1] holding `frame`, and the position in it (0..1). The caller has
// handled frames outside the keys.
size_t segmentOf(const std::vector<double>& frames, double frame, double& u) {
  size_t i = 0;
  while (i + 2 < frames.size() && frame >= frames[i + 1]) ++i;
  u = (frame - frames[i]) / (frames[i + 1] - frames[i]);
  return i;
}

// The tangent (value per frame) at key k of a Catmull-Rom curve with uneven key spacing:
// the slope between the neighbouring keys, one-sided at the ends.
double tangentAt(const std::vector<double>& frames, const std::vector<double>& values, size_t k) {
  const size_t last = frames.size() - 1;
  const size_t a = k == 0 ? 0 : k - 1, b = k == last ? last : k + 1;
  return (values[b] - values[a]) / (frames[b] - frames[a]);
}

// Cubic Hermite between p0 and p1 with tangents m0, m1 (per frame) over `span` frames.
double hermite(double p0, double p1, double m0, double m1, double span, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * span * m0 + (-2 * u3 + 3 * u2) * p1 +
         (u3 - u2) * span * m1;
}

// One component through its keys.
double evaluateScalar(const std::vector<double>& frames, const std::vector<double>& values,
                      Interpolation mode, double frame) {
  if (frame <= frames.front()) return values.front();
  if (frame >= frames.back()) return values.back();
  double u = 0.0;
  const size_t i = segmentOf(frames, frame, u);
  switch (mode) {
    case Interpolation::Step:
      return values[i];
    case Interpolation::Linear:
      return values[i] + (values[i + 1] - values[i]) * u;
    case Interpolation::Smooth:
      return hermite(values[i], values[i + 1], tangentAt(frames, values, i),
                     tangentAt(frames, values, i + 1), frames[i + 1] - frames[i], u);
  }
  return values[i];
}

std::vector<double> component(const std::vector<std::vector<double>>& values, size_t c) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const std::vector<double>& v : values) out.push_back(v[c]);
  return out;
}

}  // namespace

std::vector<double> evaluateCurve(const std::vector<Key>& keys, Interpolation mode, double frame) {
  if (keys.empty()) return {};
  if (keys.size() == 1) return keys.front().value;
  std::vector<double> frames;
  std::vector<std::vector<double>> values;
  for (const Key& k : keys) {
    frames.push_back(k.frame);
    values.push_back(k.value);
  }
  std::vector<double> out(keys.front().value.size());
  for (size_t c = 0; c < out.size(); ++c)
    out[c] = evaluateScalar(frames, component(values, c), mode, frame);
  return out;
}

std::optional<TransformParts> decomposeTransform(const Mat4& m) {
  if (m[0][3] != 0.f || m[1][3] != 0.f || m[2][3] != 0.f || m[3][3] != 1.f) return std::nullopt;
  Imath::M44f rs = m;
  Imath::V3f scale, shear;
  // Imath removes scale and shear from the upper 3x3, leaving a rotation.
  if (!Imath::extractAndRemoveScalingAndShear(rs, scale, shear, false)) return std::nullopt;
  const float tolerance = 1e-4f;
  if (std::fabs(shear.x) > tolerance || std::fabs(shear.y) > tolerance ||
      std::fabs(shear.z) > tolerance)
    return std::nullopt;
  TransformParts parts;
  parts.scale = scale;
  rs[3][0] = rs[3][1] = rs[3][2] = 0.f;
  parts.rotation = Imath::extractQuat(rs).normalized();
  parts.translate = Vec3(m[3][0], m[3][1], m[3][2]);
  // The composed matrix must give back the original: anything else is not S * R * T.
  const Mat4 back = composeTransform(parts);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (std::fabs(back[r][c] - m[r][c]) > 1e-3f * (1.f + std::fabs(m[r][c]))) return std::nullopt;
  return parts;
}

Mat4 composeTransform(const TransformParts& parts) {
  Mat4 s, t;
  s.setScale(parts.scale);
  t.setTranslation(parts.translate);
  return s * parts.rotation.toMatrix44() * t;
}

TransformParts evaluateTransformCurve(const std::vector<double>& frames,
                                      const std::vector<TransformParts>& keys, Interpolation mode,
                                      double frame) {
  if (keys.size() == 1 || frame <= frames.front()) return keys.front();
  if (frame >= frames.back()) return keys.back();
  std::vector<Key> scale, translate, rotation;
  // Neighbouring quaternions on the same hemisphere, so every segment is the short way.
  std::vector<Quat> aligned;
  for (size_t k = 0; k < keys.size(); ++k) {
    const TransformParts& p = keys[k];
    scale.push_back({frames[k], {p.scale.x, p.scale.y, p.scale.z}});
    translate.push_back({frames[k], {p.translate.x, p.translate.y, p.translate.z}});
    Quat q = p.rotation;
    if (!aligned.empty() && (aligned.back() ^ q) < 0.f) q = -q;
    aligned.push_back(q);
    rotation.push_back({frames[k], {q.r, q.v.x, q.v.y, q.v.z}});
  }
  auto vec = [](const std::vector<double>& v) {
    return Vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  };
  TransformParts out;
  out.scale = vec(evaluateCurve(scale, mode, frame));
  out.translate = vec(evaluateCurve(translate, mode, frame));
  if (mode == Interpolation::Smooth) {
    const std::vector<double> q = evaluateCurve(rotation, mode, frame);
    out.rotation = Quat(static_cast<float>(q[0]), static_cast<float>(q[1]),
                        static_cast<float>(q[2]), static_cast<float>(q[3]))
                       .normalized();
  } else {
    double u = 0.0;
    const size_t i = segmentOf(frames, frame, u);
    out.rotation = mode == Interpolation::Step
                       ? aligned[i]
                       : Imath::slerpShortestArc(aligned[i], aligned[i + 1], static_cast<float>(u));
  }
  return out;
}

}  // namespace pf
