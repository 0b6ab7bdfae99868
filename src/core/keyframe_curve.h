// Keyframed values: a curve through (frame, value) keys, evaluated per component, and
// affine transforms split into scale, rotation and translation so they interpolate per part.
#pragma once

#include <Imath/ImathQuat.h>

#include <optional>
#include <vector>

#include "core/math.h"

namespace pf {

enum class Interpolation {
  Step,    // each key's value holds until the next key
  Linear,  // straight lines between keys
  Smooth,  // Catmull-Rom through the keys: C1, tangents from the neighbouring keys
};

struct Key {
  double frame = 0.0;
  std::vector<double> value;  // the same number of components in every key
};

// The curve at `frame`. Keys are sorted by frame without duplicates (the scene parser
// checks it). Before the first key and after the last the end values hold.
std::vector<double> evaluateCurve(const std::vector<Key>& keys, Interpolation mode, double frame);

using Quat = Imath::Quatf;

// An affine transform as the parts that interpolate well: p' = p * S * R * T.
struct TransformParts {
  Vec3 scale{1.f, 1.f, 1.f};
  Quat rotation;  // unit
  Vec3 translate{0.f, 0.f, 0.f};
};

// The parts of an affine matrix (row-vector convention), or nothing when the matrix shears
// or is singular: such a matrix has no scale-rotate-translate form to interpolate.
std::optional<TransformParts> decomposeTransform(const Mat4& m);
Mat4 composeTransform(const TransformParts& parts);

// Transform keys at `frame`: scale and translation per component in `mode`, the rotation
// by shortest-arc slerp (Linear), held (Step), or a normalized Catmull-Rom over
// hemisphere-aligned quaternions (Smooth, C1).
TransformParts evaluateTransformCurve(const std::vector<double>& frames,
                                      const std::vector<TransformParts>& keys, Interpolation mode,
                                      double frame);

}  // namespace pf
