// Recording the renderer's rays and replaying them with bare Embree calls.
#include "ray_replay.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/sampler.h"

namespace pf::bench {
namespace {

float boundedOrInfinite(float tfar) {
  return tfar > 0.f ? tfar : std::numeric_limits<float>::infinity();
}

}  // namespace

RecordedRay closestHitRay(const Vec3& o, const Vec3& d, float tnear, float tfar, float time) {
  return RecordedRay{{o.x, o.y, o.z}, tnear, {d.x, d.y, d.z}, boundedOrInfinite(tfar), time, 0u};
}

RecordedRay anyHitRay(const Vec3& o, const Vec3& d, float tnear, float tfar, float time) {
  return RecordedRay{{o.x, o.y, o.z}, tnear, {d.x, d.y, d.z}, boundedOrInfinite(tfar), time, 1u};
}

TraceResult RayRecorder::trace(const ShadingContext& from, const Vec3& dir, RayKind kind,
                               float maxDistance, uint64_t sampleId) const {
  const int reflection = from.reflectionDepth + (kind == RayKind::Reflection ? 1 : 0);
  const int refraction = from.refractionDepth + (kind == RayKind::Refraction ? 1 : 0);
  if (reflection <= scene_.maxReflectionDepth() && refraction <= scene_.maxRefractionDepth())
    log_.push_back(closestHitRay(from.spawnOrigin(dir), dir, 0.f, maxDistance, from.hit.time));
  return scene_.trace(from, dir, kind, maxDistance, sampleId);
}

bool RayRecorder::probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                        RayKind kind, ProbeHit& out) const {
  log_.push_back(closestHitRay(origin, dir, tnear, tfar, time));
  return scene_.probe(origin, dir, tnear, tfar, time, kind, out);
}

bool RayRecorder::occluded(const Vec3& origin, const Vec3& dir, float maxDistance,
                           float time) const {
  log_.push_back(anyHitRay(origin, dir, 0.f, maxDistance, time));
  return scene_.occluded(origin, dir, maxDistance, time);
}

bool RayRecorder::anyHit(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
                         RayKind kind) const {
  log_.push_back(anyHitRay(origin, dir, tnear, tfar, time));
  return scene_.anyHit(origin, dir, tnear, tfar, time, kind);
}

void recordPixelRow(const RenderScene& scene, int y, int samples, bool dataRays,
                    std::vector<RecordedRay>& out) {
  out.clear();
  RayRecorder recorder(scene, out);
  TermSink sink(static_cast<int>(scene.lightGroups().size()));
  const int width = scene.options().width;
  for (int x = 0; x < width; ++x) {
    const SampleKey pixelKey = SampleKey::forPixel(x, y);
    for (uint32_t s = 0; s < static_cast<uint32_t>(samples); ++s) {
      const Vec2 j = sample2D(pixelKey.with(SamplePurpose::PixelFilter), s);
      const CameraRay ray =
          scene.cameraRay(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y, 0.5f);
      out.push_back(closestHitRay(ray.origin, ray.direction, 0.f, 0.f, 0.5f));
      ShadingContext ctx(recorder, pixelKey, s);
      sink.clear();
      ctx.setTermSink(&sink);
      ctx.hit.time = 0.5f;
      if (!scene.intersect(ray.origin, ray.direction, 0.f, 0.f, 0.5f, RayKind::Camera, ctx.hit))
        continue;
      ctx.hit.footprint = scene.camera().pixelWidthAt(ctx.hit.t) /
                          std::sqrt(std::max(std::abs(ctx.hit.dotNd), 0.05f));
      scene.shadeSurface(ctx);
    }
    if (dataRays) {
      const CameraRay c =
          scene.cameraRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, 0.5f);
      out.push_back(closestHitRay(c.origin, c.direction, 0.f, 0.f, 0.5f));
    }
  }
}

RayBatches recordFrame(const RenderScene& scene, int samples, bool dataRays) {
  RayBatches rows(static_cast<size_t>(scene.options().height));
  tbb::parallel_for(size_t{0}, rows.size(), [&](size_t y) {
    recordPixelRow(scene, static_cast<int>(y), samples, dataRays, rows[y]);
  });
  return rows;
}

double replayRays(RTCScene scene, const RayBatches& batches, int threads) {
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, batches.size(), [&](size_t b) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      for (const RecordedRay& r : batches[b]) {
        RTCRayHit rh;
        rh.ray.org_x = r.org[0];
        rh.ray.org_y = r.org[1];
        rh.ray.org_z = r.org[2];
        rh.ray.tnear = r.tnear;
        rh.ray.dir_x = r.dir[0];
        rh.ray.dir_y = r.dir[1];
        rh.ray.dir_z = r.dir[2];
        rh.ray.time = r.time;
        rh.ray.tfar = r.tfar;
        rh.ray.mask = 0xffffffffu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        if (r.anyHit) {
          rtcOccluded1(scene, &context, &rh.ray);
        } else {
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene, &context, &rh);
        }
      }
    });
  });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double replayRaysWithHitPoints(const RenderScene& scene, const RayBatches& batches, int threads) {
  const EmbreeScene& embree = scene.embree();
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, batches.size(), [&](size_t b) {
      SurfacePoint point;
      RayHitRecord hit;
      for (const RecordedRay& r : batches[b]) {
        const Vec3 origin(r.org[0], r.org[1], r.org[2]), dir(r.dir[0], r.dir[1], r.dir[2]);
        if (r.anyHit)
          embree.occluded(origin, dir, r.tnear, r.tfar, r.time);
        else if (embree.intersect(origin, dir, r.tnear, r.tfar, r.time, hit))
          scene.surfaceAt(hit, origin, dir, r.time, point);
      }
    });
  });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

uint64_t rayCount(const RayBatches& batches) {
  uint64_t n = 0;
  for (const auto& b : batches) n += b.size();
  return n;
}

}  // namespace pf::bench
