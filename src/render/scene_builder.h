// SceneDesc (plain data) -> RenderScene (Embree, shader nodes, lights).
#pragma once

#include <memory>

#include "io/color_manager.h"
#include "render/render_scene.h"
#include "scene/frame_motion.h"
#include "scene/scene_desc.h"
#include "shading/shader.h"

namespace pf {

struct BuiltScene {
  std::unique_ptr<ColorManager> color;
  std::unique_ptr<RenderScene> scene;
  size_t triangles = 0;  // for stats
};

// Throws InputError (with the desc's source location) for invalid values the
// parser could not judge, e.g. a light-list mode, or an unreadable OBJ.
BuiltScene buildScene(const SceneDesc& desc, const ShaderRegistry& shaders);

// Builds the frames of one scene file: the first completely, each later one by changing
// only what a shot animates, so objects keep their BVHs and OBJ files are read once.
class ShotBuilder {
 public:
  explicit ShotBuilder(const ShaderRegistry& shaders);
  ~ShotBuilder();
  ShotBuilder(const ShotBuilder&) = delete;
  ShotBuilder& operator=(const ShotBuilder&) = delete;

  // The first frame: everything. `desc` must outlive the next call.
  BuiltScene build(const SceneDesc& desc, const FrameMotion& motion);
  // A later frame into `built`: the camera and the instance transforms, and with
  // `shading` every shader node, light and material again (their values are animated).
  void update(BuiltScene& built, const SceneDesc& desc, const FrameMotion& motion, bool shading);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The id a shader node's sample patterns are keyed by: a fixed hash of its name (FNV-1a,
// not std::hash), so tiles rendered on different hosts and builds merge exactly.
uint64_t shaderNodeIdOf(const std::string& name);

// The light-group names of a scene in index order: the outputs' explicit list,
// else every group a light names; lights without a group then form "default".
std::vector<std::string> lightGroupNames(const SceneDesc& desc);

}  // namespace pf
