// A glTF file as a whole scene (`passforge render scene.glb`): its camera, lights and mesh
// nodes written as a passforge scene document, which the scene parser then reads like any
// scene file (so --set overrides, checks and messages work the same).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pf {

class GltfFile;

// The scene document for `file`, read from `path` (as the scene names it):
// - the first camera of the default scene, else one that frames the meshes from +Z;
// - KHR_lights_punctual lights (photometric units over 683 lm/W, inverse-square falloff),
//   else one directional light along the view;
// - an object per mesh (type gltf) and an instance per mesh node with its world transform;
// - the default passes, written to <file stem>.exr in the working directory.
// The mapping is tabled in docs/scene-format.md (glTF scenes).
nlohmann::json gltfSceneDocument(const GltfFile& file, const std::string& path);

}  // namespace pf
