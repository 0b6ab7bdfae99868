// The six illumination shaders at known geometry, light lists, light groups
// and terms, with fixed lights and a mock scene (no renderer).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "passes/terms.h"
#include "shaders/illumination.h"
#include "shaders/registry.h"
#include "shaders/testing/mock_scene.h"

namespace pf {
namespace {

using testing::Arg;
using testing::FixedLight;
using testing::makeInputs;
using testing::MockScene;

constexpr float kDeg = kPi / 180.f;

// A unit direction in the xz plane, `degrees` from +Z toward +X.
Vec3 tilted(float degrees) {
  return Vec3(std::sin(degrees * kDeg), 0.f, std::cos(degrees * kDeg));
}
// The same rotated about +Z by `azimuth` degrees.
Vec3 tilted(float degrees, float azimuth) {
  float s = std::sin(degrees * kDeg);
  return Vec3(s * std::cos(azimuth * kDeg), s * std::sin(azimuth * kDeg), std::cos(degrees * kDeg));
}

struct Fixture {
  MockScene scene;
  TermSink sink{2};
  ShadingContext ctx{scene, SampleKey::forPixel(3, 4), 0};
  std::unique_ptr<Shader> shader;

  Fixture() {
    ctx.hit = testing::facingHit();
    ctx.setTermSink(&sink);
  }
  void light(Vec3 toLight, Color c, int group = -1, int samples = 1, int lit = -1) {
    scene.addLight(std::make_unique<FixedLight>(toLight, c, group, samples, lit));
  }
  // Mode 4 (every light of the instance) unless the test picks a light list.
  void build(const ShaderType& type, std::map<std::string, Arg> args) {
    if (!args.count("mode")) args["mode"] = testing::integer(4);
    ShaderBuildContext build;
    build.lightCount = static_cast<int>(scene.lights().size());
    shader = type.create(makeInputs(type, args), build);
  }
  Color eval() {
    sink.clear();
    return shader->eval(ctx);
  }
  // Views the point from `view` (unit, toward the viewer).
  void viewFrom(Vec3 view) {
    ctx.hit.I = -normalize(view);
    ctx.hit.dotNd = dot(ctx.hit.I, ctx.hit.N);
  }
};

void expectColorNear(const Color& a, const Color& b, float tol) {
  EXPECT_NEAR(a.r, b.r, tol);
  EXPECT_NEAR(a.g, b.g, tol);
  EXPECT_NEAR(a.b, b.b, tol);
}

// --- tables -----------------------------------------------------------------

TEST(IlluminationTables, ParametersInDeclaredOrderWithZeroDefaults) {
  auto names = [](const ShaderType& t) {
    std::vector<std::string> n;
    for (const ParamDecl& d : t.params) n.push_back(d.name);
    return n;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names(builtinShader("mib_illum_lambert")),
            (V{"ambience", "ambient", "diffuse", "mode", "lights"}));
  EXPECT_EQ(names(builtinShader("mib_illum_phong")),
            (V{"ambience", "ambient", "diffuse", "specular", "exponent", "mode", "lights"}));
  EXPECT_EQ(names(builtinShader("mib_illum_ward")),
            (V{"ambience", "ambient", "diffuse", "glossy", "shiny_u", "shiny_v", "u", "v", "mode",
               "lights"}));
  EXPECT_EQ(
      names(builtinShader("mib_illum_ward_deriv")),
      (V{"ambience", "ambient", "diffuse", "glossy", "shiny_u", "shiny_v", "mode", "lights"}));
  EXPECT_EQ(
      names(builtinShader("mib_illum_cooktorr")),
      (V{"ambience", "ambient", "diffuse", "specular", "roughness", "ior", "mode", "lights"}));
  EXPECT_EQ(
      names(builtinShader("mib_illum_blinn")),
      (V{"ambience", "ambient", "diffuse", "specular", "roughness", "ior", "mode", "lights"}));
  EXPECT_EQ(builtinShader("mib_illum_cooktorr").findParam("ior")->type, ParamType::Color);
  EXPECT_EQ(builtinShader("mib_illum_blinn").findParam("ior")->type, ParamType::Scalar);
  for (const ShaderType* t :
       {&builtinShader("mib_illum_lambert"), &builtinShader("mib_illum_phong"),
        &builtinShader("mib_illum_ward"), &builtinShader("mib_illum_ward_deriv"),
        &builtinShader("mib_illum_cooktorr"), &builtinShader("mib_illum_blinn")}) {
    EXPECT_NE(builtinShaders().find(t->name), nullptr) << t->name;
    for (const ParamDecl& d : t->params) {
      EXPECT_FALSE(d.doc.empty()) << t->name << "." << d.name;
      EXPECT_EQ(d.defaultValue.type, d.type) << t->name << "." << d.name;
      EXPECT_TRUE(d.defaultValue.color.isBlack() && d.defaultValue.color.a == 0.f &&
                  d.defaultValue.scalar == 0.f && d.defaultValue.integer == 0 &&
                  d.defaultValue.vector == Vec3(0.f))
          << t->name << "." << d.name << " defaults to zero";
    }
  }
}

// --- lambert ------------------------------------------------------------------

TEST(MibIllumLambert, AmbientPlusDotNLTimesDiffuseTimesLight) {
  Fixture f;
  f.light(tilted(60.f), Color(2.f, 1.f, 0.5f));
  f.build(builtinShader("mib_illum_lambert"), {{"ambience", testing::color(0.5f, 0.5f, 0.5f)},
                                               {"ambient", testing::color(0.2f, 0.4f, 0.6f)},
                                               {"diffuse", testing::color(0.8f, 0.6f, 0.4f)}});
  Color c = f.eval();
  const float dotNL = 0.5f;  // cos 60
  Color ambient(0.1f, 0.2f, 0.3f), diffuse(dotNL * 0.8f * 2.f, dotNL * 0.6f, dotNL * 0.4f * 0.5f);
  expectColorNear(f.sink.get(Term::Ambient), ambient, 1e-6f);
  expectColorNear(f.sink.get(Term::Diffuse), diffuse, 1e-6f);
  EXPECT_TRUE(f.sink.get(Term::Specular).isBlack());
  expectColorNear(c, ambient + diffuse, 1e-6f);
  EXPECT_EQ(c.a, 1.f);
  // The result is exactly the float sum of the terms in beauty order.
  Color sum = f.sink.get(Term::Ambient) + f.sink.get(Term::Diffuse) + f.sink.get(Term::Specular);
  EXPECT_EQ(c.r, sum.r);
  EXPECT_EQ(c.g, sum.g);
  EXPECT_EQ(c.b, sum.b);
}

TEST(MibIllumLambert, LightBelowTheSurfaceAddsNothing) {
  Fixture f;
  f.light(tilted(100.f), Color(1.f, 1.f, 1.f));
  f.build(builtinShader("mib_illum_lambert"), {{"diffuse", testing::color(1.f, 1.f, 1.f)}});
  EXPECT_TRUE(f.eval().isBlack());
}

TEST(MibIllumLambert, SharedLinkedColorFeedsAmbientAndDiffuse) {
  Fixture f;
  f.light(Vec3(0.f, 0.f, 1.f), Color(1.f, 1.f, 1.f));
  testing::ConstantShader tex(Color(0.25f, 0.5f, 1.f, 1.f));
  f.build(builtinShader("mib_illum_lambert"), {{"ambience", testing::color(0.1f, 0.1f, 0.1f)},
                                               {"ambient", testing::linked(&tex)},
                                               {"diffuse", testing::linked(&tex)}});
  f.eval();
  expectColorNear(f.sink.get(Term::Ambient), Color(0.025f, 0.05f, 0.1f), 1e-6f);
  expectColorNear(f.sink.get(Term::Diffuse), Color(0.25f, 0.5f, 1.f), 1e-6f);
}

TEST(MibIllumLambert, AreaSamplesAreAveragedPerLight) {
  Fixture f;
  f.light(Vec3(0.f, 0.f, 1.f), Color(1.f, 1.f, 1.f), -1, /*samples=*/8, /*lit=*/2);
  f.build(builtinShader("mib_illum_lambert"), {{"diffuse", testing::color(1.f, 1.f, 1.f)}});
  EXPECT_NEAR(f.eval().r, 0.25f, 1e-6f);
}

TEST(MibIllumLambert, TermsOnlyAtPrimaryHits) {
  Fixture f;
  f.light(tilted(30.f), Color(1.f, 1.f, 1.f));
  f.build(builtinShader("mib_illum_lambert"), {{"ambience", testing::color(1.f, 1.f, 1.f)},
                                               {"ambient", testing::color(0.1f, 0.1f, 0.1f)},
                                               {"diffuse", testing::color(0.5f, 0.5f, 0.5f)}});
  Color primary = f.eval();
  ShadingContext secondary = f.ctx.child(7);
  secondary.hit = f.ctx.hit;
  f.sink.clear();
  Color deeper = f.shader->eval(secondary);
  EXPECT_FALSE(secondary.isPrimary());
  EXPECT_EQ(deeper.r, primary.r);
  EXPECT_TRUE(f.sink.get(Term::Ambient).isBlack());
  EXPECT_TRUE(f.sink.get(Term::Diffuse).isBlack());
}

// --- phong ----------------------------------------------------------------------

TEST(MibIllumPhong, PeakAlongTheMirrorDirectionAndCosinePowerFalloff) {
  const float exponent = 20.f;
  for (float offset : {0.f, 10.f, 30.f}) {
    Fixture f;
    f.viewFrom(tilted(-40.f));  // mirror direction R = tilted(+40)
    f.light(tilted(40.f + offset), Color(1.f, 1.f, 1.f));
    f.build(builtinShader("mib_illum_phong"), {{"specular", testing::color(0.5f, 1.f, 2.f)},
                                               {"exponent", testing::scalar(exponent)}});
    f.eval();
    float k = std::pow(std::cos(offset * kDeg), exponent);
    expectColorNear(f.sink.get(Term::Specular), Color(0.5f * k, k, 2.f * k), 1e-5f);
  }
}

TEST(MibIllumPhong, NoHighlightAwayFromTheMirrorHemisphere) {
  Fixture f;
  f.viewFrom(tilted(-60.f));  // R = tilted(60); the light at -60 is 120 degrees from it
  f.light(tilted(-60.f), Color(1.f, 1.f, 1.f));
  f.build(builtinShader("mib_illum_phong"),
          {{"specular", testing::color(1.f, 1.f, 1.f)}, {"exponent", testing::scalar(1.f)}});
  f.eval();
  EXPECT_TRUE(f.sink.get(Term::Specular).isBlack());
}

// --- ward -----------------------------------------------------------------------

// Ward's lobe times dot_nl, from angles: theta_h and phi_h of H in the (u, v, N) frame.
float wardReference(float thetaH, float phiH, float shinyU, float shinyV, float dotNL,
                    float dotNV) {
  float au = 1.f / shinyU, av = 1.f / shinyV, tan2 = std::tan(thetaH) * std::tan(thetaH);
  float c = std::cos(phiH), s = std::sin(phiH);
  return dotNL * std::exp(-tan2 * (c * c / (au * au) + s * s / (av * av))) /
         (4.f * kPi * au * av * std::sqrt(dotNL * dotNV));
}

TEST(MibIllumWard, IsotropicMatchesTheFormula) {
  Fixture f;
  f.light(tilted(40.f), Color(1.f, 1.f, 1.f));  // view along N: theta_h = 20 degrees
  f.build(builtinShader("mib_illum_ward"), {{"glossy", testing::color(1.f, 0.5f, 0.25f)},
                                            {"shiny_u", testing::scalar(4.f)},
                                            {"shiny_v", testing::scalar(4.f)}});
  f.eval();
  float k = wardReference(20.f * kDeg, 0.f, 4.f, 4.f, std::cos(40.f * kDeg), 1.f);
  expectColorNear(f.sink.get(Term::Specular), Color(k, 0.5f * k, 0.25f * k), 1e-5f * k + 1e-7f);
  EXPECT_GT(k, 0.01f);
}

TEST(MibIllumWard, AnisotropicHighlightFollowsTheAxes) {
  // Light tilted toward +X (along u) and toward +Y (along v), seen along N.
  auto specular = [](Vec3 toLight, float su, float sv, Vec3 u, Vec3 v) {
    Fixture f;
    f.light(toLight, Color(1.f, 1.f, 1.f));
    f.build(builtinShader("mib_illum_ward"), {{"glossy", testing::color(1.f, 1.f, 1.f)},
                                              {"shiny_u", testing::scalar(su)},
                                              {"shiny_v", testing::scalar(sv)},
                                              {"u", testing::vector(u.x, u.y, u.z)},
                                              {"v", testing::vector(v.x, v.y, v.z)}});
    f.eval();
    return f.sink.get(Term::Specular).r;
  };
  const Vec3 x(1.f, 0.f, 0.f), y(0.f, 1.f, 0.f);
  const float dotNL = std::cos(30.f * kDeg);
  auto reference = [&](float phiH, float su, float sv) {
    return wardReference(15.f * kDeg, phiH, su, sv, dotNL, 1.f);  // theta_h = 15 degrees
  };
  float alongU = specular(tilted(30.f, 0.f), 6.f, 2.f, x, y);
  float alongV = specular(tilted(30.f, 90.f), 6.f, 2.f, x, y);
  EXPECT_NEAR(alongU, reference(0.f, 6.f, 2.f), 2e-5f);
  EXPECT_NEAR(alongV, reference(kPi / 2, 6.f, 2.f), 2e-5f);
  EXPECT_LT(alongU, 0.2f * alongV);  // narrow along u (shiny_u is larger)
  // Diagonal azimuth: both terms of the exponent.
  float diagonal = specular(tilted(30.f, 45.f), 6.f, 2.f, x, y);
  EXPECT_NEAR(diagonal, reference(kPi / 4, 6.f, 2.f), 2e-5f);
  EXPECT_GT(diagonal, alongU);
  EXPECT_LT(diagonal, alongV);
  // Swapping the shininess and rotating the light by 90 degrees gives the same highlight.
  EXPECT_NEAR(specular(tilted(30.f, 90.f), 2.f, 6.f, x, y), alongU, 2e-6f);
  EXPECT_NEAR(specular(tilted(30.f, 0.f), 2.f, 6.f, x, y), alongV, 2e-5f);
  // Swapping the axes instead has the same effect.
  EXPECT_NEAR(specular(tilted(30.f, 0.f), 6.f, 2.f, y, x), alongV, 2e-5f);
}

TEST(MibIllumWard, OffPeakViewUsesBothCosines) {
  Fixture f;
  f.viewFrom(tilted(-20.f));
  f.light(tilted(50.f), Color(1.f, 1.f, 1.f));  // H = tilted(15)
  f.build(builtinShader("mib_illum_ward"), {{"glossy", testing::color(1.f, 1.f, 1.f)},
                                            {"shiny_u", testing::scalar(6.f)},
                                            {"shiny_v", testing::scalar(6.f)}});
  f.eval();
  float k = wardReference(15.f * kDeg, 0.f, 6.f, 6.f, std::cos(50.f * kDeg), std::cos(20.f * kDeg));
  EXPECT_NEAR(f.sink.get(Term::Specular).r, k, 1e-5f);
}

TEST(MibIllumWardDeriv, BrushesAlongTheSurfaceDerivative) {
  auto run = [](const ShaderType& type, Vec3 dPdu, std::map<std::string, Arg> extra) {
    Fixture f;
    f.ctx.hit.dPdu = dPdu;
    f.light(tilted(30.f, 0.f), Color(1.f, 1.f, 1.f));
    extra["glossy"] = testing::color(1.f, 1.f, 1.f);
    extra["shiny_u"] = testing::scalar(6.f);
    extra["shiny_v"] = testing::scalar(2.f);
    f.build(type, extra);
    f.eval();
    return f.sink.get(Term::Specular).r;
  };
  // dP/du along Y (not unit, not tangent): the same as ward with u = Y, v = cross(N, Y).
  float deriv = run(builtinShader("mib_illum_ward_deriv"), Vec3(0.f, 2.f, 0.7f), {});
  float explicitAxes =
      run(builtinShader("mib_illum_ward"), Vec3(0.f),
          {{"u", testing::vector(0.f, 1.f, 0.f)}, {"v", testing::vector(-1.f, 0.f, 0.f)}});
  EXPECT_NEAR(deriv, explicitAxes, 1e-6f);
  // The light lies along v = -X: the wide direction.
  EXPECT_NEAR(deriv, wardReference(15.f * kDeg, kPi / 2, 6.f, 2.f, std::cos(30.f * kDeg), 1.f),
              2e-5f);
  // dP/du along X puts the narrow direction toward the light.
  float alongX = run(builtinShader("mib_illum_ward_deriv"), Vec3(3.f, 0.f, 0.f), {});
  EXPECT_NEAR(alongX, wardReference(15.f * kDeg, 0.f, 6.f, 2.f, std::cos(30.f * kDeg), 1.f), 2e-5f);
  EXPECT_LT(alongX, 0.2f * deriv);
}

// --- cook-torrance and blinn ------------------------------------------------------

float fresnelReference(float c, float n) {
  float g = std::sqrt(n * n + c * c - 1.f);
  float a = (g - c) / (g + c), b = (c * (g + c) - 1.f) / (c * (g - c) + 1.f);
  return 0.5f * a * a * (1.f + b * b);
}

// Beckmann D * G / (pi NV NL) from angles (view and light in the xz plane).
float microfacetReference(float viewDeg, float lightDeg, float m, float& cosVH) {
  float thetaH = 0.5f * (viewDeg + lightDeg) * kDeg;  // H is halfway in angle
  float halfAngle = 0.5f * (lightDeg - viewDeg) * kDeg;
  cosVH = std::cos(halfAngle);
  float nh = std::cos(thetaH), nv = std::cos(viewDeg * kDeg), nl = std::cos(lightDeg * kDeg);
  float tan2 = std::tan(thetaH) * std::tan(thetaH);
  float D = std::exp(-tan2 / (m * m)) / (m * m * std::pow(nh, 4.f));
  float G = std::min({1.f, 2.f * nh * nv / cosVH, 2.f * nh * nl / cosVH});
  return D * G / (kPi * nv * nl);
}

Color microfacetSpecular(const ShaderType& type, float viewDeg, float lightDeg, Arg ior) {
  Fixture f;
  f.viewFrom(tilted(viewDeg));
  f.light(tilted(lightDeg), Color(1.f, 1.f, 1.f));
  f.build(type, {{"specular", testing::color(1.f, 0.8f, 0.6f)},
                 {"roughness", testing::scalar(0.3f)},
                 {"ior", ior}});
  f.eval();
  return f.sink.get(Term::Specular);
}

TEST(MibIllumCookTorr, MatchesTheFormulaPerChannel) {
  Color s = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -10.f, 30.f,
                               testing::color(1.2f, 1.5f, 3.f));
  float cosVH;
  float k = microfacetReference(-10.f, 30.f, 0.3f, cosVH);
  EXPECT_NEAR(s.r, 1.0f * k * fresnelReference(cosVH, 1.2f), 1e-4f * k);
  EXPECT_NEAR(s.g, 0.8f * k * fresnelReference(cosVH, 1.5f), 1e-4f * k);
  EXPECT_NEAR(s.b, 0.6f * k * fresnelReference(cosVH, 3.f), 1e-4f * k);
}

TEST(MibIllumCookTorr, ColorShiftsWithAngleButBlinnDoesNot) {
  // Near-normal and grazing half-angles.
  Color nearNormal = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -5.f, 5.f,
                                        testing::color(1.2f, 1.5f, 3.f));
  Color grazing = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -80.f, 80.f,
                                     testing::color(1.2f, 1.5f, 3.f));
  float ratioNear = nearNormal.r / nearNormal.b, ratioGrazing = grazing.r / grazing.b;
  EXPECT_GT(ratioGrazing, 1.5f * ratioNear);  // red catches up at grazing angles
  Color blinnNear =
      microfacetSpecular(builtinShader("mib_illum_blinn"), -5.f, 5.f, testing::scalar(1.5f));
  Color blinnGrazing =
      microfacetSpecular(builtinShader("mib_illum_blinn"), -80.f, 80.f, testing::scalar(1.5f));
  EXPECT_NEAR(blinnNear.r / blinnNear.b, 1.f / 0.6f, 1e-4f);
  EXPECT_NEAR(blinnGrazing.r / blinnGrazing.b, 1.f / 0.6f, 1e-4f);
  // Blinn with ior n equals cooktorr with (n, n, n).
  Color cookGray = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -10.f, 30.f,
                                      testing::color(1.5f, 1.5f, 1.5f));
  Color blinn =
      microfacetSpecular(builtinShader("mib_illum_blinn"), -10.f, 30.f, testing::scalar(1.5f));
  expectColorNear(cookGray, blinn, 1e-6f);
  EXPECT_GT(blinn.r, 0.f);
}

TEST(MibIllumCookTorr, IorBelowOneIsClampedToOne) {
  Color below = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -10.f, 30.f,
                                   testing::color(0.5f, 0.9f, 2.f));
  Color clamped = microfacetSpecular(builtinShader("mib_illum_cooktorr"), -10.f, 30.f,
                                     testing::color(1.f, 1.f, 2.f));
  EXPECT_EQ(below.r, clamped.r);
  EXPECT_EQ(below.g, clamped.g);
  EXPECT_EQ(below.b, clamped.b);
  EXPECT_EQ(below.r, 0.f);  // ior 1: no interface, no reflection
  EXPECT_GT(below.b, 0.f);
  Color blinnBelow =
      microfacetSpecular(builtinShader("mib_illum_blinn"), -10.f, 30.f, testing::scalar(0.5f));
  EXPECT_TRUE(blinnBelow.isBlack());
}

TEST(MibIllumBlinn, RoughnessWidensTheHighlight) {
  auto at = [](float lightDeg, float roughness) {
    Fixture f;
    f.light(tilted(lightDeg), Color(1.f, 1.f, 1.f));
    f.build(builtinShader("mib_illum_blinn"), {{"specular", testing::color(1.f, 1.f, 1.f)},
                                               {"roughness", testing::scalar(roughness)},
                                               {"ior", testing::scalar(1.5f)}});
    f.eval();
    return f.sink.get(Term::Specular).r;
  };
  // Off-peak over peak grows with roughness.
  EXPECT_GT(at(40.f, 0.4f) / at(2.f, 0.4f), 4.f * (at(40.f, 0.1f) / at(2.f, 0.1f)));
}

// --- light lists ------------------------------------------------------------------

struct ListCase {
  int mode;
  std::vector<int> listed;
  std::vector<int> instanceList;  // empty = the instance has none
  float expected;                 // light 0 adds 1, light 1 adds 10
};

TEST(LightLists, ModesAgainstTheInstanceList) {
  const std::vector<ListCase> cases = {
      {0, {1}, {}, 10.f},     {0, {0, 1}, {0}, 11.f}, {0, {}, {}, 0.f},   {1, {1}, {0}, 0.f},
      {1, {1}, {0, 1}, 10.f}, {1, {1}, {}, 10.f},     {2, {1}, {}, 1.f},  {2, {1}, {1}, 0.f},
      {2, {}, {0, 1}, 11.f},  {4, {1}, {0}, 1.f},     {4, {1}, {}, 11.f}, {4, {}, {1}, 10.f},
  };
  for (const ListCase& c : cases) {
    Fixture f;
    f.light(Vec3(0.f, 0.f, 1.f), Color(1.f, 1.f, 1.f));
    f.light(Vec3(0.f, 0.f, 1.f), Color(10.f, 10.f, 10.f));
    if (!c.instanceList.empty()) f.scene.instanceLightLists[0] = c.instanceList;
    f.build(builtinShader("mib_illum_lambert"), {{"diffuse", testing::color(1.f, 1.f, 1.f)},
                                                 {"mode", testing::integer(c.mode)},
                                                 {"lights", testing::lightList(c.listed)}});
    EXPECT_FLOAT_EQ(f.eval().r, c.expected) << "mode " << c.mode;
  }
}

TEST(LightLists, OtherModesAreLoadErrorsNamingTheNode) {
  for (int mode : {3, 5, -1, 8}) {
    for (const ShaderType* type :
         {&builtinShader("mib_illum_lambert"), &builtinShader("mib_illum_ward")}) {
      ShaderBuildContext build;
      try {
        type->create(makeInputs(*type, {{"mode", testing::integer(mode)}}, "brushed_metal"), build);
        ADD_FAILURE() << "mode " << mode << " accepted";
      } catch (const InputError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("mode " + std::to_string(mode)), std::string::npos) << what;
        EXPECT_NE(what.find("brushed_metal"), std::string::npos) << what;
      }
    }
  }
}

// --- light groups -------------------------------------------------------------------

TEST(LightGroups, GroupsSumToDiffuseAndSpecular) {
  Fixture f;
  f.light(tilted(20.f), Color(1.f, 0.5f, 0.25f), /*group=*/0);
  f.light(tilted(-35.f), Color(0.3f, 0.3f, 0.9f), /*group=*/1);
  f.light(tilted(50.f, 90.f), Color(0.7f, 0.2f, 0.1f), /*group=*/0, /*samples=*/4, /*lit=*/3);
  f.build(builtinShader("mib_illum_phong"), {{"diffuse", testing::color(0.6f, 0.6f, 0.6f)},
                                             {"specular", testing::color(0.4f, 0.4f, 0.4f)},
                                             {"exponent", testing::scalar(10.f)}});
  f.viewFrom(tilted(-15.f));
  f.eval();
  for (Term t : {Term::Diffuse, Term::Specular}) {
    const std::vector<Color>& groups = f.sink.groupTerms(t);
    ASSERT_EQ(groups.size(), 2u);
    Color sum = groups[0] + groups[1];
    expectColorNear(sum, f.sink.get(t), 1e-6f);
    EXPECT_GT(groups[0].r, 0.f);
    EXPECT_GT(groups[1].b, 0.f);
  }
  // Group 1 is exactly the second light's share.
  const float dotNL = std::cos(35.f * kDeg);
  EXPECT_NEAR(f.sink.groupTerms(Term::Diffuse)[1].b, 0.6f * 0.9f * dotNL, 1e-6f);
}

// --- helpers ------------------------------------------------------------------------

TEST(IlluminationHelpers, FresnelLimits) {
  EXPECT_NEAR(dielectricFresnel(1.f, 1.5f), 0.04f, 1e-6f);  // ((n-1)/(n+1))^2
  EXPECT_EQ(dielectricFresnel(0.7f, 1.f), 0.f);
  EXPECT_NEAR(dielectricFresnel(1e-4f, 1.5f), 1.f, 1e-3f);
}

TEST(IlluminationHelpers, TangentFrameFallsBackInOrder) {
  const Vec3 N(0.f, 0.f, 1.f);
  Vec3 u = tangentFrameU(N, Vec3(2.f, 0.f, 1.f), Vec3(0.f, 1.f, 0.f));
  EXPECT_NEAR(u.x, 1.f, 1e-6f);
  u = tangentFrameU(N, Vec3(0.f), Vec3(0.f, 3.f, 0.f));
  EXPECT_NEAR(u.y, 1.f, 1e-6f);
  u = tangentFrameU(N, Vec3(0.f, 0.f, 5.f), Vec3(0.f));  // along N only: any tangent
  EXPECT_NEAR(length(u), 1.f, 1e-6f);
  EXPECT_NEAR(dot(u, N), 0.f, 1e-6f);
}

}  // namespace
}  // namespace pf
