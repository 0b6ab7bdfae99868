// What moves around one frame of a shot, as plain data at the times the renderer needs:
// the data rays' time, the shutter's time steps, and a frame later and earlier.
#pragma once

#include <optional>
#include <vector>

#include "core/math.h"
#include "scene/scene_desc.h"
#include "scene/scene_file.h"

namespace pf {

// The camera and every instance's transform (scene order) at one time.
struct MotionSample {
  double frame = 0.0;
  CameraDesc camera;
  std::vector<Mat4> instances;
};

struct FrameMotion {
  MotionSample now;  // the data rays' time: the shutter's middle, or the frame without blur
  // options.motion_blur.steps samples from shutter_open to shutter_close; empty when blur
  // is off or nothing moves.
  std::vector<MotionSample> shutter;
  // One frame after and before `now` (the motion passes); unset for a still scene.
  std::optional<MotionSample> next, previous;
  // Per instance: its transform is keyed somewhere in the shot. Such instances keep an
  // instanced BVH (a new frame re-commits only the top level); the others may be
  // flattened into it (render/embree_scene.h). Empty: none is keyed.
  std::vector<bool> keyedInstances;
};

MotionSample motionSampleOf(const SceneDesc& desc);

// A still scene's: everything at its frame.
FrameMotion stillMotion(const SceneDesc& desc);

// The motion of `file` around `atFrame` (file.at(frame)). `withVectors` adds next and
// previous. A scene without keys has only `now`.
FrameMotion frameMotion(const SceneFile& file, const SceneDesc& atFrame, bool withVectors);

}  // namespace pf
