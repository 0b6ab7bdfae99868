// Embree 3 scenes for the renderer. A mesh used by one instance that is not keyed in the
// shot and does not move over the shutter is flattened: its triangles go into the
// top-level scene in world space, so rays traverse one BVH (instancing cost ~45 % more
// traversal time on the occlusion bench scene). Objects used by several instances,
// keyed or motion-blurred instances and spheres keep a BVH of their own, instanced into
// the top-level scene.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "core/math.h"
#include "scene/geometry.h"

namespace pf {

struct RayHitRecord {
  float t = 0.f;
  int instance = -1;
  unsigned prim = 0;
  float u = 0.f, v = 0.f;  // barycentrics for triangles
  Vec3 NgObject{0.f};      // unnormalized geometric normal in object space
};

class EmbreeScene {
 public:
  EmbreeScene();
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Returns the object index. The geometry must outlive the scene and stay unchanged:
  // Embree reads its positions and indices in place (a mesh's vectors need one spare
  // element of capacity, which Embree's 16-byte loads may touch; RenderScene::addObject
  // reserves it).
  int addObject(const Geometry& geometry);
  // Returns the instance index (== its Embree geometry id in the top-level scene). More
  // than one transform: time steps evenly over the shutter, which Embree interpolates
  // linearly for ray.time.
  // `mayMove`: the transform changes between frames of the shot; such an instance is
  // never flattened, so a frame's update does not rebuild its triangles' BVH.
  int addInstance(int object, const std::vector<Mat4>& objectToWorld, bool mayMove = false);
  // New transforms for an instance (a frame of a shot); takes effect at commit().
  void setInstanceTransforms(int instance, const std::vector<Mat4>& objectToWorld);
  // Builds what changed: instances' geometries (flattened or instanced, decided from this
  // frame's state alone, so a frame renders the same in a sequence as on its own), the
  // BVHs of instanced objects (once), and the top-level scene.
  void commit();

  // `time` in [0, 1] over the shutter (ignored by geometry without time steps).
  bool intersect(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                 RayHitRecord& out) const;
  bool occluded(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time) const;
  // occluded() for n <= kPacketWidth rays sharing tnear and time, ray i ending at tfars[i]
  // (<= 0: unbounded), traced as one packet.
  static constexpr int kPacketWidth = 16;
  void occludedPacket(const Vec3* origins, const Vec3* dirs, int n, float tnear, const float* tfars,
                      float time, bool* hit) const;

  // intersect() for n <= kPacketWidth rays sharing tnear and tfar (<= 0: unbounded), ray i
  // at shutter time times[i], traced as one packet: hit[i] says whether ray i hit, out[i] is
  // its record then (the one intersect() gives, to the bit).
  void intersectPacket(const Vec3* origins, const Vec3* dirs, const float* times, int n,
                       float tnear, float tfar, RayHitRecord* out, bool* hit) const;

  RTCScene handle() const { return top_; }
  size_t objectCount() const { return objects_.size(); }
  // How many instances are flattened into the top-level scene (statistics, tests).
  int flattenedInstances() const;

 private:
  // The record of a hit Embree reported on `instID` (RTC_INVALID_GEOMETRY_ID: a flattened
  // mesh, `geomID`) with its normal in world or instance space.
  void fillRecord(unsigned instID, unsigned geomID, unsigned primID, float t, float u, float v,
                  const Vec3& Ng, RayHitRecord& out) const;

  struct Object {
    const Geometry* geometry = nullptr;
    RTCScene scene = nullptr;  // built on first use by an instance that is not flattened
    int users = 0;
  };
  struct Instance {
    int object = -1;
    std::vector<Mat4> objectToWorld;
    bool mayMove = false;
    bool flattened = false;
    bool dirty = true;
    bool attached = false;
  };

  bool shouldFlatten(const Instance& instance) const;
  RTCScene objectScene(int object);
  RTCGeometry newMeshGeometry(const TriangleMesh& mesh, const Mat4* toWorld) const;
  RTCGeometry newInstanceGeometry(const Instance& instance);

  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  std::vector<Object> objects_;
  std::vector<Instance> instances_;
};

}  // namespace pf
