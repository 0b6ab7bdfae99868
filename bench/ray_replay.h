// Recorded rays for the benches' baselines. A bench renders a frame, then records
// (untimed) every ray the renderer traces for it: the camera rays its loop regenerates,
// and every ray a shader asks SceneServices for, through RayRecorder. The baseline then
// replays them with bare rtcIntersect1 / rtcOccluded1 calls on the renderer's Embree
// scene: no passforge code runs in its timed loop.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "forwarding_services.h"

namespace pf::bench {

// One ray as Embree gets it. anyHit: rtcOccluded1, else rtcIntersect1.
struct RecordedRay {
  float org[3];
  float tnear;
  float dir[3];
  float tfar;  // +inf when unbounded, as RenderScene passes it
  float time;
  uint32_t anyHit;
};

// The rays of one task (a row of pixels), in the order the renderer traced them.
using RayBatches = std::vector<std::vector<RecordedRay>>;

RecordedRay closestHitRay(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time);
RecordedRay anyHitRay(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time);

// Forwards every call to the render scene and appends the rays it traces to `log`:
// trace() (unless past the trace depth, where RenderScene shoots none), probe(),
// occluded() and anyHit().
class RayRecorder final : public ForwardingServices {
 public:
  RayRecorder(const RenderScene& scene, std::vector<RecordedRay>& log)
      : ForwardingServices(scene), log_(log) {}

  TraceResult trace(const ShadingContext& from, const Vec3& dir, RayKind kind, float maxDistance,
                    uint64_t sampleId) const override;
  bool probe(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time, RayKind kind,
             ProbeHit& out) const override;
  bool occluded(const Vec3& origin, const Vec3& dir, float maxDistance, float time) const override;
  bool anyHit(const Vec3& origin, const Vec3& dir, float tnear, float tfar, float time,
              RayKind kind) const override;

 private:
  std::vector<RecordedRay>& log_;
};

// Records row y as PixelRenderer traces it: for each pixel and camera sample, the jittered
// camera ray and every ray the shading of its hit traces; then, with `dataRays`, the
// pixel-centre data ray. The scene must not be motion blurred (the bench scenes are not).
void recordPixelRow(const RenderScene& scene, int y, int samples, bool dataRays,
                    std::vector<RecordedRay>& out);
// Every row of the frame, recorded in parallel: one batch per row.
RayBatches recordFrame(const RenderScene& scene, int samples, bool dataRays);

// Replays every batch with bare Embree calls on `threads` threads; returns the seconds.
double replayRays(RTCScene scene, const RayBatches& batches, int threads);
// The same rays one by one, each closest hit then made a shading point
// (RenderScene::surfaceAt), nothing shaded or counted: not a baseline (it runs passforge's
// code), but the ceiling of the ratio for a renderer that makes a shading point of every
// hit, however cheap its camera, shaders and film. Returns the seconds.
double replayRaysWithHitPoints(const RenderScene& scene, const RayBatches& batches, int threads);
uint64_t rayCount(const RayBatches& batches);

}  // namespace pf::bench
