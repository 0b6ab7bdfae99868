// Perspective and orthographic cameras. Camera space is right-handed, looking
// down -Z with +Y up (as OpenEXR's worldToCamera consumers like Nuke expect).
#pragma once

#include "core/math.h"
#include "scene/scene_desc.h"

namespace pf {

struct CameraRay {
  Vec3 origin;
  Vec3 direction;  // unit
};

class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);

  // (x, y) in raster pixels of the full frame, y down; pixel centers at +0.5.
  CameraRay generate(float x, float y) const;
  // generate(x[k], y[k]) for k < n, the same bits; a perspective camera's directions in
  // loops that vectorize.
  void generateBatch(const float* x, const float* y, int n, CameraRay* out) const;
  static constexpr int kBatch = 16;  // the most rays one generateBatch() call takes
  // Where a world point lands in raster pixels (y down), as generate() would aim at it;
  // false when it is behind a perspective camera.
  bool rasterOf(const Vec3& world, Vec2& raster) const;

  const Mat4& cameraToWorld() const { return cameraToWorld_; }
  const Mat4& worldToCamera() const { return worldToCamera_; }
  // World to normalized device coordinates: x, y in [-1, 1] across the frame
  // (y up), as written in the EXR worldToNDC attribute.
  const Mat4& worldToNdc() const { return worldToNdc_; }
  Vec3 position() const { return position_; }
  Vec3 forward() const { return normalize(transformDir(cameraToWorld_, Vec3(0.f, 0.f, -1.f))); }
  bool isOrthographic() const { return orthographic_; }
  // World-space width of one pixel at `distance` along a camera ray.
  float pixelWidthAt(float distance) const {
    float atUnitDistance = 2.f * halfHeight_ / static_cast<float>(height_);
    return orthographic_ ? atUnitDistance : atUnitDistance * distance;
  }

 private:
  Mat4 cameraToWorld_, worldToCamera_, worldToNdc_;
  Vec3 position_;  // the eye: cameraToWorld_ applied to the origin, once
  bool orthographic_ = false;
  float halfHeight_ = 1.f;  // tan(fov/2) (perspective) or ortho half height
  float aspect_ = 1.f;
  int width_, height_;
};

// Look-at camera-to-world matrix (row-vector convention).
Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up);

}  // namespace pf
