// The render-ready scene: its objects, instances, materials, shaders and lights; hit attributes.
#include "render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/final_gather.h"

namespace pf {
namespace {

// Surface attributes of a triangle hit in object space.
void triangleAttributes(const TriangleMesh& m, unsigned prim, float u, float v, Vec3& P, Vec3& Ns,
                        Vec2& uv, Vec3& dPdu, Vec3& dPdv) {
  const uint32_t* idx = &m.indices[3 * prim];
  const Vec3 &p0 = m.positions[idx[0]], &p1 = m.positions[idx[1]], &p2 = m.positions[idx[2]];
  float w = 1.f - u - v;
  // Interpolate from the vertices: more precise than origin + t * dir.
  P = w * p0 + u * p1 + v * p2;
  const size_t a0 = m.attributeIndex(prim, 0), a1 = m.attributeIndex(prim, 1),
               a2 = m.attributeIndex(prim, 2);
  Ns = m.normals.empty() ? Vec3(0.f) : w * m.normals[a0] + u * m.normals[a1] + v * m.normals[a2];
  Vec2 t0(0, 0), t1(1, 0), t2(0, 1);
  if (!m.uvs.empty()) {
    t0 = m.uvs[a0];
    t1 = m.uvs[a1];
    t2 = m.uvs[a2];
  }
  uv = w * t0 + u * t1 + v * t2;
  // dP/du, dP/dv from the uv layout (the tangents ward_deriv and glossy use).
  Vec2 d1 = t1 - t0, d2 = t2 - t0;
  Vec3 e1 = p1 - p0, e2 = p2 - p0;
  float det = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(det) > 1e-12f) {
    float inv = 1.f / det;
    dPdu = (e1 * d2.y - e2 * d1.y) * inv;
    dPdv = (e2 * d1.x - e1 * d2.x) * inv;
  } else {
    dPdu = dPdv = Vec3(0.f);
  }
  // A mesh's own tangents (glTF TANGENT) give the direction of dP/du; its length stays
  // the uv layout's (unit where the layout gives none).
  if (!m.tangents.empty()) {
    Vec3 t = w * m.tangents[a0] + u * m.tangents[a1] + v * m.tangents[a2];
    float len = length(t);
    if (len > 0.f) {
      float scale = length(dPdu);
      dPdu = t * ((scale > 0.f ? scale : 1.f) / len);
    }
  }
}

// A sphere parameterized by longitude phi = 2 pi u around +Y (from +X toward
// -Z) and colatitude theta = pi v from +Y: P = r (sin t cos p, cos t, -sin t sin p).
void sphereAttributes(float radius, const Vec3& Pobj, Vec3& Ns, Vec2& uv, Vec3& dPdu, Vec3& dPdv) {
  Ns = normalize(Pobj);
  float theta = std::acos(std::clamp(Ns.y, -1.f, 1.f));
  float phi = std::atan2(-Ns.z, Ns.x);
  if (phi < 0.f) phi += 2.f * kPi;
  uv = Vec2(phi / (2.f * kPi), theta / kPi);
  float st = std::sin(theta), ct = std::cos(theta);
  dPdu = 2.f * kPi * radius * Vec3(-st * std::sin(phi), 0.f, -st * std::cos(phi));
  dPdv = kPi * radius * Vec3(ct * std::cos(phi), -st, -ct * std::sin(phi));
}

// The matrix between evenly spaced time steps at `time` (0..1), elementwise as Embree
// interpolates an instance's transforms.
Mat4 interpolateSteps(const std::vector<Mat4>& steps, float time) {
  const float at = std::clamp(time, 0.f, 1.f) * static_cast<float>(steps.size() - 1);
  const size_t i = std::min(static_cast<size_t>(at), steps.size() - 2);
  const float u = at - static_cast<float>(i);
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = (1.f - u) * steps[i][r][c] + u * steps[i + 1][r][c];
  return m;
}

}  // namespace

RenderScene::RenderScene(OptionsDesc options, Camera camera)
    : options_(std::move(options)), camera_(std::move(camera)) {}

RenderScene::~RenderScene() = default;

int RenderScene::addObject(std::unique_ptr<Geometry> geometry) {
  // Embree reads positions and indices in place, with 16-byte loads that may reach 4 bytes
  // past the last vertex: keep a spare element of capacity behind each.
  TriangleMesh& mesh = geometry->mesh;
  mesh.positions.reserve(mesh.positions.size() + 1);
  mesh.indices.reserve(mesh.indices.size() + 3);
  int id = embree_.addObject(*geometry);
  objects_.push_back(std::move(geometry));
  return id;
}

namespace {

bool isStillAtIdentity(const RenderInstance& inst) {
  return inst.shutter.size() <= 1 && inst.objectToWorld == Mat4() && inst.worldToObject == Mat4();
}

}  // namespace

int RenderScene::addInstance(RenderInstance instance) {
  instance.worldToObject = instance.objectToWorld.inverse();
  instance.stillAtIdentity = isStillAtIdentity(instance);
  embree_.addInstance(
      instance.object,
      instance.shutter.size() > 1 ? instance.shutter : std::vector<Mat4>{instance.objectToWorld},
      instance.keyed);
  if (instance.shutter.size() > 1) ++movingInstances_;
  instances_.push_back(std::move(instance));
  return static_cast<int>(instances_.size() - 1);
}

void RenderScene::setInstanceMotion(int index, std::vector<Mat4> shutter, Mat4 atDataTime,
                                    std::optional<Mat4> next, std::optional<Mat4> previous) {
  RenderInstance& inst = instances_.at(static_cast<size_t>(index));
  if (inst.shutter.size() > 1) --movingInstances_;
  if (shutter.size() > 1) ++movingInstances_;
  inst.shutter = std::move(shutter);
  inst.objectToWorld = atDataTime;
  inst.worldToObject = atDataTime.inverse();
  inst.next = next;
  inst.previous = previous;
  inst.stillAtIdentity = isStillAtIdentity(inst);
  embree_.setInstanceTransforms(
      index, inst.shutter.size() > 1 ? inst.shutter : std::vector<Mat4>{inst.objectToWorld});
}

void RenderScene::setCamera(Camera camera, std::vector<Camera> shutter, std::optional<Camera> next,
                            std::optional<Camera> previous) {
  camera_ = std::move(camera);
  shutterCameras_ = std::move(shutter);
  nextCamera_ = std::move(next);
  previousCamera_ = std::move(previous);
}

void RenderScene::cameraRays(const float* x, const float* y, const float* times, int n,
                             CameraRay* out) const {
  if (shutterCameras_.size() < 2) {
    camera_.generateBatch(x, y, n, out);
    return;
  }
  for (int k = 0; k < n; ++k) out[k] = cameraRay(x[k], y[k], times[k]);
}

CameraRay RenderScene::cameraRay(float x, float y, float time) const {
  if (shutterCameras_.size() < 2) return camera_.generate(x, y);
  const float at = std::clamp(time, 0.f, 1.f) * static_cast<float>(shutterCameras_.size() - 1);
  const size_t i = std::min(static_cast<size_t>(at), shutterCameras_.size() - 2);
  const float u = at - static_cast<float>(i);
  const CameraRay a = shutterCameras_[i].generate(x, y);
  const CameraRay b = shutterCameras_[i + 1].generate(x, y);
  return CameraRay{(1.f - u) * a.origin + u * b.origin,
                   normalize((1.f - u) * a.direction + u * b.direction)};
}

void RenderScene::clearShading() {
  materials_.clear();
  lightViews_.clear();
  lights_.clear();
  cameraEnvironment_ = nullptr;
  shaders_.clear();
}

int RenderScene::addMaterial(RenderMaterial material) {
  materials_.push_back(std::move(material));
  return static_cast<int>(materials_.size() - 1);
}

const Shader* RenderScene::addShader(std::unique_ptr<Shader> shader) {
  shaders_.push_back(std::move(shader));
  return shaders_.back().get();
}

void RenderScene::addLight(std::unique_ptr<Light> light) {
  lightViews_.push_back(light.get());
  lights_.push_back(std::move(light));
}

void RenderScene::commit() {
  embree_.commit();
}

bool RenderScene::intersect(const Vec3& origin, const Vec3& dir, float tnear, float tfar,
                            float time, RayKind kind, SurfacePoint& out) const {
  countRay(kind);
  RayHitRecord rec;
  if (!embree_.intersect(origin, dir, tnear, tfar, time, rec)) return false;
  surfaceAt(rec, origin, dir, time, out);
  return true;
}

void RenderScene::intersectBatch(const Vec3* origins, const Vec3* dirs, const float* times, int n,
                                 float tnear, float tfar, SurfacePoint* out, bool* hit) const {
  RayHitRecord recs[EmbreeScene::kPacketWidth];
  embree_.intersectPacket(origins, dirs, times, n, tnear, tfar, recs, hit);
  for (int i = 0; i < n; ++i)
    if (hit[i]) surfaceAt(recs[i], origins[i], dirs[i], times[i], out[i]);
}

void RenderScene::surfaceAt(const RayHitRecord& rec, const Vec3& origin, const Vec3& dir,
                            float time, SurfacePoint& out) const {
  const RenderInstance& inst = instances_[rec.instance];
  out.time = time;
  if (inst.shutter.size() > 1) {
    out.objectToWorld = interpolateSteps(inst.shutter, time);
    out.worldToObject = out.objectToWorld.inverse();
  } else {
    copyMatrix(inst.objectToWorld, out.objectToWorld);
    copyMatrix(inst.worldToObject, out.worldToObject);
  }
  const Geometry& geom = *objects_[inst.object];
  Vec3 Pobj, Ns, dPdu, dPdv;
  Vec2 uv;
  if (geom.kind == Geometry::Kind::Sphere) {
    Pobj = transformPoint(out.worldToObject, origin + rec.t * dir);
    sphereAttributes(geom.radius, Pobj, Ns, uv, dPdu, dPdv);
    Pobj = Ns * geom.radius;  // back onto the surface
  } else {
    triangleAttributes(geom.mesh, rec.prim, rec.u, rec.v, Pobj, Ns, uv, dPdu, dPdv);
  }

  if (inst.stillAtIdentity) {
    // The products with the identity, bit for bit, without the matrices.
    out.P = identityTransformPoint(Pobj);
    out.Ng = normalize(identityTransformDir(rec.NgObject));
    out.N = Ns.length2() > 0.f ? normalize(identityTransformDir(Ns)) : out.Ng;
    out.dPdu = identityTransformDir(dPdu);
    out.dPdv = identityTransformDir(dPdv);
  } else {
    out.P = transformPoint(out.objectToWorld, Pobj);
    out.Ng = normalize(transformNormal(out.worldToObject, rec.NgObject));
    out.N = Ns.length2() > 0.f ? normalize(transformNormal(out.worldToObject, Ns)) : out.Ng;
    out.dPdu = transformDir(out.objectToWorld, dPdu);
    out.dPdv = transformDir(out.objectToWorld, dPdv);
  }
  out.uv = uv;
  out.I = dir;
  out.t = rec.t;
  out.backside = dot(out.Ng, dir) > 0.f;
  if (out.backside) {
    out.Ng = -out.Ng;
    out.N = -out.N;
  }
  // An interpolated normal may still point away from the viewer at
  // silhouettes; keep it on the geometric normal's side.
  if (dot(out.N, dir) > 0.f) out.N = normalize(out.N - 2.f * dot(out.N, dir) * dir);
  out.dotNd = dot(dir, out.N);
  out.instance = rec.instance;
  out.label = inst.label;
  if (inst.material >= 0) {
    out.material = inst.material;
  } else {
    int slot = geom.kind == Geometry::Kind::Mesh ? geom.mesh.materialSlot(rec.prim) : -1;
    out.material = slot >= 0 ? inst.slotMaterials[slot] : inst.defaultMaterial;
  }
}

const RenderMaterial& RenderScene::materialAt(const SurfacePoint& p) const {
  return materials_[p.material];
}

Color RenderScene::shadeSurface(ShadingContext& ctx, bool* writesTerms) const {
  const RenderMaterial& m = materialAt(ctx.hit);
  ctx.materialEnvironment = m.environment;
  if (writesTerms) *writesTerms = m.surface->writesLightingTerms();
  return m.surface->eval(ctx);
}

Color RenderScene::cameraEnvironmentAt(ShadingContext& ctx) const {
  if (!cameraEnvironment_) return Color(0.f, 0.f, 0.f, 0.f);
  return cameraEnvironment_->eval(ctx);
}

Color RenderScene::cameraEnvironment(const ShadingContext& ctx, const Vec3& dir) const {
  if (!cameraEnvironment_) return Color(0.f, 0.f, 0.f, 0.f);
  ShadingContext envCtx = ctx;
  envCtx.hit.I = dir;
  envCtx.setTermSink(nullptr);
  return cameraEnvironmentAt(envCtx);
}

bool RenderScene::depthsWithin(const ShadingContext& from, RayKind kind, TraceDepths& out) const {
  out.reflection = from.reflectionDepth + (kind == RayKind::Reflection ? 1 : 0);
  out.refraction = from.refractionDepth + (kind == RayKind::Refraction ? 1 : 0);
  return out.reflection <= options_.maxReflectionDepth &&
         out.refraction <= options_.maxRefractionDepth;
}

TraceResult RenderScene::shadeHit(const ShadingContext& from, const TraceDepths& depths,
                                  uint64_t sampleId, const RayHitRecord& rec, const Vec3& origin,
                                  const Vec3& dir) const {
  ShadingContext c = from.child(sampleId);
  c.reflectionDepth = depths.reflection;
  c.refractionDepth = depths.refraction;
  surfaceAt(rec, origin, dir, from.hit.time, c.hit);
  const Color color = shadeSurface(c);
  return TraceResult{true, c.hit.t, color};
}

TraceResult RenderScene::trace(const ShadingContext& from, const Vec3& dir, RayKind kind,
                               float maxDistance, uint64_t sampleId) const {
  // Past the trace depth the environment ends the recursion.
  TraceDepths depths;
  if (!depthsWithin(from, kind, depths))
    return TraceResult{false, 0.f, environment(from, dir, nullptr)};
  const Vec3 origin = from.spawnOrigin(dir);
  countRay(kind);
  RayHitRecord rec;
  if (!embree_.intersect(origin, dir, 0.f, maxDistance, from.hit.time, rec))
    return TraceResult{false, 0.f, environment(from, dir, nullptr)};
  return shadeHit(from, depths, sampleId, rec, origin, dir);
}

void RenderScene::traceBatch(const ShadingContext& from, const Vec3* dirs, int n, RayKind kind,
                             float maxDistance, const uint64_t* sampleIds, TraceResult* out) const {
  static_assert(SceneServices::kTraceBatch <= EmbreeScene::kPacketWidth);
  // One by one: a single ray (a packet of one lane costs more), and refraction rays, whose
  // packet hits inside closed meshes can differ from rtcIntersect1's in the last bits (seen
  // on examples/frosted-glass.json) and which are few.
  TraceDepths depths;
  if (n == 1 || kind == RayKind::Refraction || !depthsWithin(from, kind, depths)) {
    for (int i = 0; i < n; ++i) out[i] = trace(from, dirs[i], kind, maxDistance, sampleIds[i]);
    return;
  }
  Vec3 above, below;
  from.spawnOrigins(above, below);
  Vec3 origins[EmbreeScene::kPacketWidth];
  float times[EmbreeScene::kPacketWidth];
  for (int i = 0; i < n; ++i) {
    origins[i] = from.spawnOriginFrom(above, below, dirs[i]);
    times[i] = from.hit.time;
  }
  countRays(kind, n);
  RayHitRecord recs[EmbreeScene::kPacketWidth];
  bool hit[EmbreeScene::kPacketWidth];
  embree_.intersectPacket(origins, dirs, times, n, 0.f, maxDistance, recs, hit);
  for (int i = 0; i < n; ++i)
    out[i] = hit[i] ? shadeHit(from, depths, sampleIds[i], recs[i], origins[i], dirs[i])
                    : TraceResult{false, 0.f, environment(from, dirs[i], nullptr)};
}

bool RenderScene::probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                        RayKind kind, ProbeHit& out) const {
  countRay(kind);
  RayHitRecord rec;
  if (!embree_.intersect(origin, dir, tnear, tfar, time, rec)) return false;
  out.distance = rec.t;
  out.instance = rec.instance;
  out.label = instances_[rec.instance].label;
  return true;
}

bool RenderScene::occluded(const Vec3& origin, const Vec3& dir, float maxDistance,
                           float time) const {
  countRay(RayKind::Shadow);
  return embree_.occluded(origin, dir, 0.f, maxDistance, time);
}

bool RenderScene::anyHit(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                         RayKind kind) const {
  countRay(kind);
  return embree_.occluded(origin, dir, tnear, tfar, time);
}

void RenderScene::anyHits(const Vec3* origins, const Vec3* dirs, int n, float tnear, float tfar,
                          float time, RayKind kind, bool* hit) const {
  static_assert(SceneServices::kAnyHitBatch <= EmbreeScene::kPacketWidth);
  countRays(kind, n);
  float tfars[EmbreeScene::kPacketWidth];
  std::fill_n(tfars, n, tfar);
  embree_.occludedPacket(origins, dirs, n, tnear, tfars, time, hit);
}

void RenderScene::occludedBatch(const Vec3* origins, const Vec3* dirs, const float* maxDistances,
                                int n, float time, bool* hit) const {
  static_assert(SceneServices::kAnyHitBatch <= EmbreeScene::kPacketWidth);
  countRays(RayKind::Shadow, n);
  embree_.occludedPacket(origins, dirs, n, 0.f, maxDistances, time, hit);
}

FinalGatherResult RenderScene::finalGather(const ShadingContext& ctx) const {
  return gatherFinal(*this, ctx);
}

const Shader* RenderScene::shaderNamed(const std::string& name) const {
  for (const std::unique_ptr<Shader>& s : shaders_)
    if (s->name() == name) return s.get();
  return nullptr;
}

Color RenderScene::environment(const ShadingContext& ctx, const Vec3& dir,
                               const Shader* shader) const {
  const Shader* env = shader ? shader : ctx.materialEnvironment;
  if (!env) return cameraEnvironment(ctx, dir);
  ShadingContext envCtx = ctx;
  envCtx.hit.I = dir;
  envCtx.setTermSink(nullptr);
  return env->eval(envCtx);
}

const std::vector<int>& RenderScene::instanceLights(int instance) const {
  static const std::vector<int> kNone;
  return instance >= 0 ? instances_[instance].lights : kNone;
}

RayCounts RenderScene::rayCounts() const {
  RayCounts total{};
  for (const RayCounts& local : rayCounters_)
    for (size_t k = 0; k < total.size(); ++k) total[k] += local[k];
  return total;
}

}  // namespace pf
