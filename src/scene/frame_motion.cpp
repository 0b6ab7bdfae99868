// The moving parts of a shot around one frame.
#include "scene/frame_motion.h"

#include <string>

namespace pf {

MotionSample motionSampleOf(const SceneDesc& desc) {
  MotionSample s;
  s.frame = desc.frame;
  s.camera = desc.camera;
  for (const InstanceDesc& i : desc.instances) s.instances.push_back(i.transform);
  return s;
}

FrameMotion stillMotion(const SceneDesc& desc) {
  FrameMotion m;
  m.now = motionSampleOf(desc);
  return m;
}

FrameMotion frameMotion(const SceneFile& file, const SceneDesc& atFrame, bool withVectors) {
  if (!file.animated()) return stillMotion(atFrame);
  const MotionBlurDesc& blur = atFrame.options.motionBlur;
  const double frame = atFrame.frame;
  FrameMotion m;
  for (size_t i = 0; i < atFrame.instances.size(); ++i)
    m.keyedInstances.push_back(
        file.animation().animatesUnder("/instances/" + std::to_string(i) + "/transform"));
  const double dataTime =
      blur.enabled ? frame + 0.5 * (double(blur.shutterOpen) + double(blur.shutterClose)) : frame;
  m.now = dataTime == frame ? motionSampleOf(atFrame) : motionSampleOf(file.at(dataTime));
  if (blur.enabled && blur.shutterClose > blur.shutterOpen) {
    const int steps = blur.steps;
    for (int k = 0; k < steps; ++k) {
      const double t = frame + blur.shutterOpen +
                       (double(blur.shutterClose) - double(blur.shutterOpen)) * k / (steps - 1);
      m.shutter.push_back(motionSampleOf(file.at(t)));
    }
  }
  if (withVectors) {
    m.next = motionSampleOf(file.at(dataTime + 1.0));
    m.previous = motionSampleOf(file.at(dataTime - 1.0));
  }
  return m;
}

}  // namespace pf
