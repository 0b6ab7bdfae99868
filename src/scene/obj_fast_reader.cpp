// The fast OBJ reader: the text cut into chunks at line ends, and three passes over them,
// each chunk on its own thread:
//   1. count each chunk's lines and check its faces (so every list can be sized once, in
//      the mesh itself, and each chunk knows where its lines start in the file);
//   2. read the v, vt and vn numbers into place;
//   3. read the faces into place, now that every position, uv and normal is known.
// Between 2 and 3 the usemtl and mtllib statements are resolved in file order. Numbers are
// read with tinyobjloader's arithmetic and quads split along its diagonal
// (obj_fast_syntax.h), so a render never depends on which reader read the file. The worker
// threads allocate nothing large: the mesh's arrays are sized on the calling thread.
#include "scene/obj_fast_reader.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstring>

#include "scene/obj_data.h"
#include "scene/obj_fast_syntax.h"
#include "scene/obj_materials.h"

namespace pf {
namespace {

using obj::Corner;
using obj::LineKind;
using obj::LinesAbove;

// About 1 MiB of text per task: enough to hide the task overhead, small enough that two
// cores share a 37 MB file evenly.
constexpr size_t kChunkBytes = size_t(1) << 20;

// A `usemtl` or `mtllib` statement, kept as text: materials are resolved in file order once
// the chunks are counted.
struct Statement {
  LineKind kind;
  size_t triangle;   // the chunk's triangles before the statement
  std::string text;  // the material name, or the mtllib file list
};

// What pass 1 finds in one chunk, in the chunk's own numbering.
struct Chunk {
  const char* begin = nullptr;
  const char* end = nullptr;
  LinesAbove lines;  // its v, vt and vn lines
  size_t triangles = 0, corners = 0, cornersWithUv = 0, cornersWithNormal = 0;
  bool uvsFollowPositions = true, normalsFollowPositions = true;
  // A face may name only lines above it: the most lines of earlier chunks that a positive
  // index needs, and the lowest (most negative) chunk-numbered relative index.
  LinesAbove needed, lowest;
  std::vector<Statement> statements;
  bool declined = false;
  // Pass 3: where the chunk starts in the file's numbering, and its first material.
  LinesAbove start;
  size_t firstTriangle = 0;
  int material = -1;
  std::vector<int> statementMaterials;  // the material after each statement
};

std::vector<Chunk> cutIntoChunks(std::string_view text) {
  std::vector<Chunk> chunks;
  const char* const end = text.data() + text.size();
  for (const char* p = text.data(); p < end;) {
    const char* cut = p + std::min(kChunkBytes, static_cast<size_t>(end - p));
    const void* newline =
        cut < end ? std::memchr(cut, '\n', static_cast<size_t>(end - cut)) : nullptr;
    cut = newline ? static_cast<const char*>(newline) + 1 : end;
    chunks.push_back(Chunk{});
    chunks.back().begin = p;
    chunks.back().end = cut;
    p = cut;
  }
  return chunks;
}

// Calls `line(kind, rest, eol)` for each line of the chunk; stops when it returns false.
template <typename LineFunction>
void forEachLine(const Chunk& chunk, LineFunction&& line) {
  for (const char* p = chunk.begin; p < chunk.end;) {
    const char* eol = obj::lineEnd(p, chunk.end);
    const obj::Line l = obj::classifyLine(p, eol);
    if (!line(l.kind, l.rest, eol)) return;
    p = eol + 1;
  }
}

// Records what one index reaches: a relative one, how far back (in the chunk's numbering);
// a positive one, how many lines of earlier chunks it needs.
void checkReach(bool relative, int index, int64_t above, int64_t& needed, int64_t& lowest) {
  if (relative)
    lowest = std::min<int64_t>(lowest, index);
  else
    needed = std::max<int64_t>(needed, int64_t(index) + 1 - above);
}

// Pass 1: counts, the faces checked, the statements kept.
void countChunk(Chunk& c) {
  forEachLine(c, [&](LineKind kind, const char* rest, const char* eol) {
    switch (kind) {
      case LineKind::Position:
        ++c.lines.positions;
        return true;
      case LineKind::Uv:
        ++c.lines.uvs;
        return true;
      case LineKind::Normal:
        ++c.lines.normals;
        return true;
      case LineKind::Declined:
        c.declined = true;
        return false;
      case LineKind::UseMtl:
      case LineKind::MtlLib: {
        const char* textEnd = eol;
        if (kind == LineKind::UseMtl) {  // the name: the next blank-separated word
          while (rest < eol && (*rest == ' ' || *rest == '\t')) ++rest;
          textEnd = rest;
          while (textEnd < eol && *textEnd != ' ' && *textEnd != '\t') ++textEnd;
        }
        c.statements.push_back({kind, c.triangles, std::string(rest, textEnd)});
        return true;
      }
      case LineKind::Face: {
        Corner corners[obj::kMaxCorners];
        const int n = obj::readFace(rest, eol, c.lines, corners);
        if (n == 0) {
          c.declined = true;
          return false;
        }
        for (int k = 0; k < n; ++k) {
          const Corner& q = corners[k];
          checkReach(q.relativePosition, q.position, c.lines.positions, c.needed.positions,
                     c.lowest.positions);
          if (q.hasUv) checkReach(q.relativeUv, q.uv, c.lines.uvs, c.needed.uvs, c.lowest.uvs);
          if (q.hasNormal)
            checkReach(q.relativeNormal, q.normal, c.lines.normals, c.needed.normals,
                       c.lowest.normals);
          c.cornersWithUv += q.hasUv;
          c.cornersWithNormal += q.hasNormal;
          c.uvsFollowPositions &= !q.hasUv || (!q.relative() && q.uv == q.position);
          c.normalsFollowPositions &= !q.hasNormal || (!q.relative() && q.normal == q.position);
        }
        c.corners += static_cast<size_t>(n);
        c.triangles += static_cast<size_t>(n - 2);
        return true;
      }
      case LineKind::Ignored:
        return true;
    }
    return true;
  });
}

// Whether the chunk's faces name only lines above them, given where it starts.
bool namesOnlyLinesAbove(const Chunk& c, const LinesAbove& start) {
  auto covers = [](int64_t above, int64_t needed, int64_t lowest) {
    return needed <= above && above + lowest >= 0;
  };
  return covers(start.positions, c.needed.positions, c.lowest.positions) &&
         covers(start.uvs, c.needed.uvs, c.lowest.uvs) &&
         covers(start.normals, c.needed.normals, c.lowest.normals);
}

// The lists that pass 2 fills: positions straight into the mesh; uvs and normals into the
// mesh when they are per vertex, else into these lists for pass 3 to pick per corner.
struct VertexLists {
  Vec3* positions;
  Vec2* uvs;
  Vec3* normals;
};

// Pass 2: the numbers of v, vt and vn lines. False if one is in a form not taken.
bool readVertices(const Chunk& c, const VertexLists& out) {
  Vec3* position = out.positions + c.start.positions;
  Vec2* uv = out.uvs + c.start.uvs;
  Vec3* normal = out.normals + c.start.normals;
  bool ok = true;
  forEachLine(c, [&](LineKind kind, const char* rest, const char* eol) {
    float v[3];
    switch (kind) {
      case LineKind::Position:
        ok = obj::readNumbers(rest, eol, 3, v);
        *position++ = Vec3(v[0], v[1], v[2]);
        break;
      case LineKind::Uv:
        ok = obj::readNumbers(rest, eol, 2, v);
        *uv++ = Vec2(v[0], v[1]);
        break;
      case LineKind::Normal:
        ok = obj::readNumbers(rest, eol, 3, v);
        *normal++ = Vec3(v[0], v[1], v[2]);
        break;
      default:
        break;
    }
    return ok;
  });
  return ok;
}

// tinyobjloader's quad split: along the shorter diagonal, in float.
void splitQuad(const Corner* q, const Vec3* positions, Corner* out) {
  auto squaredDiagonal = [&](const Corner& a, const Corner& b) {
    const Vec3 &pa = positions[a.position], &pb = positions[b.position];
    const float dx = pb.x - pa.x, dy = pb.y - pa.y, dz = pb.z - pa.z;
    return dx * dx + dy * dy + dz * dz;
  };
  static const int kAlong02[6] = {0, 1, 2, 0, 2, 3}, kAlong13[6] = {0, 1, 3, 1, 2, 3};
  const int* order =
      squaredDiagonal(q[0], q[2]) < squaredDiagonal(q[1], q[3]) ? kAlong02 : kAlong13;
  for (int k = 0; k < 6; ++k) out[k] = q[order[k]];
}

// Pass 3: the faces, their corners in the file's numbering, into the mesh.
void readFaces(const Chunk& c, const VertexLists& lists, TriangleMesh& mesh) {
  const bool perCornerUvs = !mesh.uvs.empty() && !mesh.attributesPerVertex;
  const bool perCornerNormals = !mesh.normals.empty() && !mesh.attributesPerVertex;
  const bool withSlots = !mesh.materialSlots.empty();
  LinesAbove above = c.start;
  size_t triangle = c.firstTriangle, localTriangle = 0, nextStatement = 0;
  int material = c.material;
  forEachLine(c, [&](LineKind kind, const char* rest, const char* eol) {
    switch (kind) {
      case LineKind::Position:
        ++above.positions;
        break;
      case LineKind::Uv:
        ++above.uvs;
        break;
      case LineKind::Normal:
        ++above.normals;
        break;
      case LineKind::Face: {
        while (nextStatement < c.statements.size() &&
               c.statements[nextStatement].triangle == localTriangle)
          material = c.statementMaterials[nextStatement++];
        Corner face[obj::kMaxCorners], split[6];
        const int n = obj::readFace(rest, eol, above, face);  // read and checked in pass 1
        const Corner* corners = face;
        if (n == 4) {
          splitQuad(face, lists.positions, split);
          corners = split;
        }
        for (int t = 0; t < n - 2; ++t, ++triangle, ++localTriangle) {
          for (int k = 0; k < 3; ++k) {
            const Corner& q = corners[3 * t + k];
            mesh.indices[3 * triangle + k] = static_cast<uint32_t>(q.position);
            if (perCornerUvs) mesh.uvs[3 * triangle + k] = lists.uvs[q.uv];
            if (perCornerNormals) mesh.normals[3 * triangle + k] = lists.normals[q.normal];
          }
          if (withSlots) mesh.materialSlots[triangle] = material;
        }
        break;
      }
      default:
        break;
    }
    return true;
  });
}

template <typename Body>
void forEachChunk(std::vector<Chunk>& chunks, Body&& body) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks.size(), 1),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i < r.end(); ++i) body(chunks[i]);
                    });
}

}  // namespace

std::optional<TriangleMesh> readObjFast(std::string_view text, const std::filesystem::path& dir,
                                        const SourceLocation& where) {
  // Empty: tinyobjloader's reader reports it (and memchr must not see a null pointer).
  if (text.empty() || std::memchr(text.data(), '\0', text.size())) return std::nullopt;
  std::vector<Chunk> chunks = cutIntoChunks(text);
  forEachChunk(chunks, countChunk);

  LinesAbove total;
  size_t triangles = 0, corners = 0, cornersWithUv = 0, cornersWithNormal = 0;
  AttributeLayout layout;
  for (Chunk& c : chunks) {
    if (c.declined || !namesOnlyLinesAbove(c, total)) return std::nullopt;
    c.start = total;
    c.firstTriangle = triangles;
    total.positions += c.lines.positions;
    total.uvs += c.lines.uvs;
    total.normals += c.lines.normals;
    triangles += c.triangles;
    corners += c.corners;
    cornersWithUv += c.cornersWithUv;
    cornersWithNormal += c.cornersWithNormal;
    layout.uvsFollowPositions &= c.uvsFollowPositions;
    layout.normalsFollowPositions &= c.normalsFollowPositions;
  }
  if (triangles == 0) return std::nullopt;  // tinyobjloader's reader reports it
  // Attributes every corner names, as the tinyobjloader reader keeps them (obj_loader.cpp).
  layout.hasUvs = total.uvs > 0 && cornersWithUv == corners;
  layout.hasNormals = total.normals > 0 && cornersWithNormal == corners;
  layout.positions = static_cast<size_t>(total.positions);
  layout.uvs = static_cast<size_t>(total.uvs);
  layout.normals = static_cast<size_t>(total.normals);

  TriangleMesh mesh;
  mesh.attributesPerVertex = layout.perVertex();
  mesh.positions.resize(layout.positions);
  std::vector<Vec2> uvList;
  std::vector<Vec3> normalList;
  (mesh.attributesPerVertex && layout.hasUvs ? mesh.uvs : uvList).resize(layout.uvs);
  (mesh.attributesPerVertex && layout.hasNormals ? mesh.normals : normalList)
      .resize(layout.normals);
  const VertexLists lists{mesh.positions.data(), uvList.empty() ? mesh.uvs.data() : uvList.data(),
                          normalList.empty() ? mesh.normals.data() : normalList.data()};
  std::atomic<bool> numbersRead{true};
  forEachChunk(chunks, [&](Chunk& c) {
    if (!readVertices(c, lists)) numbersRead = false;
  });
  if (!numbersRead) return std::nullopt;

  // Materials in file order: each chunk starts with the material the one before ended with.
  BesideObjMaterialReader reader(dir);
  MtlState mtl;
  std::string err;
  int material = -1;
  for (Chunk& c : chunks) {
    c.material = material;
    for (const Statement& s : c.statements) {
      if (s.kind == LineKind::MtlLib) {
        readMtllibStatement(s.text, reader, mtl, err);
      } else {
        auto found = mtl.byName.find(s.text);
        material = found == mtl.byName.end() ? -1 : found->second;
      }
      c.statementMaterials.push_back(material);
    }
  }
  if (!err.empty()) throw InputError(where, "invalid OBJ: " + err);
  for (const tinyobj::material_t& m : mtl.materials) mesh.materials.push_back(toObjMaterial(m));

  mesh.indices.resize(3 * triangles);
  // Slots only when a triangle has a material, as the tinyobjloader reader keeps them.
  bool anyMaterial = false;
  for (const Chunk& c : chunks)
    for (int m : c.statementMaterials) anyMaterial = anyMaterial || m >= 0;
  if (anyMaterial) mesh.materialSlots.resize(triangles);
  if (!mesh.attributesPerVertex) {
    if (layout.hasUvs) mesh.uvs.resize(3 * triangles);
    if (layout.hasNormals) mesh.normals.resize(3 * triangles);
  }
  forEachChunk(chunks, [&](Chunk& c) { readFaces(c, lists, mesh); });
  if (std::all_of(mesh.materialSlots.begin(), mesh.materialSlots.end(),
                  [](int slot) { return slot < 0; }))
    std::vector<int>().swap(mesh.materialSlots);  // a usemtl after the last face
  return mesh;
}

}  // namespace pf
