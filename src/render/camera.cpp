// Perspective and orthographic camera rays.
#include "render/camera.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pf {

Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  Vec3 back = normalize(eye - target);  // camera +Z points away from the target
  Vec3 right = normalize(cross(up, back));
  Vec3 trueUp = cross(back, right);
  return Mat4(right.x, right.y, right.z, 0.f, trueUp.x, trueUp.y, trueUp.z, 0.f, back.x, back.y,
              back.z, 0.f, eye.x, eye.y, eye.z, 1.f);
}

Camera::Camera(const CameraDesc& desc, int width, int height) : width_(width), height_(height) {
  cameraToWorld_ =
      desc.cameraToWorld ? *desc.cameraToWorld : lookAt(desc.eye, desc.target, desc.up);
  worldToCamera_ = cameraToWorld_.inverse();
  position_ = transformPoint(cameraToWorld_, Vec3(0.f));
  orthographic_ = desc.projection == "orthographic";
  aspect_ = static_cast<float>(width) / static_cast<float>(height);
  halfHeight_ = orthographic_ ? desc.orthoHeight / 2.f : std::tan(desc.fovDegrees * kPi / 360.f);

  // Camera space -> NDC. Perspective: x_ndc = x / (-z * halfHeight * aspect).
  Mat4 projection;
  if (orthographic_) {
    projection = Mat4(1.f / (halfHeight_ * aspect_), 0, 0, 0, 0, 1.f / halfHeight_, 0, 0, 0, 0, 1,
                      0, 0, 0, 0, 1);
  } else {
    projection = Mat4(1.f / (halfHeight_ * aspect_), 0, 0, 0, 0, 1.f / halfHeight_, 0, 0, 0, 0, -1,
                      -1, 0, 0, -1, 0);
  }
  worldToNdc_ = worldToCamera_ * projection;
}

CameraRay Camera::generate(float x, float y) const {
  CameraRay ray;
  if (!orthographic_) {
    generateBatch(&x, &y, 1, &ray);  // one arithmetic for one ray and for many
    return ray;
  }
  float sx = (2.f * x / static_cast<float>(width_) - 1.f) * halfHeight_ * aspect_;
  float sy = (1.f - 2.f * y / static_cast<float>(height_)) * halfHeight_;
  ray.origin = transformPoint(cameraToWorld_, Vec3(sx, sy, 0.f));
  ray.direction = normalize(transformDir(cameraToWorld_, Vec3(0.f, 0.f, -1.f)));
  return ray;
}

void Camera::generateBatch(const float* x, const float* y, int n, CameraRay* out) const {
  if (n > kBatch) throw std::logic_error("Camera::generateBatch: too many rays");
  if (orthographic_) {
    for (int k = 0; k < n; ++k) out[k] = generate(x[k], y[k]);
    return;
  }
  // The raster to the image plane, then Imath's multDirMatrix() of (sx, sy, -1), length()
  // and the division, one operation at a time as Imath does them (normalize()'s bits).
  const Mat4& m = cameraToWorld_;
  const float w = static_cast<float>(width_), h = static_cast<float>(height_);
  float dx[kBatch], dy[kBatch], dz[kBatch], len[kBatch];
  int anyTiny = 0;
  for (int k = 0; k < n; ++k) {
    const float sx = (2.f * x[k] / w - 1.f) * halfHeight_ * aspect_;
    const float sy = (1.f - 2.f * y[k] / h) * halfHeight_;
    dx[k] = sx * m[0][0] + sy * m[1][0] + -1.f * m[2][0];
    dy[k] = sx * m[0][1] + sy * m[1][1] + -1.f * m[2][1];
    dz[k] = sx * m[0][2] + sy * m[1][2] + -1.f * m[2][2];
    const float length2 = dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k];
    anyTiny |= length2 < 2.f * std::numeric_limits<float>::min() ? 1 : 0;
    len[k] = std::sqrt(length2);
  }
  if (anyTiny)  // Imath's lengthTiny(), never for a sane camera
    for (int k = 0; k < n; ++k) len[k] = Vec3(dx[k], dy[k], dz[k]).length();
  for (int k = 0; k < n; ++k) {
    const bool nonzero = len[k] > 0.f;  // normalize(): zero stays zero
    dx[k] = nonzero ? dx[k] / len[k] : 0.f;
    dy[k] = nonzero ? dy[k] / len[k] : 0.f;
    dz[k] = nonzero ? dz[k] / len[k] : 0.f;
  }
  for (int k = 0; k < n; ++k) out[k] = CameraRay{position_, Vec3(dx[k], dy[k], dz[k])};
}

bool Camera::rasterOf(const Vec3& world, Vec2& raster) const {
  const Vec3 p = transformPoint(worldToCamera_, world);
  float sx = p.x, sy = p.y;
  if (!orthographic_) {
    if (!(p.z < 0.f)) return false;
    sx /= -p.z;
    sy /= -p.z;
  }
  raster.x = (sx / (halfHeight_ * aspect_) + 1.f) * 0.5f * static_cast<float>(width_);
  raster.y = (1.f - sy / halfHeight_) * 0.5f * static_cast<float>(height_);
  return true;
}

}  // namespace pf
