// Object geometry as plain data: triangle meshes and analytic spheres.
#pragma once

#include <string>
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

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<uint32_t> indices;    // 3 per triangle
  std::vector<Vec3> cornerNormals;  // 3 per triangle, or empty (use the face normal)
  std::vector<Vec2> cornerUvs;      // 3 per triangle, or empty (use barycentrics)
  std::vector<int> materialSlots;   // per triangle, index into materials; -1 = none
  std::vector<ObjMaterial> materials;

  size_t triangleCount() const { return indices.size() / 3; }
};

struct Geometry {
  enum class Kind { Mesh, Sphere } kind = Kind::Mesh;
  TriangleMesh mesh;   // Kind::Mesh
  float radius = 1.f;  // Kind::Sphere, centered at the origin
};

}  // namespace pf
