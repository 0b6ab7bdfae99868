// Screen-space motion of a surface point between frames, for the motion passes.
#pragma once

#include "core/math.h"
#include "render/render_scene.h"

namespace pf {

enum class MotionDirection { Forward, Backward };

// Where `hit` (found by a data ray) moves on screen by the next (Forward) or previous frame:
// the same object-space point under its instance's transform then, seen by the camera
// then, minus where it is now. Pixels, X right, Y up (Nuke's convention). (0, 0) when the
// point is behind the camera then or now.
Vec2 screenMotion(const RenderScene& scene, const SurfacePoint& hit, MotionDirection direction);

}  // namespace pf
