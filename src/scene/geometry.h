// Object geometry as plain data: triangle meshes and analytic spheres.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/color.h"
#include "core/math.h"

namespace pf {

// A material read from an OBJ's MTL file (colors as written: linear Rec.709).
struct ObjMaterial {
  std::string name;
  Color ambient{0.f, 0.f, 0.f, 1.f};     // Ka
  Color diffuse{0.8f, 0.8f, 0.8f, 1.f};  // Kd
  Color specular{0.f, 0.f, 0.f, 1.f};    // Ks
  float exponent = 10.f;                 // Ns
  Color emission{0.f, 0.f, 0.f, 1.f};    // Ke: the surface glows (passforge_emitter)
};

// An image a glTF material uses: a file, or bytes embedded in the glTF (a GLB buffer view
// or a data: URI), still encoded (PNG, JPEG).
struct GltfImage {
  std::string file;  // "" when embedded
  std::shared_ptr<const std::string> bytes;
  std::string extension;  // of the embedded bytes: ".png", ".jpg"
  bool empty() const { return file.empty() && !bytes; }
};

// A glTF 2.0 pbrMetallicRoughness material (colors linear Rec.709, as glTF defines them),
// with KHR_materials_specular, KHR_materials_ior and KHR_materials_emissive_strength
// folded in. scene_builder maps it onto the base shaders (docs/scene-format.md, glTF).
struct GltfMaterial {
  std::string name;
  Color baseColor{1.f, 1.f, 1.f, 1.f};
  GltfImage baseColorTexture;  // sRGB; multiplies baseColor
  float metallic = 1.f, roughness = 1.f;
  Color specularColor{1.f, 1.f, 1.f, 1.f};  // KHR_materials_specular color x factor
  float ior = 1.5f;                         // KHR_materials_ior
  Color emission{0.f, 0.f, 0.f, 1.f};       // emissiveFactor x emissive_strength
};

// A mesh's material: from an OBJ's MTL file or from a glTF file.
using MeshMaterial = std::variant<ObjMaterial, GltfMaterial>;

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<uint32_t> indices;  // 3 per triangle
  // Shading normals, uvs and tangents (glTF TANGENT: the direction of increasing u, which
  // then replaces the dP/du derived from the uv layout). Each is empty (the face normal,
  // barycentrics, the uv layout's dP/du) or holds one value per corner, 3 per triangle; or,
  // with attributesPerVertex, one per position, shared by every corner at it (an OBJ whose
  // corners all read `f i/i/i`): 20 bytes per vertex instead of 60 per triangle.
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<Vec3> tangents;
  bool attributesPerVertex = false;
  // Per triangle, an index into materials (-1 = none); empty when no triangle has one.
  std::vector<int> materialSlots;
  std::vector<MeshMaterial> materials;

  size_t triangleCount() const { return indices.size() / 3; }
  int materialSlot(size_t tri) const { return materialSlots.empty() ? -1 : materialSlots[tri]; }
  // Where corner k (0-2) of triangle `tri` finds its normal, uv and tangent.
  size_t attributeIndex(size_t tri, int k) const {
    const size_t corner = 3 * tri + static_cast<size_t>(k);
    return attributesPerVertex ? indices[corner] : corner;
  }
};

struct Geometry {
  enum class Kind { Mesh, Sphere } kind = Kind::Mesh;
  TriangleMesh mesh;   // Kind::Mesh
  float radius = 1.f;  // Kind::Sphere, centered at the origin
};

}  // namespace pf
