// A glTF file as a whole scene (`passforge render scene.glb`): its camera, lights and mesh
// nodes written as a passforge scene document, which the scene parser then reads like any
// scene file (so --set overrides, checks and messages work the same).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pf {

class GltfFile;

// Where the values of the document come from, so that errors found in it name the user's
// file: document pointer prefixes (`/instances/3`) and the glTF pointers they were made
// from (`/nodes/12`).
struct GltfSceneOrigins {
  std::vector<std::pair<std::string, std::string>> prefixes;
  // The glTF pointer of the longest prefix of `documentPointer` listed; false when none is.
  bool find(const std::string& documentPointer, std::string& gltfPointer) const;
};

// The scene document for `file`, read from `path` (as the scene names it):
// - the first camera of the default scene, else one that frames the meshes from +Z;
// - KHR_lights_punctual lights (photometric units over 683 lm/W, inverse-square falloff),
//   else one directional light along the view;
// - an object per mesh (type gltf) and an instance per mesh node with its world transform;
// - the default passes, written to <file stem>.exr in the working directory.
// A camera's aspect ratio sets the frame's size, its longer side 640 pixels, so no aspect
// ratio makes a large frame; one outside [1/64, 64] is kept (clamped to 1 pixel) with a
// warning.
// The mapping is tabled in docs/scene-format.md (glTF scenes).
// `origins` and `warnings` (located in the glTF file: an absurd camera aspect ratio) are
// filled when given.
nlohmann::json gltfSceneDocument(const GltfFile& file, const std::string& path,
                                 GltfSceneOrigins* origins = nullptr,
                                 std::vector<std::string>* warnings = nullptr);

}  // namespace pf
