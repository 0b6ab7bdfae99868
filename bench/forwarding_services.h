// A SceneServices that hands every call to a render scene: the benches derive
// from it to log the rays the renderer traces, overriding only those calls.
#pragma once

#include "render/render_scene.h"

namespace pf::bench {

class ForwardingServices : public SceneServices {
 public:
  explicit ForwardingServices(const RenderScene& scene) : scene_(scene) {}

  TraceResult trace(const ShadingContext& from, const Vec3& dir, RayKind kind, float maxDistance,
                    uint64_t sampleId) const override {
    return scene_.trace(from, dir, kind, maxDistance, sampleId);
  }
  bool probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time, RayKind kind,
             ProbeHit& out) const override {
    return scene_.probe(origin, dir, tnear, tfar, time, kind, out);
  }
  bool occluded(const Vec3& origin, const Vec3& dir, float maxDistance, float time) const override {
    return scene_.occluded(origin, dir, maxDistance, time);
  }
  Color environment(const ShadingContext& ctx, const Vec3& dir,
                    const Shader* shader) const override {
    return scene_.environment(ctx, dir, shader);
  }
  const std::vector<const Light*>& lights() const override { return scene_.lights(); }
  const std::vector<int>& instanceLights(int i) const override { return scene_.instanceLights(i); }
  bool shadowsEnabled() const override { return scene_.shadowsEnabled(); }
  const Mat4& worldToCamera() const override { return scene_.worldToCamera(); }
  int maxReflectionDepth() const override { return scene_.maxReflectionDepth(); }
  int maxRefractionDepth() const override { return scene_.maxRefractionDepth(); }
  bool finalGatherEnabled() const override { return scene_.finalGatherEnabled(); }

 protected:
  const RenderScene& scene_;
};

}  // namespace pf::bench
