// Everything a shader sees of the point it shades and the scene around it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "core/sampler.h"
#include "passes/terms.h"

namespace pf {

class Shader;
class Light;
class ShadingContext;

enum class RayKind : int {
  Camera,
  Data,  // pixel-center rays for the data passes
  Shadow,
  Occlusion,  // ambient/reflection occlusion probes
  Reflection,
  Refraction,
  FinalGather,
  Count,
};
const char* toString(RayKind k);

struct SurfacePoint {
  Vec3 P{0.f};
  Vec3 N{0.f, 0.f, 1.f};   // shading normal, flipped to face the ray origin
  Vec3 Ng{0.f, 0.f, 1.f};  // geometric normal, flipped the same way
  Vec3 I{0.f, 0.f, -1.f};  // incoming ray direction, unit
  float dotNd = -1.f;      // dot(I, N): negative on a front-facing hit
  bool backside = false;   // N was flipped (the ray hit the back face)
  float t = 0.f;           // ray distance to the hit
  Vec2 uv{0.f, 0.f};
  Vec3 dPdu{0.f}, dPdv{0.f};  // world-space surface derivatives (zero when unknown)
  // World-space width of the camera pixel's footprint at a camera hit, for
  // texture filtering; 0 elsewhere (secondary hits look up the finest level).
  float footprint = 0.f;
  int instance = -1;
  int label = 0;      // the instance's integer label (tag)
  int material = -1;  // index into the scene's materials
  // The instance's transform when the ray met it (identity off an instance): a moving
  // instance's transform at `time`, so object-space lookups stick to the surface.
  Mat4 objectToWorld, worldToObject;
  // When over the shutter the ray that found this point flew: 0 = open, 1 = close
  // (Embree's ray time). Rays spawned here fly at the same time.
  float time = 0.5f;
};

// The result of tracing a secondary ray and shading what it found.
struct TraceResult {
  bool hit = false;
  float distance = 0.f;
  Color color;  // shaded hit, or the environment on a miss
};

struct ProbeHit {
  float distance = 0.f;
  int instance = -1;
  int label = 0;
};

// What final gathering measured at a point: the cosine-weighted mean of the
// radiance arriving over the hemisphere (one diffuse bounce; a white constant
// environment of 1 gives 1) and the unoccluded fraction of the gather rays.
struct FinalGatherResult {
  bool valid = false;  // false: no gather here (final gathering off, or not a gather point)
  Color irradiance{0.f, 0.f, 0.f, 0.f};
  float occlusion = 1.f;  // 1 = no gather ray hit anything within the max distance
};

// What the renderer provides to shaders (implemented in src/render).
class SceneServices {
 public:
  virtual ~SceneServices() = default;
  // Traces from the context's point along `dir` (unit) up to maxDistance
  // (<= 0: unbounded) and shades the hit with a child context; a miss returns
  // the environment. `sampleId` decorrelates the child's sample patterns.
  virtual TraceResult trace(const ShadingContext& from, const Vec3& dir, RayKind kind,
                            float maxDistance, uint64_t sampleId) const = 0;
  // Nearest hit in (tnear, tfar) from `origin`, no shading. tfar <= 0: unbounded. `time`
  // is the shutter time of the ray (SurfacePoint::time of the point it leaves).
  virtual bool probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                     RayKind kind, ProbeHit& out) const = 0;
  // Any hit in (0, maxDistance): shadow rays.
  virtual bool occluded(const Vec3& origin, const Vec3& dir, float maxDistance,
                        float time) const = 0;
  // Any hit in (tnear, tfar) (tfar <= 0: unbounded), counted as `kind`: probes
  // that need no distance (occlusion without a max distance).
  virtual bool anyHit(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                      RayKind kind) const {
    ProbeHit ignored;
    return probe(origin, dir, tnear, tfar, time, kind, ignored);
  }
  // anyHit for `n` rays (at most kAnyHitBatch) at once, into hit[0..n): Embree traces them
  // as one packet, ~15% faster than one by one for the incoherent probes of a point.
  static constexpr int kAnyHitBatch = 16;
  virtual void anyHits(const Vec3* origins, const Vec3* dirs, int n, float tnear, float tfar,
                       float time, RayKind kind, bool* hit) const {
    for (int i = 0; i < n; ++i) hit[i] = anyHit(origins[i], dirs[i], tnear, tfar, time, kind);
  }
  // occluded() for `n` shadow rays (at most kAnyHitBatch), ray i up to maxDistances[i], into
  // hit[0..n): the shadow rays of one point's area-light samples, traced as one packet.
  virtual void occludedBatch(const Vec3* origins, const Vec3* dirs, const float* maxDistances,
                             int n, float time, bool* hit) const {
    for (int i = 0; i < n; ++i) hit[i] = occluded(origins[i], dirs[i], maxDistances[i], time);
  }
  // trace() for `n` rays (at most kTraceBatch) leaving ctx's point alike (one kind and
  // reach), ray i along dirs[i] with sampleIds[i], into out[0..n): a glossy shader's
  // samples, traced as one packet and then shaded in order.
  static constexpr int kTraceBatch = 16;
  virtual void traceBatch(const ShadingContext& from, const Vec3* dirs, int n, RayKind kind,
                          float maxDistance, const uint64_t* sampleIds, TraceResult* out) const {
    for (int i = 0; i < n; ++i) out[i] = trace(from, dirs[i], kind, maxDistance, sampleIds[i]);
  }
  // The environment along `dir`: `shader` if given, else the material's, else the scene's.
  virtual Color environment(const ShadingContext& ctx, const Vec3& dir,
                            const Shader* shader = nullptr) const = 0;
  virtual const std::vector<const Light*>& lights() const = 0;
  // The light list of an instance; empty when it has none (use every light).
  virtual const std::vector<int>& instanceLights(int instance) const = 0;
  virtual bool shadowsEnabled() const = 0;
  virtual const Mat4& worldToCamera() const = 0;
  virtual int maxReflectionDepth() const = 0;
  virtual int maxRefractionDepth() const = 0;
  virtual bool finalGatherEnabled() const = 0;
  // Gathers at ctx's point (uncached; shaders call ShadingContext::finalGather()).
  // Default: no final gathering.
  virtual FinalGatherResult finalGather(const ShadingContext& /*ctx*/) const { return {}; }
};

// The n points of one shader's 2D pattern at a shading point, for a loop over i: the
// pattern's key is hashed once (ShadingContext::sample2D hashes it per call).
struct ShaderPattern2D {
  SamplePattern2D pattern;
  uint32_t first;  // pixelSample * n
  Vec2 at(uint32_t i) const { return pattern.point(first + i); }
  // at(i + k) for k < count, in one call (vectorized).
  void at(uint32_t i, int count, Vec2* out) const { pattern.points(first + i, count, out); }
};

class ShadingContext {
 public:
  ShadingContext(const SceneServices& scene, SampleKey pathKey, uint32_t pixelSample)
      : scene_(&scene), pathKey_(pathKey), pixelSample_(pixelSample) {}
  // The same, shading the surface point `at`.
  ShadingContext(const SceneServices& scene, SampleKey pathKey, uint32_t pixelSample,
                 const SurfacePoint& at)
      : hit(at), scene_(&scene), pathKey_(pathKey), pixelSample_(pixelSample) {}

  SurfacePoint hit;
  int reflectionDepth = 0;
  int refractionDepth = 0;
  bool insideGlossySamples = false;  // nested glossy shaders take one sample
  bool insideFinalGather = false;    // shading a gather ray's hit: no gathering again
  // Evaluating a user light's shader: user lights add nothing there, so a
  // shader that samples lights cannot recurse into its own light.
  bool insideUserLight = false;
  const Shader* materialEnvironment = nullptr;

  const SceneServices& scene() const { return *scene_; }
  int depth() const { return reflectionDepth + refractionDepth; }
  bool isPrimary() const { return terms_ != nullptr; }

  // Point `i` of an n-point 2D pattern for `node`/`purpose`. At primary hits the
  // n points of successive pixel samples continue one sequence (index
  // pixelSample * n + i), so shader samples stay stratified across the pixel.
  Vec2 sample2D(uint64_t nodeId, SamplePurpose purpose, uint32_t i, uint32_t n) const {
    return pf::sample2D(pathKey_.with(nodeId).with(purpose), pixelSample_ * n + i);
  }
  // The same points as sample2D(nodeId, purpose, i, n) for i = 0..n-1.
  ShaderPattern2D pattern2D(uint64_t nodeId, SamplePurpose purpose, uint32_t n) const {
    return ShaderPattern2D{SamplePattern2D(pathKey_.with(nodeId).with(purpose)), pixelSample_ * n};
  }
  float sample1D(uint64_t nodeId, SamplePurpose purpose, uint32_t i, uint32_t n) const {
    return pf::sample1D(pathKey_.with(nodeId).with(purpose), pixelSample_ * n + i);
  }
  SampleKey pathKey() const { return pathKey_; }
  uint32_t pixelSample() const { return pixelSample_; }

  // Terms are recorded only for camera hits; deeper hits land in the pass of
  // the shader that traced them.
  void addTerm(Term t, const Color& c) const {
    if (terms_) terms_->add(t, c);
  }
  void setTerm(Term t, const Color& c) const {
    if (terms_) terms_->set(t, c);
  }
  void addGroupTerm(Term t, int group, const Color& c) const {
    if (terms_) terms_->addGroup(t, group, c);
  }
  void setTermSink(TermSink* sink) { terms_ = sink; }
  TermSink* termSink() const { return terms_; }

  // A ray origin just off the surface on the side `dir` leaves toward.
  Vec3 spawnOrigin(const Vec3& dir) const;
  // The two origins spawnOrigin() picks from: off the side Ng faces, and off the other.
  void spawnOrigins(Vec3& above, Vec3& below) const;
  // spawnOrigin(dir) from the pair spawnOrigins() made (for many rays from one point).
  const Vec3& spawnOriginFrom(const Vec3& above, const Vec3& below, const Vec3& dir) const {
    return dot(dir, hit.Ng) >= 0.f ? above : below;
  }

  // A child context for a secondary hit: no terms, decorrelated patterns.
  ShadingContext child(uint64_t sampleId) const;

  // Final gathering at this point, gathered once and cached for as long as
  // hit.P and hit.N stay the same (mib_fg_occlusion and the illumination
  // shaders share one gather per camera sample).
  FinalGatherResult finalGather() const;

 private:
  const SceneServices* scene_;
  SampleKey pathKey_;
  uint32_t pixelSample_;
  TermSink* terms_ = nullptr;
  mutable bool finalGatherCached_ = false;
  mutable Vec3 finalGatherP_{0.f}, finalGatherN_{0.f};
  mutable FinalGatherResult finalGather_;
};

}  // namespace pf
