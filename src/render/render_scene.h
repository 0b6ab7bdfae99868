// The render-ready scene: Embree BVHs, instances, materials, built shader
// nodes, lights and the camera. Implements what shaders may ask of the scene.
#pragma once

#include <tbb/enumerable_thread_specific.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/embree_scene.h"
#include "scene/geometry.h"
#include "scene/scene_desc.h"
#include "shading/light.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {

class TextureCache;

struct RenderMaterial {
  std::string name;
  const Shader* surface = nullptr;
  const Shader* environment = nullptr;
};

struct RenderInstance {
  std::string name;
  std::string asset;  // the Cryptomatte asset name (scene `asset`, else the object's name)
  int object = -1;
  // At the shutter's middle: the time of the data rays (the frame without motion blur).
  Mat4 objectToWorld, worldToObject;
  // Over the shutter, open to close, when the instance moves with motion blur on; else
  // empty. Embree interpolates them linearly, and so does intersect().
  std::vector<Mat4> shutter;
  // A frame later and a frame earlier than objectToWorld (the motion passes); unset: the
  // same as objectToWorld.
  std::optional<Mat4> next, previous;
  int material = -1;               // instance override, -1 = per-slot materials
  std::vector<int> slotMaterials;  // OBJ material slot -> material index
  int defaultMaterial = -1;        // for triangles without a slot
  int label = 0;
  std::vector<int> lights;  // empty = every light
  bool keyed = false;       // its transform is keyed in the shot (FrameMotion::keyedInstances)
  // Still (no shutter steps) at the identity, as most flattened meshes are: its hits skip
  // the matrix products (RenderScene keeps it current).
  bool stillAtIdentity = false;
};

using RayCounts = std::array<uint64_t, static_cast<size_t>(RayKind::Count)>;

class RenderScene : public SceneServices {
 public:
  RenderScene(OptionsDesc options, Camera camera);
  ~RenderScene() override;

  // --- construction (scene_builder) ---
  int addObject(std::unique_ptr<Geometry> geometry);
  int addInstance(RenderInstance instance);
  int addMaterial(RenderMaterial material);
  const Shader* addShader(std::unique_ptr<Shader> shader);
  void addLight(std::unique_ptr<Light> light);
  void setCameraEnvironment(const Shader* environment) { cameraEnvironment_ = environment; }
  // Shared so this header needs only a declaration of the cache type.
  void setTextureCache(std::shared_ptr<TextureCache> cache) { textures_ = std::move(cache); }
  void setLightGroups(std::vector<std::string> groups) { lightGroups_ = std::move(groups); }
  void commit();

  // --- the next frame of a shot (scene_builder) ---
  // The camera at the data rays' time, over the shutter (empty: no motion blur) and a frame
  // later and earlier (the motion passes).
  void setCamera(Camera camera, std::vector<Camera> shutter, std::optional<Camera> next,
                 std::optional<Camera> previous);
  // New transforms for instance `index` (RenderInstance's fields); takes effect at commit().
  void setInstanceMotion(int index, std::vector<Mat4> shutter, Mat4 atDataTime,
                         std::optional<Mat4> next, std::optional<Mat4> previous);
  // Drops shader nodes, lights, materials and the camera environment, to be added again
  // for a frame whose shading values changed. Objects and instances stay.
  void clearShading();

  // --- rendering ---
  const OptionsDesc& options() const { return options_; }
  const Camera& camera() const { return camera_; }
  // The camera a frame later / earlier, when the shot says where it is.
  const std::optional<Camera>& nextCamera() const { return nextCamera_; }
  const std::optional<Camera>& previousCamera() const { return previousCamera_; }
  // A camera ray through raster (x, y) at shutter time `time` (0..1): between the shutter's
  // cameras as Embree is between an instance's time steps.
  CameraRay cameraRay(float x, float y, float time) const;
  // cameraRay(x[k], y[k], times[k]) for k < n <= Camera::kBatch, the same bits.
  void cameraRays(const float* x, const float* y, const float* times, int n, CameraRay* out) const;
  bool motionBlurred() const { return !shutterCameras_.empty() || movingInstances_ > 0; }
  const std::vector<std::string>& lightGroups() const { return lightGroups_; }
  const std::vector<RenderInstance>& instances() const { return instances_; }
  const std::vector<RenderMaterial>& materials() const { return materials_; }
  const EmbreeScene& embree() const { return embree_; }
  const Geometry& object(int index) const { return *objects_[static_cast<size_t>(index)]; }
  // A built shader node by its scene name (nullptr when there is none).
  const Shader* shaderNamed(const std::string& name) const;

  // Nearest surface along a ray at shutter time `time`, as a shading point (N, Ng flipped
  // to face it).
  bool intersect(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                 RayKind kind, SurfacePoint& out) const;
  // intersect() for n <= EmbreeScene::kPacketWidth rays sharing tnear and tfar, ray i at
  // times[i], traced as one packet: hit[i] says whether ray i hit, out[i] is its point then
  // (the one intersect() gives, to the bit). Counts no ray: the caller counts by kind.
  void intersectBatch(const Vec3* origins, const Vec3* dirs, const float* times, int n, float tnear,
                      float tfar, SurfacePoint* out, bool* hit) const;
  // The shading point of an Embree hit of the ray (origin, dir) at `time` (what intersect()
  // makes of a hit; public for the benches, which time it alone).
  void surfaceAt(const RayHitRecord& rec, const Vec3& origin, const Vec3& dir, float time,
                 SurfacePoint& out) const;
  // The material that shades a surface point (never null: a default exists).
  const RenderMaterial& materialAt(const SurfacePoint& p) const;
  // Evaluates the surface shader at ctx.hit (sets the material environment).
  Color shadeSurface(ShadingContext& ctx, bool* writesTerms = nullptr) const;
  Color cameraEnvironment(const ShadingContext& ctx, const Vec3& dir) const;
  // The same for a context made for it: ctx.hit.I is the direction and ctx has no term
  // sink (a camera ray's miss), so nothing is copied.
  Color cameraEnvironmentAt(ShadingContext& ctx) const;

  RayCounts rayCounts() const;
  void countRay(RayKind kind) const { ++rayCounters_.local()[static_cast<size_t>(kind)]; }
  void countRays(RayKind kind, int n) const {
    rayCounters_.local()[static_cast<size_t>(kind)] += static_cast<uint64_t>(n);
  }

  // --- SceneServices ---
  TraceResult trace(const ShadingContext& from, const Vec3& dir, RayKind kind, float maxDistance,
                    uint64_t sampleId) const override;
  void traceBatch(const ShadingContext& from, const Vec3* dirs, int n, RayKind kind,
                  float maxDistance, const uint64_t* sampleIds, TraceResult* out) const override;
  bool probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time, RayKind kind,
             ProbeHit& out) const override;
  bool occluded(const Vec3& origin, const Vec3& dir, float maxDistance, float time) const override;
  bool anyHit(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
              RayKind kind) const override;
  void anyHits(const Vec3* origins, const Vec3* dirs, int n, float tnear, float tfar, float time,
               RayKind kind, bool* hit) const override;
  void occludedBatch(const Vec3* origins, const Vec3* dirs, const float* maxDistances, int n,
                     float time, bool* hit) const override;
  Color environment(const ShadingContext& ctx, const Vec3& dir,
                    const Shader* shader) const override;
  const std::vector<const Light*>& lights() const override { return lightViews_; }
  const std::vector<int>& instanceLights(int instance) const override;
  bool shadowsEnabled() const override { return options_.shadows; }
  const Mat4& worldToCamera() const override { return camera_.worldToCamera(); }
  int maxReflectionDepth() const override { return options_.maxReflectionDepth; }
  int maxRefractionDepth() const override { return options_.maxRefractionDepth; }
  bool finalGatherEnabled() const override { return options_.finalGather.enabled; }
  FinalGatherResult finalGather(const ShadingContext& ctx) const override;

 private:
  // The reflection and refraction depths of a ray.
  struct TraceDepths {
    int reflection = 0, refraction = 0;
  };
  // The depths of a ray of `kind` leaving from's point into `out`; false past the trace
  // depth (the ray is not traced: the environment ends the recursion).
  bool depthsWithin(const ShadingContext& from, RayKind kind, TraceDepths& out) const;
  // Shades the hit `rec` of the ray (origin, dir) from `from` with a child context.
  TraceResult shadeHit(const ShadingContext& from, const TraceDepths& depths, uint64_t sampleId,
                       const RayHitRecord& rec, const Vec3& origin, const Vec3& dir) const;

  OptionsDesc options_;
  Camera camera_;
  std::vector<Camera> shutterCameras_;
  std::optional<Camera> nextCamera_, previousCamera_;
  int movingInstances_ = 0;
  EmbreeScene embree_;
  std::vector<std::unique_ptr<Geometry>> objects_;
  std::vector<RenderInstance> instances_;
  std::vector<RenderMaterial> materials_;
  std::vector<std::unique_ptr<Shader>> shaders_;
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<const Light*> lightViews_;
  std::vector<std::string> lightGroups_;
  const Shader* cameraEnvironment_ = nullptr;
  std::shared_ptr<TextureCache> textures_;
  // One counter set per thread, found through a native thread-local key: the default
  // (a hash table keyed by thread id) cost 1.6 % of an occlusion render in lookups.
  mutable tbb::enumerable_thread_specific<RayCounts, tbb::cache_aligned_allocator<RayCounts>,
                                          tbb::ets_key_per_instance>
      rayCounters_;
};

}  // namespace pf
