// One OBJ line at a time, reproducing tinyobjloader's reading of the forms the fast reader
// takes. This file is built with -ffp-contract=off: a fused multiply-add would round
// differently from tinyobjloader's number arithmetic.
#include "scene/obj_fast_syntax.h"

#include <cmath>
#include <cstring>

namespace pf::obj {
namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isBlank(char c) {
  return c == ' ' || c == '\t';
}

const char* skipBlanks(const char* p, const char* eol) {
  while (p < eol && isBlank(*p)) ++p;
  return p;
}

bool startsWith(const char* p, const char* eol, const char* word) {
  const size_t n = std::strlen(word);
  return static_cast<size_t>(eol - p) >= n && std::memcmp(p, word, n) == 0;
}

// tinyobjloader's number arithmetic (tryParseDouble) for [+-]digits[.digits][(e|E)[+-]digits]
// filling [s, end) exactly: digits accumulated in a double, the decimals added as digit x
// 10^-k, an exponent applied as ldexp(m x 5^e, e). It is not correctly rounded; it is
// reproduced so that every coordinate is the float tinyobjloader would give.
bool readNumber(const char* s, const char* end, double& out) {
  static const double kTenths[] = {1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001};
  const char* c = s;
  const bool negative = c < end && *c == '-';
  if (c < end && (*c == '+' || *c == '-')) ++c;
  if (c == end || !isDigit(*c)) return false;
  double mantissa = 0.0;
  for (; c < end && isDigit(*c); ++c) {
    mantissa *= 10;
    mantissa += static_cast<int>(*c - '0');
  }
  if (c < end && *c == '.') {
    ++c;
    for (int read = 1; c < end && isDigit(*c); ++c, ++read)
      mantissa += static_cast<int>(*c - '0') * (read < 8 ? kTenths[read] : std::pow(10.0, -read));
  }
  int exponent = 0;
  if (c < end && (*c == 'e' || *c == 'E')) {
    ++c;
    const bool negativeExponent = c < end && *c == '-';
    if (c < end && (*c == '+' || *c == '-')) ++c;
    if (c == end || !isDigit(*c)) return false;
    for (; c < end && isDigit(*c); ++c) {
      exponent = exponent * 10 + (*c - '0');
      if (exponent > 9999) return false;  // far outside float; tinyobjloader decides
    }
    if (negativeExponent) exponent = -exponent;
  }
  if (c != end) return false;
  out = (negative ? -1 : 1) *
        (exponent ? std::ldexp(mantissa * std::pow(5.0, exponent), exponent) : mantissa);
  return true;
}

// An index of at most 9 digits, not 0: a positive one 1-based into the file's list
// (returned 0-based), a negative one counted back from `above` (and `relative` set).
bool readIndex(const char*& p, const char* eol, int64_t above, int& out, bool& relative) {
  const bool negative = p < eol && *p == '-';
  if (negative) ++p;
  int value = 0, digits = 0;
  for (; p < eol && isDigit(*p); ++p, ++digits) {
    if (digits == 9) return false;
    value = value * 10 + (*p - '0');
  }
  if (value == 0) return false;
  relative = negative;
  out = negative ? static_cast<int>(above - value) : value - 1;  // may be < 0: the caller checks
  return true;
}

bool readCorner(const char*& p, const char* eol, const LinesAbove& above, Corner& c) {
  c = Corner{};
  if (!readIndex(p, eol, above.positions, c.position, c.relativePosition)) return false;
  if (p < eol && *p == '/') {
    ++p;
    if (p < eol && *p == '/') {
      ++p;
      if (!readIndex(p, eol, above.normals, c.normal, c.relativeNormal)) return false;
      c.hasNormal = true;
    } else {
      if (!readIndex(p, eol, above.uvs, c.uv, c.relativeUv)) return false;
      c.hasUv = true;
      if (p < eol && *p == '/') {
        ++p;
        if (!readIndex(p, eol, above.normals, c.normal, c.relativeNormal)) return false;
        c.hasNormal = true;
      }
    }
  }
  return p == eol || isBlank(*p);
}

}  // namespace

Line classifyLine(const char* p, const char* eol) {
  p = skipBlanks(p, eol);
  if (p == eol || *p == '#') return {};
  auto at = [&](size_t k) { return p + k < eol ? p[k] : '\0'; };
  if (p[0] == 'v') {
    if (isBlank(at(1))) return {LineKind::Position, p + 2};
    if (at(1) == 'n' && isBlank(at(2))) return {LineKind::Normal, p + 3};
    if (at(1) == 't' && isBlank(at(2))) return {LineKind::Uv, p + 3};
    if (at(1) == 'w' && isBlank(at(2))) return {LineKind::Declined, p};
    return {};
  }
  if ((p[0] == 'l' || p[0] == 'p' || p[0] == 't') && isBlank(at(1))) return {LineKind::Declined, p};
  if (p[0] == 'f' && isBlank(at(1))) return {LineKind::Face, p + 2};
  if (startsWith(p, eol, "usemtl")) return {LineKind::UseMtl, p + 6};
  if (startsWith(p, eol, "mtllib") && isBlank(at(6))) return {LineKind::MtlLib, p + 7};
  return {};  // g, o, s and unknown statements change nothing that a mesh keeps
}

bool readNumbers(const char* p, const char* eol, int count, float* out) {
  for (int i = 0; i < count; ++i) {
    p = skipBlanks(p, eol);
    const char* end = p;
    while (end < eol && !isBlank(*end)) ++end;
    double value;
    if (!readNumber(p, end, value)) return false;
    out[i] = static_cast<float>(value);
    p = end;
  }
  return true;
}

int readFace(const char* p, const char* eol, const LinesAbove& above, Corner* corners) {
  int count = 0;
  for (p = skipBlanks(p, eol); p < eol; p = skipBlanks(p, eol)) {
    if (count == kMaxCorners || !readCorner(p, eol, above, corners[count])) return 0;
    ++count;
  }
  return count >= 3 ? count : 0;  // tinyobjloader drops a face of fewer with a warning
}

}  // namespace pf::obj
