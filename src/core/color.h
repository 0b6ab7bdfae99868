// RGBA color in the working (rendering) space.
#pragma once

#include <cmath>

namespace pf {

struct Color {
  float r = 0.f, g = 0.f, b = 0.f, a = 0.f;

  constexpr Color() = default;
  constexpr Color(float r_, float g_, float b_, float a_ = 1.f) : r(r_), g(g_), b(b_), a(a_) {}
  static constexpr Color gray(float v, float a = 1.f) { return Color(v, v, v, a); }

  float& operator[](int i) { return (&r)[i]; }
  float operator[](int i) const { return (&r)[i]; }
  float average() const { return (r + g + b) / 3.f; }
  bool isBlack() const { return r == 0.f && g == 0.f && b == 0.f; }

  Color& operator+=(const Color& o) {
    r += o.r;
    g += o.g;
    b += o.b;
    a += o.a;
    return *this;
  }
  Color& operator*=(float s) {
    r *= s;
    g *= s;
    b *= s;
    a *= s;
    return *this;
  }
};

// Arithmetic acts on all four channels; callers set alpha explicitly where it matters.
inline Color operator+(Color a, const Color& b) {
  return a += b;
}
inline Color operator-(const Color& a, const Color& b) {
  return Color(a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a);
}
inline Color operator*(const Color& a, const Color& b) {
  return Color(a.r * b.r, a.g * b.g, a.b * b.b, a.a * b.a);
}
inline Color operator*(Color a, float s) {
  return a *= s;
}
inline Color operator*(float s, Color a) {
  return a *= s;
}
inline Color operator/(Color a, float s) {
  return a *= 1.f / s;
}

// RGB-only multiply that keeps the left alpha (light * surface color).
inline Color mulRgb(const Color& a, const Color& b) {
  return Color(a.r * b.r, a.g * b.g, a.b * b.b, a.a);
}

}  // namespace pf
