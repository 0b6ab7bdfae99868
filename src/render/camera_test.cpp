// Tests of the cameras: ray directions, fov and matrices.
#include "render/camera.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

TEST(Camera, CenterRayLooksAtTargetAndEdgesSpanTheFov) {
  CameraDesc d;
  d.eye = Vec3(0, 0, 5);
  d.target = Vec3(0, 0, 0);
  d.fovDegrees = 90.f;
  Camera cam(d, 200, 100);
  CameraRay c = cam.generate(100.f, 50.f);
  EXPECT_NEAR(c.direction.z, -1.f, 1e-6f);
  // Top edge: vertical fov 90 -> 45 degrees up.
  CameraRay top = cam.generate(100.f, 0.f);
  EXPECT_NEAR(top.direction.y, std::sqrt(0.5f), 1e-5f);
  // Right edge: aspect 2 -> x/z = 2.
  CameraRay right = cam.generate(200.f, 50.f);
  EXPECT_NEAR(right.direction.x / -right.direction.z, 2.f, 1e-5f);
}

TEST(Camera, WorldToNdcMapsFrameCornersToUnitSquare) {
  CameraDesc d;
  d.eye = Vec3(1, 2, 3);
  d.target = Vec3(0, 1, -2);
  d.fovDegrees = 50.f;
  Camera cam(d, 64, 48);
  CameraRay r = cam.generate(64.f, 0.f);  // top right corner
  Vec3 p = r.origin + 7.f * r.direction;
  Vec3 ndc;
  cam.worldToNdc().multVecMatrix(p, ndc);  // divides by w
  EXPECT_NEAR(ndc.x, 1.f, 1e-4f);
  EXPECT_NEAR(ndc.y, 1.f, 1e-4f);
  Vec3 camSpace = transformPoint(cam.worldToCamera(), p);
  EXPECT_LT(camSpace.z, 0.f);  // in front = -Z
}

}  // namespace
}  // namespace pf
