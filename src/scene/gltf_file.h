// glTF 2.0 files (.gltf with its buffers, or .glb) read with tinygltf into plain data: meshes,
// the node hierarchy of the default scene, cameras, KHR_lights_punctual lights and
// pbrMetallicRoughness materials. Every index, byte range and node link is checked against
// what the file holds before anything is read through it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "core/math.h"
#include "scene/geometry.h"

namespace pf {

struct GltfCamera {
  std::string name;
  Mat4 cameraToWorld;  // row-vector convention, scale removed; looks down -Z with +Y up
  bool orthographic = false;
  float yfovDegrees = 40.f;    // perspective
  float aspectRatio = 0.f;     // width / height; 0 = not given
  float orthoHeight = 2.f;     // orthographic: twice ymag
  int node = -1, camera = -1;  // the node and the camera, as indices into the file's arrays
};

struct GltfLight {
  std::string name;  // unique among the file's lights
  std::string type;  // point, spot, directional
  Color color{1.f, 1.f, 1.f, 1.f};
  float intensity = 1.f;  // as glTF states it: candela (point, spot) or lux (directional)
  float innerConeDegrees = 0.f, outerConeDegrees = 45.f;  // spot, from the axis
  Vec3 position{0.f};
  Vec3 direction{0.f, 0.f, -1.f};  // where it shines: the node's -Z
  int node = -1, light = -1;       // the node and the KHR_lights_punctual light, as indices
};

// A node of the default scene that shows a mesh.
struct GltfMeshNode {
  std::string name;  // the node's name, made unique among the mesh nodes
  int mesh = -1;
  int node = -1;  // the node's index in the file
  Mat4 objectToWorld;
};

class GltfFile {
 public:
  // Reads `path` (.gltf or .glb, by its content) and its external buffers. The file and each
  // buffer must be regular files within the obj_file limit (core/limits.h). Throws InputError
  // naming the file, the glTF pointer of the value (`/nodes/12/scale/0`) with its line:column
  // in a .gltf, and what is wrong (a value of the wrong type, an index outside the file, a
  // byte range past its buffer, a node cycle, an unsupported accessor, a version not 2.x).
  explicit GltfFile(const std::string& path);
  ~GltfFile();
  GltfFile(const GltfFile&) = delete;
  GltfFile& operator=(const GltfFile&) = delete;

  const std::string& path() const;

  // The meshes' names, unique ("mesh<i>" for a mesh without one).
  const std::vector<std::string>& meshNames() const;
  // The index of the mesh called `name`, or -1.
  int findMesh(const std::string& name) const;
  // One mesh in its own space: the triangles of all its primitives, each primitive's
  // material as a slot into the file's materials.
  TriangleMesh mesh(int index) const;
  // Every mesh node of the default scene with its node transform applied, as one mesh.
  TriangleMesh flattened() const;

  // The default scene (else the first), in traversal order.
  const std::vector<GltfMeshNode>& meshNodes() const;
  const std::vector<GltfCamera>& cameras() const;
  const std::vector<GltfLight>& lights() const;
  // The world-space bounds of the mesh nodes; false when they show no vertex.
  bool bounds(Vec3& lo, Vec3& hi) const;
  // Where the glTF pointer `pointer` is in the file (line:column in a .gltf).
  SourceLocation locate(const std::string& pointer) const;

 private:
  struct Impl;  // the tinygltf model and the traversed scene
  std::unique_ptr<Impl> impl_;
};

// Whether `path` names a glTF file by its extension (.gltf, .glb; any case).
bool isGltfPath(const std::string& path);

}  // namespace pf
