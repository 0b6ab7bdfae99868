// The named contributions a shader reports ("terms"). The Film maps terms to
// passes; beauty is the sum of the lighting terms, so it cannot drift from them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/color.h"
#include "passes/pass_class.h"

namespace pf {

enum class Term : int {
  // Lighting terms, in the order beauty sums them.
  Ambient,
  Diffuse,
  Specular,
  Indirect,
  GlossyReflection,
  GlossyRefraction,
  Emission,    // a shader's result not split into terms (e.g. a texture used as material)
  Background,  // environment seen directly by camera rays
  // Utility terms: written at primary hits, not part of beauty.
  Occlusion,
  ReflectionOcclusion,
  BentNormal,
  Count,
};

constexpr int kTermCount = static_cast<int>(Term::Count);
constexpr int kLightingTermCount = static_cast<int>(Term::Background) + 1;

inline bool isLightingTerm(Term t) {
  return static_cast<int>(t) < kLightingTermCount;
}

// The pass each term is written as, in the pass registry's order (passes/pass_registry.cpp
// makes one row of each, after beauty): lighting terms sum into beauty in this order. Adding
// a lighting pass is its enum value above and its row here (then regenerate docs/passes.md).
struct TermPass {
  Term term;
  const char* name;
  PassClass passClass;     // Lighting or Utility; lighting passes are RGB, utility RGBA
  bool splitByLightGroup;  // one pass per light group too (TermSink keeps a share)
  const char* doc;
};

inline constexpr TermPass kTermPasses[] = {
    {Term::Ambient, "ambient", PassClass::Lighting, false,
     "`ambience × ambient` of the illumination shaders"},
    {Term::Diffuse, "diffuse", PassClass::Lighting, true,
     "direct diffuse light, summed over lights"},
    {Term::Specular, "specular", PassClass::Lighting, true,
     "direct specular / glossy (Ward) highlights"},
    {Term::Indirect, "indirect", PassClass::Lighting, false, "final-gather irradiance × diffuse"},
    {Term::GlossyReflection, "glossy_reflection", PassClass::Lighting, false,
     "what `mib_glossy_reflection` adds on its base material"},
    {Term::GlossyRefraction, "glossy_refraction", PassClass::Lighting, false,
     "what `mib_glossy_refraction` adds on its top material (deep material included)"},
    {Term::Emission, "emission", PassClass::Lighting, false,
     "what glows: `passforge_emitter` (MTL `Ke`), and the result of a material that is not an "
     "illumination/glossy shader (a texture or `mib_amb_occlusion` used as the material)"},
    {Term::Background, "background", PassClass::Lighting, false,
     "the environment seen directly by camera rays (alpha 0 there)"},
    {Term::Occlusion, "occlusion", PassClass::Utility, false,
     "`mib_amb_occlusion` with `reflective` off, at camera hits, however it is wired"},
    {Term::ReflectionOcclusion, "reflection_occlusion", PassClass::Utility, false,
     "the same with `reflective` on"},
    {Term::BentNormal, "bent_normal", PassClass::Utility, false,
     "world-space bent normal of a `mib_amb_occlusion` with `reflective` off, in any "
     "`output_mode` (it has the probe directions anyway), encoded `(b + 1) / 2` like output "
     "mode 2, occlusion in A"},
};

// The terms TermSink also splits per light group: the rows split by light group.
// Spelled out rather than looked up in kTermPasses: GCC 12 stops vectorizing the shaders'
// light loop around a table lookup here (illuminate ran 16 % more instructions). TermSink
// keeps exactly these two shares; the assertion below ties them to the rows.
constexpr bool hasLightGroupShare(Term t) {
  return t == Term::Diffuse || t == Term::Specular;
}

constexpr bool termRowsMatchLightGroupShares() {
  for (const TermPass& row : kTermPasses)
    if (row.splitByLightGroup != hasLightGroupShare(row.term)) return false;
  return true;
}
static_assert(termRowsMatchLightGroupShares(),
              "a term row split by light group needs a share in TermSink (hasLightGroupShare)");

// What one camera sample's primary hit contributed, per term and light group.
class TermSink {
 public:
  explicit TermSink(int lightGroupCount = 0)
      : groupDiffuse_(lightGroupCount), groupSpecular_(lightGroupCount) {}

  void add(Term t, const Color& c) {
    terms_[static_cast<int>(t)] += c;
    written_ |= bitOf(t);
  }
  // Utility terms hold one value per hit: the last shader that computed it wins.
  void set(Term t, const Color& c) {
    terms_[static_cast<int>(t)] = c;
    written_ |= bitOf(t);
  }
  // Per-light-group share of the diffuse/specular terms (group < 0: none).
  // Any other term throws std::logic_error: it has no light-group passes.
  void addGroup(Term t, int group, const Color& c);

  const Color& get(Term t) const { return terms_[static_cast<int>(t)]; }
  // Throws std::logic_error for a term without light-group share.
  const std::vector<Color>& groupTerms(Term t) const;
  int lightGroupCount() const { return static_cast<int>(groupDiffuse_.size()); }
  void clear();
  // Adds every term and group term of `sample` (same light groups) with each non-finite
  // channel replaced by 0; returns how many were replaced.
  uint64_t addFinite(const TermSink& sample);
  // Every term and group term times k (as added to a cleared sink: -0 becomes +0).
  void scale(float k);

 private:
  [[noreturn]] static void throwNoLightGroupShare(Term t);
  static uint32_t bitOf(Term t) { return 1u << static_cast<int>(t); }

  std::array<Color, kTermCount> terms_{};
  // The terms add()/set() wrote since the last clear(); every other term is +0, so a
  // sample's clear() and addFinite() skip them (adding +0 changes no sum: a sum starts at
  // +0 and never becomes -0).
  uint32_t written_ = 0;
  std::vector<Color> groupDiffuse_, groupSpecular_;
};

inline void TermSink::throwNoLightGroupShare(Term t) {
  throw std::logic_error("term " + std::to_string(static_cast<int>(t)) +
                         " has no light-group share (only diffuse and specular do)");
}

inline const std::vector<Color>& TermSink::groupTerms(Term t) const {
  if (!hasLightGroupShare(t)) throwNoLightGroupShare(t);
  return t == Term::Specular ? groupSpecular_ : groupDiffuse_;
}

inline void TermSink::addGroup(Term t, int group, const Color& c) {
  if (!hasLightGroupShare(t)) throwNoLightGroupShare(t);
  if (group < 0 || group >= lightGroupCount()) return;
  (t == Term::Specular ? groupSpecular_ : groupDiffuse_)[group] += c;
}

namespace detail {
// into[i] += from[i] for n channels, a non-finite one as 0; returns how many were not finite.
// Branch-free, so the loop vectorizes.
inline uint64_t addFiniteChannels(float* into, const float* from, size_t n) {
  uint64_t bad = 0;
  for (size_t i = 0; i < n; ++i) {
    const float v = from[i];
    const bool finite = std::fabs(v) <= std::numeric_limits<float>::max();  // false for NaN
    bad += finite ? 0u : 1u;
    into[i] += finite ? v : 0.f;
  }
  return bad;
}

// addFiniteChannels(&into.r, &from.r, 4) in four-lane vector operations (GCC and Clang
// vector extensions): the same sums, the same count.
inline uint64_t addFiniteColor(Color& into, const Color& from) {
  using Floats = float __attribute__((vector_size(16)));
  using Ints = int32_t __attribute__((vector_size(16)));
  Floats sum, value;
  Ints bits;
  std::memcpy(&sum, &into.r, sizeof sum);  // a Color is four packed floats
  std::memcpy(&value, &from.r, sizeof value);
  std::memcpy(&bits, &from.r, sizeof bits);
  // |v| <= FLT_MAX: the magnitude's bits below infinity's (NaN's are above): -1 or 0.
  const Ints finite = (bits & 0x7fffffff) < 0x7f800000;
  Ints kept;
  std::memcpy(&kept, &value, sizeof kept);
  kept &= finite;  // a non-finite channel becomes +0
  Floats add;
  std::memcpy(&add, &kept, sizeof add);
  sum += add;
  std::memcpy(&into.r, &sum, sizeof sum);
  return static_cast<uint64_t>(4 + finite[0] + finite[1] + finite[2] + finite[3]);
}
}  // namespace detail

inline uint64_t TermSink::addFinite(const TermSink& sample) {
  static_assert(sizeof(Color) == 4 * sizeof(float), "a Color is four packed floats");
  static_assert(kTermCount <= 32, "written_ has a bit per term");
  uint64_t bad = 0;
  for (uint32_t left = sample.written_; left != 0; left &= left - 1) {
    const int t = __builtin_ctz(left);
    bad += detail::addFiniteColor(terms_[t], sample.terms_[t]);
  }
  written_ |= sample.written_;
  const size_t groups = std::min(groupDiffuse_.size(), sample.groupDiffuse_.size());
  if (groups > 0) {
    bad += detail::addFiniteChannels(&groupDiffuse_[0].r, &sample.groupDiffuse_[0].r, 4 * groups);
    bad += detail::addFiniteChannels(&groupSpecular_[0].r, &sample.groupSpecular_[0].r, 4 * groups);
  }
  return bad;
}

inline void TermSink::scale(float k) {
  for (Color& c : terms_)
    for (int i = 0; i < 4; ++i) c[i] = 0.f + c[i] * k;
  for (std::vector<Color>* group : {&groupDiffuse_, &groupSpecular_})
    for (Color& c : *group)
      for (int i = 0; i < 4; ++i) c[i] = 0.f + c[i] * k;
}

inline void TermSink::clear() {
  for (uint32_t left = written_; left != 0; left &= left - 1) terms_[__builtin_ctz(left)] = Color();
  written_ = 0;
  for (Color& c : groupDiffuse_) c = Color();
  for (Color& c : groupSpecular_) c = Color();
}

}  // namespace pf
