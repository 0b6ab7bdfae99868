// Keyframed scenes: values at frames, transforms per part, frame options, and errors that
// name the frame.
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/frame_motion.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"

namespace pf {
namespace {

SceneFile shotOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return SceneFile(text, "shot.json", ".", overrides, builtinShaders(), builtinLights());
}

const char* const kShot = R"({
  "options": {"frames": {"start": 1001, "end": 1010}, "fps": 25},
  "camera": {"eye": {"keys": [[1001, [0, 1, 5]], [1011, [10, 1, 5]]]},
             "fov": {"keys": [[1001, 40], [1006, 20]], "interpolation": "step"}},
  "lights": [{"name": "key", "type": "point", "position": [0, 3, 0],
              "intensity": {"keys": [[1001, 1], [1003, 3]], "interpolation": "smooth"}}],
  "shaders": [{"name": "red", "type": "mib_illum_lambert",
               "params": {"diffuse": {"keys": [[1, [1, 0, 0]], [3, [0, 0, 1]]]}}}],
  "materials": [{"name": "red", "surface": "red"}],
  "objects": [{"name": "ball", "type": "sphere"}],
  "instances": [{"name": "ball", "object": "ball", "material": "red",
                 "transform": {"rotate": {"axis": [0, 1, 0],
                                          "angle": {"keys": [[1001, 0], [1005, 90]]}},
                               "translate": {"keys": [[1001, [0, 0, 0]], [1003, [2, 0, 0]]]}}}]
})";

TEST(SceneAnimation, ValuesAtFramesFollowTheirKeys) {
  SceneFile shot = shotOf(kShot);
  ASSERT_TRUE(shot.animated());
  EXPECT_EQ(shot.stillFrame(), 1001);
  EXPECT_EQ(shot.options().frames.end, 1010);
  EXPECT_FLOAT_EQ(shot.options().fps, 25.f);

  SceneDesc f1 = shot.at(1001), f6 = shot.at(1006);
  EXPECT_FLOAT_EQ(f1.camera.eye.x, 0.f);
  EXPECT_FLOAT_EQ(f6.camera.eye.x, 5.f);
  EXPECT_FLOAT_EQ(shot.at(1005.5).camera.fovDegrees, 40.f);  // step holds until the key
  EXPECT_FLOAT_EQ(f6.camera.fovDegrees, 20.f);
  EXPECT_FLOAT_EQ(shot.at(1020).camera.eye.x, 10.f);  // holds after the last key
  EXPECT_FLOAT_EQ(shot.at(1002).lights[0].params.at("intensity").value.scalar, 2.f);
  EXPECT_FLOAT_EQ(shot.at(2).shaders[0].params.at("diffuse").value.color.r, 0.5f);
  EXPECT_FLOAT_EQ(shot.at(2).shaders[0].params.at("diffuse").value.color.b, 0.5f);

  // The instance: rotation 45 degrees about Y at 1003, translated by 2 in X.
  const Mat4 m = shot.at(1003).instances[0].transform;  // a copy: at() returns a temporary
  const Vec3 p = transformPoint(m, Vec3(1, 0, 0));
  EXPECT_NEAR(p.x, 2.f + std::cos(kPi / 4), 1e-5f);
  EXPECT_NEAR(std::fabs(p.z), std::sin(kPi / 4), 1e-5f);
  EXPECT_EQ(f1.frame, 1001.0);
}

TEST(SceneAnimation, EachFrameHasItsOwnSceneHash) {
  SceneFile shot = shotOf(kShot);
  EXPECT_EQ(shot.at(1002).sceneHash, shot.at(1002).sceneHash);
  EXPECT_NE(shot.at(1002).sceneHash, shot.at(1003).sceneHash);
  EXPECT_EQ(shot.at(1002).sceneHash.size(), 16u);
  // An override changes the evaluated scene, so its hash.
  EXPECT_NE(shotOf(kShot, {"options.samples=9"}).at(1002).sceneHash, shot.at(1002).sceneHash);
  // A still scene has one hash whatever the frame.
  SceneFile still = shotOf(R"({"camera": {"fov": 30}})");
  EXPECT_FALSE(still.animated());
  EXPECT_EQ(still.at(1).sceneHash, still.at(7).sceneHash);
}

TEST(SceneAnimation, MatrixKeysInterpolatePerPart) {
  // From identity to a 90-degree turn about Z, scale 3 and translation (4, 0, 0).
  SceneFile shot = shotOf(R"({
    "objects": [{"name": "ball", "type": "sphere"}],
    "instances": [{"name": "ball", "object": "ball", "transform": {"matrix": {"keys": [
      [0, [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]],
      [2, [0, 3, 0, 0,  -3, 0, 0, 0,  0, 0, 3, 0,  4, 0, 0, 1]]]}}}]})");
  const Mat4 m = shot.at(1).instances[0].transform;  // a copy: at() returns a temporary
  // Halfway: scale 2, 45 degrees, translation (2, 0, 0). A matrix lerp would shrink the
  // rotation; the parts do not.
  const Vec3 x = transformDir(m, Vec3(1, 0, 0));
  EXPECT_NEAR(x.length(), 2.f, 1e-5f);
  EXPECT_NEAR(x.x, 2.f * std::cos(kPi / 4), 1e-5f);
  EXPECT_NEAR(x.y, 2.f * std::sin(kPi / 4), 1e-5f);
  EXPECT_NEAR(m[3][0], 2.f, 1e-6f);
}

TEST(SceneAnimation, AValueOutOfRangeBetweenKeysNamesTheFrame) {
  // Catmull-Rom overshoots 179 on its way from 170 (the tangent at 2 comes from 3's drop).
  SceneFile fov = shotOf(R"({"camera": {"fov": {"keys": [[1, 170], [2, 179], [3, 100]],
                                                "interpolation": "smooth"}}})");
  try {
    fov.at(1.8);
    FAIL() << "fov overshoots 180 before frame 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(at frame 1.8)"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().jsonPath, "/camera/fov");
  }
}

TEST(FrameMotion, ShutterStepsAndNeighbourFrames) {
  SceneFile shot = shotOf(std::string(kShot).replace(
      std::string(kShot).find("\"fps\": 25"), 9,
      R"("fps": 25, "motion_blur": {"enabled": true, "shutter_open": 0, "shutter_close": 0.5})"));
  SceneDesc d = shot.at(1002);
  FrameMotion m = frameMotion(shot, d, true);
  ASSERT_EQ(m.shutter.size(), 3u);
  EXPECT_DOUBLE_EQ(m.shutter[0].frame, 1002.0);
  EXPECT_DOUBLE_EQ(m.shutter[2].frame, 1002.5);
  EXPECT_DOUBLE_EQ(m.now.frame, 1002.25);  // the shutter's middle
  ASSERT_TRUE(m.next && m.previous);
  EXPECT_DOUBLE_EQ(m.next->frame, 1003.25);
  EXPECT_DOUBLE_EQ(m.previous->frame, 1001.25);
  EXPECT_NEAR(m.now.camera.eye.x, 1.25f, 1e-6f);
  EXPECT_NEAR(m.shutter[1].instances[0][3][0], 1.25f, 1e-6f);  // translate x at 1002.25
  // Without keys nothing but `now`.
  SceneFile still = shotOf(R"({"options": {"motion_blur": {"enabled": true}}})");
  FrameMotion s = frameMotion(still, still.at(1), true);
  EXPECT_TRUE(s.shutter.empty());
  EXPECT_FALSE(s.next);
}

// Keyed transforms keep an instance out of the flattened top-level BVH (embree_scene.h).
TEST(FrameMotion, MarksTheInstancesWhoseTransformIsKeyed) {
  std::string text(kShot);
  const std::string keyed = R"("instances": [)";
  text.replace(text.find(keyed), keyed.size(),
               R"("instances": [{"name": "still", "object": "ball", "material": "red"},)");
  SceneFile shot = shotOf(text);
  FrameMotion m = frameMotion(shot, shot.at(1002), false);
  ASSERT_EQ(m.keyedInstances.size(), 2u);
  EXPECT_FALSE(m.keyedInstances[0]);
  EXPECT_TRUE(m.keyedInstances[1]);
  // A scene without keys marks none.
  SceneFile still = shotOf(R"({"camera": {"fov": 30}})");
  EXPECT_TRUE(frameMotion(still, still.at(1), false).keyedInstances.empty());
}

}  // namespace
}  // namespace pf
