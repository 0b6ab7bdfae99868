// Built-in primitives as triangle meshes (quad, box).
#include "scene/primitives.h"

namespace pf {
namespace {

// Appends one planar quad (corners counter-clockwise seen from the front).
void addQuad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  uint32_t base = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {a, b, c, d});
  const uint32_t tri[6] = {0, 1, 2, 0, 2, 3};
  const Vec2 uv[4] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  for (uint32_t k : tri) {
    m.indices.push_back(base + k);
    m.uvs.push_back(uv[k]);
  }
  m.materialSlots.insert(m.materialSlots.end(), {-1, -1});
}

}  // namespace

TriangleMesh makeQuad(float sizeX, float sizeZ) {
  TriangleMesh m;
  float x = sizeX / 2, z = sizeZ / 2;
  // Counter-clockwise seen from +Y: (-x,+z) -> (+x,+z) -> (+x,-z) -> (-x,-z).
  addQuad(m, Vec3(-x, 0, z), Vec3(x, 0, z), Vec3(x, 0, -z), Vec3(-x, 0, -z));
  return m;
}

TriangleMesh makeBox(const Vec3& size) {
  TriangleMesh m;
  Vec3 h = size / 2.f;
  Vec3 p[8];
  for (int i = 0; i < 8; ++i)
    p[i] = Vec3(i & 1 ? h.x : -h.x, i & 2 ? h.y : -h.y, i & 4 ? h.z : -h.z);
  addQuad(m, p[4], p[5], p[7], p[6]);  // +Z
  addQuad(m, p[1], p[0], p[2], p[3]);  // -Z
  addQuad(m, p[5], p[1], p[3], p[7]);  // +X
  addQuad(m, p[0], p[4], p[6], p[2]);  // -X
  addQuad(m, p[6], p[7], p[3], p[2]);  // +Y
  addQuad(m, p[0], p[1], p[5], p[4]);  // -Y
  return m;
}

}  // namespace pf
