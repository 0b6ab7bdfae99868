// The building half of the object types: one row per type of scene/object_types.h, by the
// same name, turning an ObjectDesc into its Geometry (a mesh read or made, or a sphere).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/geometry.h"
#include "scene/gltf_file.h"
#include "scene/scene_desc.h"

namespace pf {

// What the builders share over one shot.
struct ObjectBuildContext {
  std::string sceneDirectory;  // relative file names (scenes built in code) resolve here
  std::map<std::string, std::unique_ptr<GltfFile>> gltfFiles;  // each file read once
};

struct ObjectBuilder {
  std::string name;  // the ObjectType's
  void (*build)(const ObjectDesc& object, ObjectBuildContext& context, Geometry& out) = nullptr;
};

// Every builder, one per object type.
const std::vector<ObjectBuilder>& objectBuilders();
// The builder of `object.type`; throws InputError at the object when there is none.
const ObjectBuilder& objectBuilderFor(const ObjectDesc& object);

}  // namespace pf
