// Screen-space motion of a surface point between frames.
#include "render/motion_vectors.h"

namespace pf {

Vec2 screenMotion(const RenderScene& scene, const SurfacePoint& hit, MotionDirection direction) {
  const bool forward = direction == MotionDirection::Forward;
  const RenderInstance& inst = scene.instances()[static_cast<size_t>(hit.instance)];
  const std::optional<Mat4>& then = forward ? inst.next : inst.previous;
  const std::optional<Camera>& cameraThen = forward ? scene.nextCamera() : scene.previousCamera();
  const Vec3 worldThen =
      then ? transformPoint(*then, transformPoint(hit.worldToObject, hit.P)) : hit.P;
  Vec2 now, later;
  if (!scene.camera().rasterOf(hit.P, now) ||
      !(cameraThen ? *cameraThen : scene.camera()).rasterOf(worldThen, later))
    return Vec2(0.f, 0.f);
  // Raster y grows downward; the pass's Y grows upward.
  return Vec2(later.x - now.x, now.y - later.y);
}

}  // namespace pf
