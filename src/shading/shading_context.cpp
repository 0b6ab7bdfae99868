// The shading context: the hit, the sampler and the scene services a shader sees.
#include "shading/shading_context.h"
#include "core/enum_names.h"

#include <algorithm>

namespace pf {

const char* toString(RayKind k) {
  static constexpr EnumName<RayKind> kNames[] = {
      {RayKind::Camera, "camera"},           {RayKind::Data, "data"},
      {RayKind::Shadow, "shadow"},           {RayKind::Occlusion, "occlusion"},
      {RayKind::Reflection, "reflection"},   {RayKind::Refraction, "refraction"},
      {RayKind::FinalGather, "final_gather"}};
  return nameOf(kNames, k);
}

Vec3 ShadingContext::spawnOrigin(const Vec3& dir) const {
  Vec3 above, below;
  spawnOrigins(above, below);
  return spawnOriginFrom(above, below, dir);
}

void ShadingContext::spawnOrigins(Vec3& above, Vec3& below) const {
  // Offset along the geometric normal, scaled with the magnitude of P: the
  // hit position's float error grows with it (no acne at any scene scale).
  const Vec3& p = hit.P;
  float scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1e-2f});
  float eps = 2e-5f * scale;
  above = p + hit.Ng * eps;
  below = p - hit.Ng * eps;
}

ShadingContext ShadingContext::child(uint64_t sampleId) const {
  ShadingContext c(*scene_, pathKey_.with(sampleId).with(pixelSample_), 0);
  c.reflectionDepth = reflectionDepth;
  c.refractionDepth = refractionDepth;
  c.insideGlossySamples = insideGlossySamples;
  c.insideFinalGather = insideFinalGather;
  c.hit.time = hit.time;  // a secondary ray flies when its parent did
  return c;
}

FinalGatherResult ShadingContext::finalGather() const {
  if (!finalGatherCached_ || finalGatherP_ != hit.P || finalGatherN_ != hit.N) {
    finalGather_ = scene_->finalGather(*this);
    finalGatherP_ = hit.P;
    finalGatherN_ = hit.N;
    finalGatherCached_ = true;
  }
  return finalGather_;
}

}  // namespace pf
