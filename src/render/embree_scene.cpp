// Embree 3: flattened single-use static meshes plus instanced object BVHs in one
// top-level scene.
#include "render/embree_scene.h"

#include <fmt/core.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/error.h"

namespace pf {
namespace {

// A packet's lanes from n <= 16 rays: lanes past n repeat ray 0 (and are masked off by the
// caller's valid mask). The fields all lanes share go in loops of their own, which
// vectorize; only the origins and directions are copied lane by lane.
void setRayLanes(RTCRay16& rays, const Vec3* origins, const Vec3* dirs, int n) {
  for (int i = 0; i < 16; ++i) {
    const int r = i < n ? i : 0;
    rays.org_x[i] = origins[r].x;
    rays.org_y[i] = origins[r].y;
    rays.org_z[i] = origins[r].z;
    rays.dir_x[i] = dirs[r].x;
    rays.dir_y[i] = dirs[r].y;
    rays.dir_z[i] = dirs[r].z;
  }
}

void setSharedLanes(RTCRay16& rays, int* valid, int n, float tnear) {
  for (int i = 0; i < 16; ++i) {
    valid[i] = i < n ? -1 : 0;
    rays.tnear[i] = tnear;
    rays.mask[i] = 0xffffffffu;
    rays.id[i] = static_cast<unsigned>(i);
    rays.flags[i] = 0;
  }
}

float boundedOrInfinite(float tfar) {
  return tfar > 0.f ? tfar : std::numeric_limits<float>::infinity();
}

void reportEmbreeError(void*, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  fmt::print(stderr, "passforge: embree error {}: {}\n", static_cast<int>(code),
             message ? message : "");
}

bool isIdentity(const Mat4& m) {
  return m == Mat4();
}

}  // namespace

EmbreeScene::EmbreeScene() {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw RuntimeError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, reportEmbreeError, nullptr);
  top_ = rtcNewScene(device_);
}

EmbreeScene::~EmbreeScene() {
  if (top_) rtcReleaseScene(top_);
  for (const Object& o : objects_)
    if (o.scene) rtcReleaseScene(o.scene);
  if (device_) rtcReleaseDevice(device_);
}

int EmbreeScene::addObject(const Geometry& geometry) {
  objects_.push_back(Object{&geometry, nullptr, 0});
  return static_cast<int>(objects_.size() - 1);
}

int EmbreeScene::addInstance(int object, const std::vector<Mat4>& objectToWorld, bool mayMove) {
  objects_.at(static_cast<size_t>(object)).users++;
  instances_.push_back(Instance{object, objectToWorld, mayMove, false, true, false});
  return static_cast<int>(instances_.size() - 1);
}

void EmbreeScene::setInstanceTransforms(int instance, const std::vector<Mat4>& objectToWorld) {
  Instance& inst = instances_.at(static_cast<size_t>(instance));
  if (inst.objectToWorld == objectToWorld) return;
  inst.objectToWorld = objectToWorld;
  inst.dirty = true;
}

bool EmbreeScene::shouldFlatten(const Instance& instance) const {
  const Object& o = objects_[static_cast<size_t>(instance.object)];
  return o.geometry->kind == Geometry::Kind::Mesh && o.users == 1 && !instance.mayMove &&
         instance.objectToWorld.size() == 1;
}

// The mesh's indices (and, in object space, its positions) are Embree's buffers in place;
// a flattened mesh with a transform gets a world-space copy of its positions.
RTCGeometry EmbreeScene::newMeshGeometry(const TriangleMesh& m, const Mat4* toWorld) const {
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (toWorld && !isIdentity(*toWorld)) {
    // rtcSetNewGeometryBuffer pads the buffer for Embree's 16-byte vertex loads.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const Vec3 p = transformPoint(*toWorld, m.positions[i]);
      v[3 * i] = p.x;
      v[3 * i + 1] = p.y;
      v[3 * i + 2] = p.z;
    }
  } else {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               m.positions.data(), 0, sizeof(Vec3), m.positions.size());
  }
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices.data(), 0,
                             3 * sizeof(uint32_t), m.triangleCount());
  rtcCommitGeometry(geom);
  return geom;
}

RTCScene EmbreeScene::objectScene(int object) {
  Object& o = objects_[static_cast<size_t>(object)];
  if (o.scene) return o.scene;
  RTCScene scene = rtcNewScene(device_);
  RTCGeometry geom;
  if (o.geometry->kind == Geometry::Kind::Sphere) {
    geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    p[0] = p[1] = p[2] = 0.f;
    p[3] = o.geometry->radius;
    rtcCommitGeometry(geom);
  } else {
    geom = newMeshGeometry(o.geometry->mesh, nullptr);
  }
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  o.scene = scene;
  return scene;
}

RTCGeometry EmbreeScene::newInstanceGeometry(const Instance& instance) {
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geom, objectScene(instance.object));
  rtcSetGeometryTimeStepCount(geom, static_cast<unsigned>(instance.objectToWorld.size()));
  // Imath's row-vector matrix laid out row by row is Embree's column-major
  // 4x4 for column vectors: the same numbers.
  for (size_t step = 0; step < instance.objectToWorld.size(); ++step)
    rtcSetGeometryTransform(geom, static_cast<unsigned>(step), RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                            instance.objectToWorld[step].getValue());
  rtcCommitGeometry(geom);
  return geom;
}

void EmbreeScene::commit() {
  for (size_t i = 0; i < instances_.size(); ++i) {
    Instance& inst = instances_[i];
    if (!inst.dirty) continue;
    const unsigned id = static_cast<unsigned>(i);
    if (inst.attached) rtcDetachGeometry(top_, id);
    inst.flattened = shouldFlatten(inst);
    RTCGeometry geom =
        inst.flattened ? newMeshGeometry(objects_[static_cast<size_t>(inst.object)].geometry->mesh,
                                         &inst.objectToWorld.front())
                       : newInstanceGeometry(inst);
    rtcAttachGeometryByID(top_, geom, id);
    rtcReleaseGeometry(geom);
    inst.attached = true;
    inst.dirty = false;
  }
  rtcCommitScene(top_);
}

int EmbreeScene::flattenedInstances() const {
  return static_cast<int>(std::count_if(instances_.begin(), instances_.end(),
                                        [](const Instance& i) { return i.flattened; }));
}

bool EmbreeScene::intersect(const Vec3& origin, const Vec3& dir, float tnear, float tfar,
                            float time, RayHitRecord& out) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.dir_x = dir.x;
  rh.ray.dir_y = dir.y;
  rh.ray.dir_z = dir.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = boundedOrInfinite(tfar);
  rh.ray.time = time;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  fillRecord(rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v,
             Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), out);
  return true;
}

void EmbreeScene::fillRecord(unsigned instID, unsigned geomID, unsigned primID, float t, float u,
                             float v, const Vec3& Ng, RayHitRecord& out) const {
  out.t = t;
  out.prim = primID;
  out.u = u;
  out.v = v;
  if (instID != RTC_INVALID_GEOMETRY_ID) {
    out.instance = static_cast<int>(instID);
    out.NgObject = Ng;
  } else {
    // A flattened mesh: Embree's normal is in world space; back to object space by the
    // inverse transpose of worldToObject, which is objectToWorld.
    out.instance = static_cast<int>(geomID);
    out.NgObject =
        transformNormal(instances_[static_cast<size_t>(out.instance)].objectToWorld.front(), Ng);
  }
}

void EmbreeScene::intersectPacket(const Vec3* origins, const Vec3* dirs, const float* times, int n,
                                  float tnear, float tfar, RayHitRecord* out, bool* hit) const {
  static_assert(kPacketWidth == 16, "the packet is an RTCRayHit16");
  if (n <= 0) return;
  if (n > kPacketWidth) throw std::logic_error("EmbreeScene::intersectPacket: too many rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[kPacketWidth];
  alignas(64) RTCRayHit16 rh;
  setRayLanes(rh.ray, origins, dirs, n);
  setSharedLanes(rh.ray, valid, n, tnear);
  const float far = boundedOrInfinite(tfar);
  for (int i = 0; i < kPacketWidth; ++i) {
    rh.ray.tfar[i] = far;
    rh.ray.time[i] = times[i < n ? i : 0];
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, top_, &context, &rh);
  for (int i = 0; i < n; ++i) {
    hit[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (hit[i])
      fillRecord(rh.hit.instID[0][i], rh.hit.geomID[i], rh.hit.primID[i], rh.ray.tfar[i],
                 rh.hit.u[i], rh.hit.v[i], Vec3(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]),
                 out[i]);
  }
}

bool EmbreeScene::occluded(const Vec3& origin, const Vec3& dir, float tnear, float tfar,
                           float time) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = origin.x;
  ray.org_y = origin.y;
  ray.org_z = origin.z;
  ray.dir_x = dir.x;
  ray.dir_y = dir.y;
  ray.dir_z = dir.z;
  ray.tnear = tnear;
  ray.tfar = boundedOrInfinite(tfar);
  ray.time = time;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(top_, &context, &ray);
  return ray.tfar < 0.f;
}

void EmbreeScene::occludedPacket(const Vec3* origins, const Vec3* dirs, int n, float tnear,
                                 const float* tfars, float time, bool* hit) const {
  static_assert(kPacketWidth == 16, "the packet is an RTCRay16");
  if (n <= 0) return;
  if (n > kPacketWidth) throw std::logic_error("EmbreeScene::occludedPacket: too many rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[kPacketWidth];
  alignas(64) RTCRay16 rays;
  setRayLanes(rays, origins, dirs, n);
  setSharedLanes(rays, valid, n, tnear);
  for (int i = 0; i < kPacketWidth; ++i) {
    rays.tfar[i] = boundedOrInfinite(tfars[i < n ? i : 0]);
    rays.time[i] = time;
  }
  rtcOccluded16(valid, top_, &context, &rays);
  for (int i = 0; i < n; ++i) hit[i] = rays.tfar[i] < 0.f;
}

}  // namespace pf
