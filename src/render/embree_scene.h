// Embree 3: one BVH per object, instanced into a top-level scene, so one object
// used by many instances is stored once.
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

  // Returns the object index. Geometry must outlive the scene (buffers are shared).
  int addObject(const Geometry& geometry);
  // Returns the instance index (== Embree instance geometry id). More than one transform:
  // time steps evenly over the shutter, which Embree interpolates linearly for ray.time.
  int addInstance(int object, const std::vector<Mat4>& objectToWorld);
  // New transforms for an instance (a frame of a shot); takes effect at commit().
  void setInstanceTransforms(int instance, const std::vector<Mat4>& objectToWorld);
  void commit();

  // `time` in [0, 1] over the shutter (ignored by geometry without time steps).
  bool intersect(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                 RayHitRecord& out) const;
  bool occluded(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time) const;

  RTCScene handle() const { return top_; }
  size_t objectCount() const { return objects_.size(); }

 private:
  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  std::vector<RTCScene> objects_;
};

}  // namespace pf
