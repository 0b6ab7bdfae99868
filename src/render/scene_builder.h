// SceneDesc (plain data) -> RenderScene (Embree, shader nodes, lights).
#pragma once

#include <memory>

#include "io/color_manager.h"
#include "render/render_scene.h"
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

// The light-group names of a scene in index order: the outputs' explicit list,
// else every group a light names; lights without a group then form "default".
std::vector<std::string> lightGroupNames(const SceneDesc& desc);

}  // namespace pf
