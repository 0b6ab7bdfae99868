// Embree 3: one BVH per object, instanced into a top-level scene.
#include "render/embree_scene.h"

#include <fmt/core.h>

#include <limits>

#include "core/error.h"

namespace pf {
namespace {

void reportEmbreeError(void*, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  fmt::print(stderr, "passforge: embree error {}: {}\n", static_cast<int>(code),
             message ? message : "");
}

}  // namespace

EmbreeScene::EmbreeScene() {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw RuntimeError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, reportEmbreeError, nullptr);
  top_ = rtcNewScene(device_);
}

EmbreeScene::~EmbreeScene() {
  for (RTCScene s : objects_) rtcReleaseScene(s);
  if (top_) rtcReleaseScene(top_);
  if (device_) rtcReleaseDevice(device_);
}

int EmbreeScene::addObject(const Geometry& geometry) {
  RTCScene scene = rtcNewScene(device_);
  RTCGeometry geom;
  if (geometry.kind == Geometry::Kind::Sphere) {
    geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    p[0] = p[1] = p[2] = 0.f;
    p[3] = geometry.radius;
  } else {
    const TriangleMesh& m = geometry.mesh;
    geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree may read 16 bytes past the last vertex: pad the copy.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      v[3 * i] = m.positions[i].x;
      v[3 * i + 1] = m.positions[i].y;
      v[3 * i + 2] = m.positions[i].z;
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangleCount()));
    std::copy(m.indices.begin(), m.indices.end(), idx);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  objects_.push_back(scene);
  return static_cast<int>(objects_.size() - 1);
}

namespace {

void setTransforms(RTCGeometry inst, const std::vector<Mat4>& objectToWorld) {
  rtcSetGeometryTimeStepCount(inst, static_cast<unsigned>(objectToWorld.size()));
  // Imath's row-vector matrix laid out row by row is Embree's column-major
  // 4x4 for column vectors: the same numbers.
  for (size_t step = 0; step < objectToWorld.size(); ++step)
    rtcSetGeometryTransform(inst, static_cast<unsigned>(step), RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                            objectToWorld[step].getValue());
  rtcCommitGeometry(inst);
}

}  // namespace

int EmbreeScene::addInstance(int object, const std::vector<Mat4>& objectToWorld) {
  RTCGeometry inst = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, objects_.at(object));
  setTransforms(inst, objectToWorld);
  unsigned id = rtcAttachGeometry(top_, inst);
  rtcReleaseGeometry(inst);
  return static_cast<int>(id);
}

void EmbreeScene::setInstanceTransforms(int instance, const std::vector<Mat4>& objectToWorld) {
  setTransforms(rtcGetGeometry(top_, static_cast<unsigned>(instance)), objectToWorld);
}

void EmbreeScene::commit() {
  rtcCommitScene(top_);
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
  rh.ray.tfar = tfar > 0.f ? tfar : std::numeric_limits<float>::infinity();
  rh.ray.time = time;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  out.t = rh.ray.tfar;
  out.instance = static_cast<int>(rh.hit.instID[0]);
  out.prim = rh.hit.primID;
  out.u = rh.hit.u;
  out.v = rh.hit.v;
  out.NgObject = Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  return true;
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
  ray.tfar = tfar > 0.f ? tfar : std::numeric_limits<float>::infinity();
  ray.time = time;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(top_, &context, &ray);
  return ray.tfar < 0.f;
}

}  // namespace pf
