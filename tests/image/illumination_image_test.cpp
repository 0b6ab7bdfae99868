// Real renders of a plane under known lights, checked pixel by pixel against
// the illumination models and light types written out independently here (in
// double precision). Every render uses one camera sample per pixel; the test
// recomputes that sample's jittered camera ray (Rendered::cameraRay) and
// intersects it with the plane y = 0 itself, so the expected value is the one
// at the exact shading position.
//
// Tolerances: kFloat = 1e-5 relative is float rounding of the renderer's
// single-precision evaluation (positions, normalizations, exp/pow); Monte
// Carlo checks of area lights use the standard deviation bound of a mean of n
// samples of a [0, 1] quantity, 0.5 / sqrt(n).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "image/render_helpers.h"

namespace pf {
namespace {

using imagetest::nearRel;
using imagetest::Rendered;
using json = nlohmann::json;

constexpr double kFloat = 1e-5;  // relative: single-precision rounding
constexpr double kAbs = 1e-7;    // absolute floor for values near zero
constexpr double kPiD = 3.14159265358979323846;

// --- double-precision geometry, independent of the renderer's Vec3 --------------

struct D3 {
  double x = 0, y = 0, z = 0;
};
D3 operator+(D3 a, D3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
D3 operator-(D3 a, D3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
D3 operator*(D3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
double dot(D3 a, D3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double len(D3 a) {
  return std::sqrt(dot(a, a));
}
D3 unit(D3 a) {
  return a * (1.0 / len(a));
}
D3 d3(const Vec3& v) {
  return {v.x, v.y, v.z};
}

const D3 kUp{0, 1, 0};  // the plane's normal

// Where pixel (x, y)'s single camera sample met the plane y = 0, and the
// direction toward the viewer there.
struct Shade {
  D3 P, V;
};
Shade shadingPoint(const Rendered& r, int x, int y) {
  const CameraRay ray = r.cameraRay(x, y);
  const D3 o = d3(ray.origin), d = d3(ray.direction);
  const double t = -o.y / d.y;
  return {o + d * t, d * -1.0};
}

// --- scenes -------------------------------------------------------------------

json orthoTopCamera(double height, D3 center = {0, 0, 0}) {
  // Looking straight down; image x = world +x, image rows go toward +z.
  return {{"projection", "orthographic"},
          {"eye", {center.x, 5.0, center.z}},
          {"target", {center.x, 0.0, center.z}},
          {"up", {0, 0, -1}},
          {"ortho_height", height}};
}

json perspectiveCamera() {
  return {{"eye", {0, 3, 3}}, {"target", {0, 0, 0}}, {"fov", 60}};
}

// A large quad (y = 0, facing +Y) with shader node `surface` under `lights`.
json planeScene(json surface, json lights, json camera, int w = 32, int h = 32) {
  surface["name"] = "surface";
  return {{"options", {{"width", w}, {"height", h}, {"samples", 1}}},
          {"camera", camera},
          {"lights", lights},
          {"shaders", json::array({surface})},
          {"materials", {{{"name", "m"}, {"surface", "surface"}}}},
          {"objects", {{{"name", "plane"}, {"type", "quad"}, {"size", {8, 8}}}}},
          {"instances", {{{"name", "plane"}, {"object", "plane"}, {"material", "m"}}}},
          {"outputs", {{"passes", {"beauty", "lighting", "data"}}}}};
}

json pointLight(D3 p, json color = {1, 1, 1}, double intensity = 1.0) {
  return {{"name", "key"},
          {"type", "point"},
          {"position", {p.x, p.y, p.z}},
          {"color", color},
          {"intensity", intensity}};
}

json lambert(json diffuse = {1, 1, 1}) {
  return {{"type", "mib_illum_lambert"}, {"params", {{"diffuse", diffuse}, {"mode", 4}}}};
}

// Calls f(x, y, shading point) for every pixel whose sample lands on the
// 8 x 8 plane (clear of its edges; the perspective view sees past it).
void forEachPixel(const Rendered& r, const std::function<void(int, int, const Shade&)>& f) {
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x) {
      const Shade s = shadingPoint(r, x, y);
      if (s.V.y > 0 && std::abs(s.P.x) < 3.9 && std::abs(s.P.z) < 3.9) f(x, y, s);
    }
}

// Checks a pass's RGB at (x, y) against `expected` (relative kFloat).
void expectPass(const Rendered& r, const std::string& pass, int x, int y, D3 expected,
                double rel = kFloat, double abs = kAbs) {
  const Color c = r.rgb(pass, x, y);
  EXPECT_TRUE(nearRel(c.r, expected.x, rel, abs)) << pass << ".R at " << x << "," << y;
  EXPECT_TRUE(nearRel(c.g, expected.y, rel, abs)) << pass << ".G at " << x << "," << y;
  EXPECT_TRUE(nearRel(c.b, expected.z, rel, abs)) << pass << ".B at " << x << "," << y;
}

// Lobes of the form exp(-k tan^2(theta_h)) inherit the float rounding of
// 1 - cos^2 (a few float epsilons, 2^-24) multiplied by k: shiny^2 for Ward,
// 1 / m^2 for Beckmann.
double lobeTolerance(double k) {
  return kFloat + k * 8 * std::ldexp(1.0, -24);
}

D3 mul(D3 a, D3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// --- the renders are where the test thinks they are -----------------------------

TEST(IlluminationImage, DataPassesPutTheOrthographicPlaneWhereTheTestExpectsIt) {
  auto r = imagetest::render(
      planeScene(lambert(), json::array({pointLight({0, 2, 0})}), orthoTopCamera(4.0)));
  for (int y = 0; y < r->height(); ++y)
    for (int x = 0; x < r->width(); ++x) {
      // Pixel centers of a 4x4 view of 32x32 pixels centred on the origin.
      const double wx = -2.0 + (x + 0.5) * 4.0 / 32, wz = -2.0 + (y + 0.5) * 4.0 / 32;
      EXPECT_TRUE(nearRel(r->at("P", x, y, 0), wx, 0, 1e-6)) << x << "," << y;
      EXPECT_NEAR(r->at("P", x, y, 1), 0.f, 1e-6f);
      EXPECT_TRUE(nearRel(r->at("P", x, y, 2), wz, 0, 1e-6)) << x << "," << y;
      EXPECT_EQ(r->at("N", x, y, 1), 1.f);
      // The jittered sample stays inside its pixel.
      const Shade s = shadingPoint(*r, x, y);
      EXPECT_LE(std::abs(s.P.x - wx), 0.5 * 4.0 / 32 + 1e-6);
      EXPECT_LE(std::abs(s.P.z - wz), 0.5 * 4.0 / 32 + 1e-6);
    }
}

// --- lambert ------------------------------------------------------------------

TEST(IlluminationImage, LambertUnderAPointLightWithInverseSquareFalloff) {
  const D3 light{0.3, 1.5, -0.2}, lightColor{2, 1, 0.5}, kd{0.8, 0.6, 0.4};
  const double intensity = 1.5;
  json l = pointLight(light, {2, 1, 0.5}, intensity);
  l["falloff"] = "inverse_square";
  json shader = {{"type", "mib_illum_lambert"},
                 {"params",
                  {{"ambience", {0.5, 0.5, 0.5}},
                   {"ambient", {0.2, 0.4, 0.6}},
                   {"diffuse", {0.8, 0.6, 0.4}},
                   {"mode", 4}}}};
  auto r = imagetest::render(planeScene(shader, json::array({l}), orthoTopCamera(4.0)));
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    const D3 toLight = light - s.P;
    const double d = len(toLight), cosine = dot(kUp, toLight) / d;
    const D3 diffuse = mul(kd, lightColor) * (intensity * cosine / (d * d));
    expectPass(*r, "diffuse", x, y, diffuse);
    expectPass(*r, "ambient", x, y, {0.1, 0.2, 0.3});
    expectPass(*r, "specular", x, y, {0, 0, 0});
    expectPass(*r, "beauty", x, y, diffuse + D3{0.1, 0.2, 0.3});
  });
}

// --- phong ------------------------------------------------------------------------

TEST(IlluminationImage, PhongPeaksAtTheMirrorPointAndFallsOffAsCosinePower) {
  const D3 light{0, 2, -1.5}, ks{0.5, 1, 2};
  const double exponent = 20;
  json shader = {{"type", "mib_illum_phong"},
                 {"params",
                  {{"diffuse", {0.3, 0.3, 0.3}},
                   {"specular", {0.5, 1, 2}},
                   {"exponent", exponent},
                   {"mode", 4}}}};
  auto r = imagetest::render(
      planeScene(shader, json::array({pointLight(light)}), perspectiveCamera(), 48, 48));
  double peak = 0;
  D3 peakAt;
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    const D3 L = unit(light - s.P);
    const D3 R = {-s.V.x, s.V.y, -s.V.z};  // the view ray mirrored about +Y
    const double c = std::max(0.0, dot(R, L));
    expectPass(*r, "specular", x, y, ks * std::pow(c, exponent));
    expectPass(*r, "diffuse", x, y, D3{0.3, 0.3, 0.3} * dot(kUp, L));
    if (r->at("specular", x, y, 1) > peak) {
      peak = r->at("specular", x, y, 1);
      peakAt = s.P;
    }
  });
  // The mirror point of the eye (0,3,3) and the light (0,2,-1.5) is (0,0,0.3):
  // the brightest pixel is next to it and almost reaches the specular color.
  EXPECT_NEAR(peakAt.x, 0.0, 0.1);
  EXPECT_NEAR(peakAt.z, 0.3, 0.1);
  EXPECT_GT(peak, 0.97);
}

// --- ward -----------------------------------------------------------------------

// Ward's lobe with alpha = 1 / shiny along the unit tangents u, v.
double wardLobe(D3 N, D3 V, D3 L, D3 u, D3 v, double shinyU, double shinyV) {
  const double nl = dot(N, L), nv = dot(N, V);
  if (nl <= 0 || nv <= 0) return 0;
  const D3 H = unit(V + L);
  const double thetaH = std::acos(std::min(1.0, dot(N, H)));
  const double phiH = std::atan2(dot(H, v), dot(H, u));
  const double au = 1 / shinyU, av = 1 / shinyV;
  const double t = std::tan(thetaH);
  const double e = t * t * (std::pow(std::cos(phiH) / au, 2) + std::pow(std::sin(phiH) / av, 2));
  return nl * std::exp(-e) / (4 * kPiD * au * av * std::sqrt(nl * nv));
}

struct WardCase {
  json shader;
  json transform;  // of the plane
  D3 u, v;         // the world-space frame the test expects
  double shinyU, shinyV;
};

// Renders the case, checks the specular pass against wardLobe at every pixel
// and returns the half-maximum widths of the highlight (horizontal, vertical).
std::pair<int, int> checkWard(const WardCase& c) {
  const D3 light{0, 2, -1.5}, kg{0.2, 0.5, 1};
  json scene = planeScene(c.shader, json::array({pointLight(light)}), perspectiveCamera(), 64, 64);
  if (!c.transform.is_null()) scene["instances"][0]["transform"] = c.transform;
  auto r = imagetest::render(scene);
  int px = 0, py = 0;
  double peak = 0;
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    const D3 L = unit(light - s.P);
    expectPass(*r, "specular", x, y, kg * wardLobe(kUp, s.V, L, c.u, c.v, c.shinyU, c.shinyV),
               lobeTolerance(std::pow(std::max(c.shinyU, c.shinyV), 2)));
    if (r->at("specular", x, y, 2) > peak) {
      peak = r->at("specular", x, y, 2);
      px = x;
      py = y;
    }
  });
  int wx = 0, wy = 0;
  for (int x = 0; x < r->width(); ++x) wx += r->at("specular", x, py, 2) > 0.5 * peak;
  for (int y = 0; y < r->height(); ++y) wy += r->at("specular", px, y, 2) > 0.5 * peak;
  return {wx, wy};
}

json wardShader(double shinyU, double shinyV, json u = nullptr, json v = nullptr) {
  json p = {{"diffuse", {0.3, 0.3, 0.3}},
            {"glossy", {0.2, 0.5, 1}},
            {"shiny_u", shinyU},
            {"shiny_v", shinyV},
            {"mode", 4}};
  if (!u.is_null()) p["u"] = u;
  if (!v.is_null()) p["v"] = v;
  return {{"type", "mib_illum_ward"}, {"params", p}};
}

TEST(IlluminationImage, WardIsotropicMatchesTheFormula) {
  auto [wx, wy] = checkWard({wardShader(8, 8), nullptr, {1, 0, 0}, {0, 0, 1}, 8, 8});
  EXPECT_GT(wx, 2);  // a highlight several pixels wide, so the check saw the lobe
  EXPECT_GT(wy, 2);
}

TEST(IlluminationImage, WardAnisotropicHighlightIsNarrowAlongTheShinierAxis) {
  // shiny_u = 16 along world x: narrow horizontally, wide in depth.
  auto [ax, ay] =
      checkWard({wardShader(16, 4, {1, 0, 0}, {0, 0, 1}), nullptr, {1, 0, 0}, {0, 0, 1}, 16, 4});
  // The same lobe turned by 90 degrees: wide horizontally.
  auto [bx, by] =
      checkWard({wardShader(16, 4, {0, 0, 1}, {1, 0, 0}), nullptr, {0, 0, 1}, {1, 0, 0}, 16, 4});
  EXPECT_LT(ax * 2, bx) << "horizontal widths " << ax << " vs " << bx;
  EXPECT_GT(ay, by * 2) << "vertical widths " << ay << " vs " << by;
}

TEST(IlluminationImage, WardDerivBrushesAlongTheSurfaceDerivative) {
  json shader = wardShader(16, 4);
  shader["type"] = "mib_illum_ward_deriv";
  // The quad's dP/du is object +X; turned 90 degrees about Y it is world -Z.
  auto [ax, ay] = checkWard({shader, nullptr, {1, 0, 0}, {0, 0, 1}, 16, 4});
  auto [bx, by] = checkWard({shader, {{"rotate", {0, 90, 0}}}, {0, 0, -1}, {1, 0, 0}, 16, 4});
  EXPECT_LT(ax * 2, bx);
  EXPECT_GT(ay, by * 2);
}

// --- cooktorr / blinn ----------------------------------------------------------------

// Unpolarized reflectance of a dielectric of index n for the cosine c of the
// incidence angle (from the s- and p-amplitudes).
double fresnel(double c, double n) {
  if (n <= 1) return 0;
  const double sinT = std::sqrt(std::max(0.0, 1 - c * c)) / n;
  const double cosT = std::sqrt(1 - sinT * sinT);
  const double rs = (c - n * cosT) / (c + n * cosT);
  const double rp = (n * c - cosT) / (n * c + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// D * G / (pi dot(N,V) dot(N,L)) with Beckmann D (slope m) and Cook-Torrance G.
double microfacet(D3 N, D3 V, D3 L, double m, double& vh) {
  const double nl = dot(N, L), nv = dot(N, V);
  const D3 H = unit(V + L);
  const double nh = dot(N, H);
  vh = dot(V, H);
  if (nl <= 0 || nv <= 0 || nh <= 0) return 0;
  const double theta = std::acos(std::min(1.0, nh));
  const double D = std::exp(-std::pow(std::tan(theta) / m, 2)) / (m * m * std::pow(nh, 4));
  const double G = std::min({1.0, 2 * nh * nv / vh, 2 * nh * nl / vh});
  return D * G / (kPiD * nv * nl);
}

json cookTorr(json ior, double roughness = 0.3) {
  return {{"type", "mib_illum_cooktorr"},
          {"params",
           {{"diffuse", {0.2, 0.2, 0.2}},
            {"specular", {1, 1, 1}},
            {"roughness", roughness},
            {"ior", ior},
            {"mode", 4}}}};
}

const D3 kMicrofacetLight{0, 2, -1.5};

// Renders a microfacet shader; checks every pixel's specular against
// ks * F(ior per channel) * microfacet, and returns the rendering.
std::unique_ptr<Rendered> checkMicrofacet(const json& shader, D3 ks, D3 ior, double m) {
  auto r = imagetest::render(
      planeScene(shader, json::array({pointLight(kMicrofacetLight)}), perspectiveCamera(), 48, 48));
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    const D3 L = unit(kMicrofacetLight - s.P);
    double vh;
    const double k = microfacet(kUp, s.V, L, m, vh);
    const D3 F{fresnel(vh, ior.x), fresnel(vh, ior.y), fresnel(vh, ior.z)};
    expectPass(*r, "specular", x, y, mul(ks, F) * k, lobeTolerance(1 / (m * m)));
  });
  return r;
}

// The blue/red ratio of the specular pass over pixels with a visible highlight.
std::pair<double, double> blueOverRedRange(const Rendered& r) {
  double lo = 1e30, hi = 0;
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x) {
      const Color c = r.rgb("specular", x, y);
      if (c.r < 1e-3f) continue;
      lo = std::min(lo, double(c.b / c.r));
      hi = std::max(hi, double(c.b / c.r));
    }
  return {lo, hi};
}

TEST(IlluminationImage, CookTorranceShiftsColorWithAngleBlinnDoesNot) {
  auto ct = checkMicrofacet(cookTorr({1.3, 1.8, 3.0}), {1, 1, 1}, {1.3, 1.8, 3.0}, 0.3);
  auto [ctLo, ctHi] = blueOverRedRange(*ct);
  // Fresnel of n = 3 rises less with angle than that of n = 1.3, so blue/red
  // falls toward grazing half-angles: by a quarter across this highlight.
  EXPECT_GT(ctHi / ctLo, 1.2) << ctLo << " .. " << ctHi;

  json blinn = {{"type", "mib_illum_blinn"},
                {"params",
                 {{"diffuse", {0.2, 0.2, 0.2}},
                  {"specular", {0.5, 0.7, 0.9}},
                  {"roughness", 0.3},
                  {"ior", 1.8},
                  {"mode", 4}}}};
  auto bl = checkMicrofacet(blinn, {0.5, 0.7, 0.9}, {1.8, 1.8, 1.8}, 0.3);
  auto [blLo, blHi] = blueOverRedRange(*bl);
  EXPECT_TRUE(nearRel(blLo, 0.9 / 0.5, kFloat, 0));
  EXPECT_TRUE(nearRel(blHi, 0.9 / 0.5, kFloat, 0));
}

TEST(IlluminationImage, IorBelowOneIsClampedToOne) {
  // Components below 1 act as 1, which reflects nothing: same as an ior of 1.
  auto low = checkMicrofacet(cookTorr({0.5, 1.0, 1.5}), {1, 1, 1}, {1, 1, 1.5}, 0.3);
  auto one = imagetest::render(planeScene(cookTorr({1.0, 1.0, 1.5}),
                                          json::array({pointLight(kMicrofacetLight)}),
                                          perspectiveCamera(), 48, 48));
  EXPECT_EQ(low->layer("specular").pixels, one->layer("specular").pixels);
  float blue = 0, redGreen = 0;
  for (int y = 0; y < low->height(); ++y)
    for (int x = 0; x < low->width(); ++x) {
      redGreen = std::max({redGreen, low->at("specular", x, y, 0), low->at("specular", x, y, 1)});
      blue = std::max(blue, low->at("specular", x, y, 2));
    }
  EXPECT_EQ(redGreen, 0.f);
  EXPECT_GT(blue, 0.01f);

  json blinn = {{"type", "mib_illum_blinn"},
                {"params",
                 {{"diffuse", {0.2, 0.2, 0.2}},
                  {"specular", {1, 1, 1}},
                  {"roughness", 0.3},
                  {"ior", 0.7},
                  {"mode", 4}}}};
  auto bl = imagetest::render(
      planeScene(blinn, json::array({pointLight(kMicrofacetLight)}), perspectiveCamera(), 16, 16));
  const auto& spec = bl->layer("specular").pixels;
  EXPECT_TRUE(std::all_of(spec.begin(), spec.end(), [](float v) { return v == 0.f; }));
  EXPECT_GT(bl->at("diffuse", 8, 8, 0), 0.f);
}

// --- light types -------------------------------------------------------------------

// The spot weight the docs define: 1 inside the inner cone, a smoothstep of the
// angle across the penumbra, 0 outside the cone.
double spotWeight(double angleDeg, double coneDeg, double penumbraDeg) {
  const double half = coneDeg / 2, inner = half - penumbraDeg;
  if (angleDeg > half) return 0;
  if (angleDeg <= inner) return 1;
  const double t = (half - angleDeg) / penumbraDeg;
  return t * t * (3 - 2 * t);
}

void checkSpot(double cone, double penumbra) {
  const D3 pos{0, 2, 0};
  json spot = {{"name", "spot"}, {"type", "spot"},       {"position", {0, 2, 0}},
               {"cone", cone},   {"penumbra", penumbra}, {"direction", {0, -1, 0}}};
  auto r =
      imagetest::render(planeScene(lambert(), json::array({spot}), orthoTopCamera(4.0), 48, 48));
  int inner = 0, edge = 0, outside = 0;
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    const D3 L = unit(pos - s.P);
    const double angle = std::acos(dot(L, kUp)) * 180 / kPiD;  // from the spot's axis
    // A hard edge is ambiguous within float rounding of the angle.
    if (penumbra == 0 && std::abs(angle - cone / 2) < 1e-4) return;
    const double w = spotWeight(angle, cone, penumbra);
    // Across the penumbra the weight changes by up to 1.5 / penumbra per
    // radian; the renderer's float angle is good to about 1e-6 radians.
    const double abs = penumbra > 0 ? 1.5 / (penumbra * kPiD / 180) * 1e-6 : kAbs;
    expectPass(*r, "diffuse", x, y, D3{1, 1, 1} * (w * dot(kUp, L)), kFloat, abs);
    (w == 1 ? inner : w == 0 ? outside : edge)++;
  });
  EXPECT_GT(inner, 50);
  EXPECT_GT(outside, 50);
  if (penumbra > 0) {
    EXPECT_GT(edge, 50);
  }
}

TEST(IlluminationImage, SpotConeEdgeAndPenumbra) {
  checkSpot(60, 10);  // inner cone 20 degrees, edge at 30 degrees from the axis
  checkSpot(60, 0);   // hard edge
}

// Slab test of the ray o + t d (t > 0) against an axis-aligned box; returns the
// overlap length of the ray with the box (negative: it misses by that much).
double boxOverlap(D3 o, D3 d, D3 lo, D3 hi) {
  double t0 = 0, t1 = 1e30;
  const double os[3] = {o.x, o.y, o.z}, ds[3] = {d.x, d.y, d.z};
  const double ls[3] = {lo.x, lo.y, lo.z}, hs[3] = {hi.x, hi.y, hi.z};
  for (int a = 0; a < 3; ++a) {
    double ta = (ls[a] - os[a]) / ds[a], tb = (hs[a] - os[a]) / ds[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 - t0;
}

TEST(IlluminationImage, DirectionalLightIsParallelWithAShadowAlongItsDirection) {
  const D3 dir = unit({1, -2, 0.5}), toLight = dir * -1.0;
  const D3 boxLo{-0.25, 0.75, -0.25}, boxHi{0.25, 1.25, 0.25};
  json light = {
      {"name", "sun"}, {"type", "directional"}, {"direction", {1, -2, 0.5}}, {"intensity", 2}};
  json scene =
      planeScene(lambert({0.5, 0.5, 0.5}), json::array({light}), orthoTopCamera(4.0), 48, 48);
  scene["objects"].push_back({{"name", "block"}, {"type", "box"}, {"box_size", {0.5, 0.5, 0.5}}});
  scene["instances"].push_back({{"name", "block"},
                                {"object", "block"},
                                {"material", "m"},
                                {"transform", {{"translate", {0, 1, 0}}}}});
  auto r = imagetest::render(scene);
  const double lit = 0.5 * 2 * dot(kUp, toLight);  // the same at every distance
  int shadowed = 0, open = 0;
  forEachPixel(*r, [&](int x, int y, const Shade& s) {
    // Skip the box's top, which the camera sees instead of the plane.
    if (std::abs(s.P.x) < 0.25 + 1e-4 && std::abs(s.P.z) < 0.25 + 1e-4) return;
    const double overlap = boxOverlap(s.P, toLight, boxLo, boxHi);
    if (std::abs(overlap) < 1e-4) return;  // grazes an edge of the box
    const double expected = overlap > 0 ? 0 : lit;
    expectPass(*r, "diffuse", x, y, D3{1, 1, 1} * expected);
    (overlap > 0 ? shadowed : open)++;
  });
  EXPECT_GT(shadowed, 20);
  EXPECT_GT(open, 1000);
}

// A rect light (1 x 1, facing down at height 2, centred at x = -1) beside a wall
// 0.5 high in the plane x = 0: ground points at 1/6 < x < 1/2 see part of it.
// Seen from (x, 0, z), the light point (lx, 2, lz) is hidden iff lx < -3x.
struct Penumbra {
  static constexpr double kH = 2, kWall = 0.5, kLo = 1.0 / 6, kHi = 0.5;

  static json scene(int samples, bool shadows) {
    json light = {{"name", "panel"},         {"type", "rect"},      {"position", {-1, 2, 0}},
                  {"direction", {0, -1, 0}}, {"u_axis", {1, 0, 0}}, {"v_axis", {0, 0, 1}},
                  {"samples", samples}};
    json s =
        planeScene(lambert(), json::array({light}), orthoTopCamera(0.125, {0.25, 0, 0}), 64, 8);
    s["options"]["shadows"] = shadows;
    // A quad in the plane x = 0 (seen edge-on by the camera), 0.5 above the ground.
    s["objects"].push_back({{"name", "wall"}, {"type", "quad"}, {"size", {1, 10}}});
    s["instances"].push_back({{"name", "wall"},
                              {"object", "wall"},
                              {"material", "m"},
                              {"transform", {{"rotate", {0, 0, 90}}}}});
    return s;
  }

  // Midpoint quadrature over the light of the weight each sample carries
  // (emitter cosine times dot(N, L)): its mean, which the unshadowed diffuse
  // estimates, and the share of it that is visible from P.
  struct Quadrature {
    double mean, visibleShare;
  };
  static Quadrature integrate(D3 P) {
    const int nx = 400, nz = 100;
    double all = 0, visible = 0;
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) {
        const D3 q{-1.5 + (i + 0.5) / nx, kH, -0.5 + (k + 0.5) / nz};
        const D3 d = q - P;
        const double w = kH * kH / dot(d, d);  // cos at the light * cos at the plane
        all += w;
        if (P.x <= 0 || q.x >= -P.x * (kH / kWall - 1)) visible += w;
      }
    return {all / (nx * nz), visible / all};
  }
};

TEST(IlluminationImage, AreaLightPenumbraConvergesWithSamples) {
  const double pixel = 1.0 / 64;
  double previousRms = 1;
  double previousWidth = -1;
  for (int n : {1, 4, 16, 64, 256}) {
    auto lit = imagetest::render(Penumbra::scene(n, true));
    auto open = imagetest::render(Penumbra::scene(n, false));
    double sum2 = 0, partialPixels = 0;
    int penumbraPixels = 0;
    forEachPixel(*lit, [&](int x, int y, const Shade& s) {
      const float full = open->at("diffuse", x, y, 0);
      const Penumbra::Quadrature q = Penumbra::integrate(s.P);
      // Unshadowed: the mean of n sample weights in [0, 1] (diffuse 1, intensity 1).
      EXPECT_TRUE(nearRel(full, q.mean, 0, 0.5 / std::sqrt(n))) << x << "," << y;
      ASSERT_GT(full, 0.f);
      // The same light samples with and without shadow rays: the ratio is the
      // estimate of the visible share.
      const double ratio = lit->at("diffuse", x, y, 0) / full;
      const bool inside = s.P.x > Penumbra::kLo - 1e-4 && s.P.x < Penumbra::kHi + 1e-4;
      if (s.P.x > 1e-4 && s.P.x < Penumbra::kLo - 1e-4) {
        EXPECT_EQ(ratio, 0.0) << "umbra at x = " << s.P.x;
      } else if (!inside && std::abs(s.P.x) > 1e-4) {
        EXPECT_EQ(ratio, 1.0) << "fully lit at x = " << s.P.x;
      } else if (inside) {
        const double e = ratio - q.visibleShare;
        sum2 += e * e;
        ++penumbraPixels;
      }
      if (ratio > 0 && ratio < 1) {
        EXPECT_TRUE(inside) << "partly shadowed outside the penumbra at x = " << s.P.x;
        ++partialPixels;
      }
    });
    ASSERT_GT(penumbraPixels, 100);
    const double rms = std::sqrt(sum2 / penumbraPixels);
    const double width = partialPixels / lit->height() * pixel;
    // Monte Carlo bound for a mean of n samples of a [0, 1] quantity.
    EXPECT_LE(rms, 0.5 / std::sqrt(n)) << n << " samples";
    EXPECT_LT(rms, previousRms) << n << " samples";
    EXPECT_GE(width, previousWidth) << n << " samples";
    EXPECT_LE(width, Penumbra::kHi - Penumbra::kLo + 2 * pixel) << n << " samples";
    if (n == 1) {
      EXPECT_EQ(width, 0.0);  // one sample is either seen or not
    }
    if (n == 256) {
      EXPECT_GT(width, 0.85 * (Penumbra::kHi - Penumbra::kLo));
    }
    previousRms = rms;
    previousWidth = width;
    std::printf("  %3d samples: penumbra RMS error %.4f, width %.3f (geometric %.3f)\n", n, rms,
                width, Penumbra::kHi - Penumbra::kLo);
  }
}

// --- light lists -----------------------------------------------------------------

struct ListCase {
  int mode;
  std::vector<std::string> lights;    // the shader's `lights`
  std::vector<std::string> instance;  // the instance's list (empty: none, all lights)
  bool a, b;                          // which lights must illuminate
};

TEST(IlluminationImage, LightListModesOnATwoLightScene) {
  const D3 posA{-1, 2, 0}, posB{1, 1.5, 0.5}, colA{1, 0.5, 0.25}, colB{0.2, 0.4, 1};
  const std::vector<ListCase> cases = {
      {0, {"A"}, {}, true, false},     {0, {"A"}, {"B"}, true, false},
      {0, {}, {}, false, false},       {1, {"A"}, {}, true, false},
      {1, {"A"}, {"B"}, false, false}, {1, {"A", "B"}, {"B"}, false, true},
      {2, {"A"}, {}, false, true},     {2, {"A"}, {"B"}, false, true},
      {2, {"B"}, {"B"}, false, false}, {4, {"A"}, {}, true, true},
      {4, {"A"}, {"B"}, false, true},
  };
  for (const ListCase& c : cases) {
    SCOPED_TRACE(::testing::Message() << "mode " << c.mode << ", " << c.lights.size()
                                      << " lights, instance list of " << c.instance.size());
    json lights = json::array({pointLight(posA, {1, 0.5, 0.25}), pointLight(posB, {0.2, 0.4, 1})});
    lights[0]["name"] = "A";
    lights[0]["group"] = "a";
    lights[1]["name"] = "B";
    lights[1]["group"] = "b";
    json shader = {
        {"type", "mib_illum_lambert"},
        {"params", {{"diffuse", {0.5, 0.5, 0.5}}, {"mode", c.mode}, {"lights", c.lights}}}};
    json scene = planeScene(shader, lights, orthoTopCamera(4.0), 16, 16);
    if (!c.instance.empty()) scene["instances"][0]["lights"] = c.instance;
    scene["outputs"]["passes"] = {"beauty", "lighting", "light_groups"};
    auto r = imagetest::render(scene);
    forEachPixel(*r, [&](int x, int y, const Shade& s) {
      auto lambertOf = [&](D3 pos, D3 col) { return col * (0.5 * dot(kUp, unit(pos - s.P))); };
      const D3 a = c.a ? lambertOf(posA, colA) : D3{}, b = c.b ? lambertOf(posB, colB) : D3{};
      expectPass(*r, "diffuse_a", x, y, a);
      expectPass(*r, "diffuse_b", x, y, b);
      expectPass(*r, "diffuse", x, y, a + b);
    });
  }
}

TEST(IlluminationImage, UnknownLightListModeIsALoadErrorNamingTheNode) {
  json shader = {{"type", "mib_illum_lambert"}, {"params", {{"mode", 3}}}};
  try {
    imagetest::render(
        planeScene(shader, json::array({pointLight({0, 2, 0})}), orthoTopCamera(4.0)));
    FAIL() << "mode 3 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("surface"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mode 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pf
