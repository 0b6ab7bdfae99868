// The OBJ syntax the fast reader knows (obj_fast_reader.h), one line at a time: what a line
// is, its numbers read with tinyobjloader's arithmetic, and a face's corners.
#pragma once

#include <cstdint>

namespace pf::obj {

// What a line states, told apart as tinyobjloader does and in its order. `Declined` is a
// statement the fast reader leaves to tinyobjloader (lines, points, tags, skin weights).
enum class LineKind { Ignored, Position, Uv, Normal, Face, UseMtl, MtlLib, Declined };

struct Line {
  LineKind kind = LineKind::Ignored;
  const char* rest = nullptr;  // the text after the keyword and its separator
};

Line classifyLine(const char* p, const char* eol);

// A line ends at '\n', '\r' or "\r\n", as tinyobjloader's getline has it.
inline const char* lineEnd(const char* p, const char* end) {
  while (p < end && *p != '\n' && *p != '\r') ++p;
  return p;
}

// `count` blank-separated numbers of the form [+-]digits[.digits][(e|E)[+-]digits] (further
// ones are ignored, as tinyobjloader ignores w and vertex colors), each the float that
// tinyobjloader computes for it. False for any other form or too few.
bool readNumbers(const char* p, const char* eol, int count, float* out);

// The largest corner count the fast reader takes: triangles and quads.
constexpr int kMaxCorners = 4;

// One corner's indices, 0-based (hasUv and hasNormal say which it names): positive ones as the file
// numbers its lines, negative ones counted back from the LinesAbove given (which may make them
// negative: a reference before the first line, or into an earlier chunk when the counts
// are a chunk's own).
struct Corner {
  int position = -1, uv = -1, normal = -1;
  bool hasUv = false, hasNormal = false;
  // Which indices were negative: each is checked against what it may reach on its own.
  bool relativePosition = false, relativeUv = false, relativeNormal = false;
  bool relative() const { return relativePosition || relativeUv || relativeNormal; }
};

struct LinesAbove {
  int64_t positions = 0, uvs = 0, normals = 0;
};

// The corners of a face line's text (`rest` of a Face line): v, v/t, v//n or v/t/n, each
// index of at most 9 digits and not 0. Returns the count (3 or 4), or 0 for anything else.
int readFace(const char* p, const char* eol, const LinesAbove& above, Corner* corners);

}  // namespace pf::obj
