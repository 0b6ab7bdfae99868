// Baking into uv space: texel <-> surface alignment (a baked position read
// back by texture_lookup equals the P pass), conservative coverage and
// dilation, thread independence, the default bent-normal bake, and a render
// from baked bent normals that traces no occlusion rays yet matches the
// unbaked render within sampling noise.
#include "render/uv_baker.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/exr_writer.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"
#include "shading/shading_context.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Returns the world position as a color (to check where texels land).
class PositionShader : public Shader {
 public:
  Color eval(ShadingContext& ctx) const override {
    return Color(ctx.hit.P.x, ctx.hit.P.y, ctx.hit.P.z, 1.f);
  }
};
// A sky that varies with direction, so a bent normal's direction matters.
class SkyShader : public Shader {
 public:
  Color eval(ShadingContext& ctx) const override {
    const Vec3& d = ctx.hit.I;
    return Color(0.5f + 0.5f * d.y, 0.5f - 0.5f * d.x, 0.5f + 0.25f * d.z, 1.f);
  }
};
// Emits its color.
class ConstantShader : public Shader {
 public:
  explicit ConstantShader(const ShaderInputs& in) : color_(in.get("color")) {}
  Color eval(ShadingContext& ctx) const override { return color_.color(ctx); }

 private:
  Input color_;
};
const ShaderType kConstant{"test_constant",
                           "test",
                           {colorParam("color", Color(1, 1, 1, 1), "")},
                           [](const ShaderInputs& in, const ShaderBuildContext&) {
                             return std::unique_ptr<Shader>(new ConstantShader(in));
                           }};
const ShaderType kPosition{
    "test_position", "test", {}, [](const ShaderInputs&, const ShaderBuildContext&) {
      return std::unique_ptr<Shader>(new PositionShader);
    }};
const ShaderType kSky{"test_sky", "test", {}, [](const ShaderInputs&, const ShaderBuildContext&) {
                        return std::unique_ptr<Shader>(new SkyShader);
                      }};

const ShaderRegistry& registry() {
  static const ShaderRegistry r([] {
    std::vector<const ShaderType*> types = builtinShaders().types();
    types.insert(types.end(), {&kConstant, &kPosition, &kSky});
    return types;
  }());
  return r;
}

class BakeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The scene builder's texture cache goes under $XDG_CACHE_HOME.
    const char* old = std::getenv("XDG_CACHE_HOME");
    oldCache_ = old ? old : "";
    hadCache_ = old != nullptr;
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    if (hadCache_)
      setenv("XDG_CACHE_HOME", oldCache_.c_str(), 1);
    else
      unsetenv("XDG_CACHE_HOME");
  }

  SceneDesc parse(const json& s) {
    return parseSceneText(s.dump(), "bake-test.json", dir_.string(), {}, registry(),
                          builtinLights());
  }
  BakeResult bake(const SceneDesc& d, const std::string& instance, const std::string& shader,
                  BakeSettings settings) {
    BuiltScene built = buildScene(d, registry());
    int index = -1;
    for (size_t i = 0; i < d.instances.size(); ++i)
      if (d.instances[i].name == instance) index = static_cast<int>(i);
    const Shader* node = built.scene->shaderNamed(shader);
    EXPECT_NE(node, nullptr) << shader;
    return bakeInstance(*built.scene, index, *node, settings);
  }
  RenderJobResult render(const SceneDesc& d) {
    BuiltScene built = buildScene(d, registry());
    return renderBuiltScene(d, built, RenderJobOptions{std::nullopt, 2, false, false});
  }

  test::TempDir tempDir_{"pf-bake-"};
  const fs::path dir_ = tempDir_.path();
  std::string oldCache_;
  bool hadCache_ = false;
};

// A 4 x 4 floor at the origin seen from above (orthographic, 2.5 units tall),
// with a sphere of radius 0.5 resting on it at (0.5, 0.5, -0.3).
json floorWithBall() {
  return json{
      {"options", {{"width", 48}, {"height", 48}, {"samples", 4}, {"tile_size", 16}}},
      {"camera",
       {{"projection", "orthographic"},
        {"eye", {0, 3, 0}},
        {"target", {0, 0, 0}},
        {"up", {0, 0, -1}},
        {"ortho_height", 2.5}}},
      {"environment", {{"type", "constant"}, {"color", {1, 1, 1}}}},
      {"shaders",
       {{{"name", "pos"}, {"type", "test_position"}},
        {{"name", "const"}, {"type", "test_constant"}, {"params", {{"color", {0.2, 0.4, 0.6}}}}}}},
      {"materials", {{{"name", "m"}, {"surface", "const"}}}},
      {"objects",
       {{{"name", "plane"}, {"type", "quad"}, {"size", {4, 4}}},
        {{"name", "ball"}, {"type", "sphere"}, {"radius", 0.5}}}},
      {"instances",
       {{{"name", "floor"}, {"object", "plane"}, {"material", "m"}},
        {{"name", "ball1"},
         {"object", "ball"},
         {"material", "m"},
         {"transform", {{"translate", {0.5, 0.5, -0.3}}}}}}},
      {"outputs", {{"exr", "unused.exr"}, {"passes", {"beauty", "lighting", "data"}}}},
  };
}

std::vector<float> channel(const RenderJobResult& r, const std::string& name, size_t c) {
  for (const ImageLayer& l : r.image.layers)
    if (l.name == name) {
      std::vector<float> out;
      for (size_t i = c; i < l.pixels.size(); i += l.channels.size()) out.push_back(l.pixels[i]);
      return out;
    }
  throw std::runtime_error("no layer " + name);
}

TEST_F(BakeTest, BakedPositionReadBackThroughTextureLookupEqualsThePPass) {
  json s = floorWithBall();
  SceneDesc d = parse(s);
  BakeResult b = bake(d, "floor", "pos", BakeSettings{64, 2, 2});
  EXPECT_EQ(b.coveredTexels, 64u * 64u);  // the quad's uvs cover the whole square
  EXPECT_EQ(b.overlapTexels, 0u);
  // Texel (0, 0) is the top left of the image: u = 0, v = 1, i.e. corner (-2, 0, -2).
  EXPECT_NEAR(b.image.layers[0].pixels[0], -2.f + 4.f / 128.f, 1e-5f);
  EXPECT_NEAR(b.image.layers[0].pixels[2], -2.f + 4.f / 128.f, 1e-5f);
  const std::string file = (dir_ / "pos.exr").string();
  writeExr(file, b.image, ExrWriteOptions{});

  s["shaders"].push_back(
      {{"name", "tex"},
       {"type", "texture_lookup"},
       {"params", {{"file", file}, {"data", true}, {"filter", "bilinear"}, {"wrap", "clamp"}}}});
  s["materials"][0]["surface"] = "tex";
  s["instances"].erase(1);  // the floor alone
  s["options"]["samples"] = 16;
  RenderJobResult r = render(parse(s));
  const std::vector<float> px = channel(r, "P", 0), pz = channel(r, "P", 2);
  const std::vector<float> ex = channel(r, "emission", 0), ez = channel(r, "emission", 2);
  for (size_t i = 0; i < px.size(); ++i) {
    // Bilinear lookups of a linear function are exact inside the texture. The
    // 16 stratified samples of a pixel average to within 1/32 pixel (0.0016)
    // of its center, where P is taken; 0.001 more for the texture's storage.
    ASSERT_NEAR(ex[i], px[i], 2.6e-3f) << i;
    ASSERT_NEAR(ez[i], pz[i], 2.6e-3f) << i;
  }
}

// A one-triangle OBJ covering the lower-left half of uv space (u + v <= 1).
std::string writeTriangleObj(const fs::path& dir, bool twice) {
  std::ofstream f(dir / "tri.obj");
  f << "v 0 0 0\nv 1 0 0\nv 0 0 -1\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 1 0\n";
  f << "f 1/1/1 2/2/1 3/3/1\n";
  if (twice) f << "f 1/1/1 2/2/1 3/3/1\n";
  return (dir / "tri.obj").string();
}

TEST_F(BakeTest, ConservativeCoverageThenDilationRings) {
  json s = floorWithBall();
  s["objects"].push_back(
      {{"name", "tri"}, {"type", "mesh"}, {"file", writeTriangleObj(dir_, false)}});
  s["instances"].push_back({{"name", "tri1"}, {"object", "tri"}, {"material", "m"}});
  SceneDesc d = parse(s);
  const int res = 16;
  BakeResult none = bake(d, "tri1", "const", BakeSettings{res, 0, 1});
  BakeResult two = bake(d, "tri1", "const", BakeSettings{res, 2, 1});
  const std::vector<float>& a0 = none.image.layers[0].pixels;
  const std::vector<float>& a2 = two.image.layers[0].pixels;
  size_t covered = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const size_t i = (static_cast<size_t>(y) * res + static_cast<size_t>(x)) * 4;
      // Signed distance of the texel center from the edge u + v = 1, in texels.
      const float u = (x + 0.5f) / res, v = 1.f - (y + 0.5f) / res;
      const float outside = (u + v - 1.f) * res / std::sqrt(2.f);
      // Center inside, or touched (the texel within its half-diagonal), or empty.
      if (outside < 0.7f) {
        EXPECT_EQ(a0[i + 3], 1.f) << x << "," << y;
      } else if (outside > 0.75f) {
        EXPECT_EQ(a0[i + 3], 0.f) << x << "," << y;
      }
      if (a0[i + 3] == 1.f) {
        ++covered;
        EXPECT_NEAR(a0[i], 0.2f, 1e-6f);
        EXPECT_NEAR(a0[i + 2], 0.6f, 1e-6f);
      }
      // Two rings: every texel within 2 (8-neighbour) steps of a covered one.
      if (outside < 2.f) {
        EXPECT_NEAR(a2[i + 3], 1.f, 1e-6f) << x << "," << y;
        EXPECT_NEAR(a2[i + 1], 0.4f, 1e-6f) << x << "," << y;
      }
      if (outside > 3.f * std::sqrt(2.f)) {
        EXPECT_EQ(a2[i + 3], 0.f) << x << "," << y;
      }
    }
  EXPECT_EQ(none.coveredTexels, covered);
  EXPECT_EQ(none.dilatedTexels, 0u);
  EXPECT_EQ(two.coveredTexels, covered);
  EXPECT_GT(two.dilatedTexels, static_cast<size_t>(res));
  EXPECT_EQ(none.overlapTexels, 0u);

  // The same triangle twice: overlapping uvs are reported.
  s["objects"].back()["file"] = writeTriangleObj(dir_, true);
  EXPECT_GT(bake(parse(s), "tri1", "const", BakeSettings{res, 0, 1}).overlapTexels,
            static_cast<size_t>(res));
}

TEST_F(BakeTest, MeshWithoutUvsCannotBeBaked) {
  json s = floorWithBall();
  std::ofstream(dir_ / "nouv.obj") << "v 0 0 0\nv 1 0 0\nv 0 0 -1\nv 1 0 -1\nf 1 2 3\nf 2 4 3\n";
  s["objects"].push_back(
      {{"name", "nouv"}, {"type", "mesh"}, {"file", (dir_ / "nouv.obj").string()}});
  s["instances"].push_back({{"name", "n1"}, {"object", "nouv"}, {"material", "m"}});
  EXPECT_THROW(bake(parse(s), "n1", "const", BakeSettings{8, 0, 1}), InputError);
}

TEST_F(BakeTest, DefaultBakeIsBentNormalsWithOcclusionInAlphaAndThreadIndependent) {
  SceneDesc d = parse(floorWithBall());
  EXPECT_EQ(addDefaultBakeShader(d, 32), kDefaultBakeShader);
  BakeResult one = bake(d, "floor", kDefaultBakeShader, BakeSettings{48, 2, 1});
  BakeResult two = bake(d, "floor", kDefaultBakeShader, BakeSettings{48, 2, 2});
  const std::vector<float>& a = one.image.layers[0].pixels;
  const std::vector<float>& b = two.image.layers[0].pixels;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  EXPECT_GT(one.rays[static_cast<size_t>(RayKind::Occlusion)], 48u * 48u * 16u);

  // Texel of floor point (-1.5, 0, 1.5), far from the ball: open, bent = +Y
  // (up to the probes' spread). Texel under the ball's edge: darker, bent away.
  auto texel = [&](float x, float z) {
    const int tx = static_cast<int>((x + 2.f) / 4.f * 48.f);
    const int ty = static_cast<int>((z + 2.f) / 4.f * 48.f);  // v = (2 - z) / 4, row = (1 - v) * 48
    const size_t i = (static_cast<size_t>(ty) * 48 + static_cast<size_t>(tx)) * 4;
    return Color(a[i], a[i + 1], a[i + 2], a[i + 3]);
  };
  const Color open = texel(-1.5f, 1.5f);
  EXPECT_GT(open.a, 0.97f);
  EXPECT_GT(open.g, 0.97f);                           // encoded y of a vertical bent normal
  const Color nearBall = texel(0.5f - 0.55f, -0.3f);  // just beside the ball, on its -X side
  EXPECT_LT(nearBall.a, 0.85f);
  EXPECT_LT(nearBall.r, 0.45f);  // bent toward -X, away from the ball
}

TEST_F(BakeTest, RenderFromBakedBentNormalsTracesNoOcclusionRaysAndMatches) {
  const int probes = 64;
  json s = floorWithBall();
  s["shaders"] = {
      {{"name", "sky"}, {"type", "test_sky"}},
      {{"name", "bent"},
       {"type", "mib_amb_occlusion"},
       {"params", {{"samples", probes}, {"output_mode", 2}, {"occlusion_in_alpha", true}}}},
      {{"name", "env_light"},
       {"type", "mib_bent_normal_env"},
       {"params",
        {{"bent_normals", {{"connect", "bent"}}}, {"strength", 1.0}, {"environment", "sky"}}}},
      {{"name", "const"}, {"type", "test_constant"}, {"params", {{"color", {0.2, 0.4, 0.6}}}}}};
  s["materials"] = {{{"name", "floor_m"}, {"surface", "env_light"}},
                    {{"name", "m"}, {"surface", "const"}}};
  s["instances"][0]["material"] = "floor_m";
  SceneDesc unbakedDesc = parse(s);
  RenderJobResult unbaked = render(unbakedDesc);

  BakeResult b = bake(unbakedDesc, "floor", "bent", BakeSettings{128, 4, 2});
  const std::string file = (dir_ / "floor_bent.exr").string();
  writeExr(file, b.image, ExrWriteOptions{});
  s["shaders"].push_back({{"name", "baked"},
                          {"type", "texture_lookup"},
                          {"params", {{"file", file}, {"data", true}, {"wrap", "clamp"}}}});
  s["shaders"][2]["params"]["bent_normals"] = {{"connect", "baked"}};
  RenderJobResult baked = render(parse(s));

  EXPECT_GT(unbaked.stats.rays[static_cast<size_t>(RayKind::Occlusion)], 0u);
  EXPECT_EQ(baked.stats.rays[static_cast<size_t>(RayKind::Occlusion)], 0u);

  // Floor pixels (not the ball): the baked and the direct result agree. A
  // pixel's direct value averages 4 x 64 probes, a texel 64 (both values and
  // directions in [0, 1] units), so per pixel 4 sigma of the difference is
  // about 4 x 0.5 x sqrt(1/256 + 1/64) = 0.28 at worst; over the floor's
  // pixels the mean difference must vanish to sqrt(pixels) times less.
  const std::vector<float> y = channel(unbaked, "P", 1);
  for (size_t c = 0; c < 3; ++c) {
    const std::vector<float> u = channel(unbaked, "emission", c), v = channel(baked, "emission", c);
    double sumDiff = 0.0, sumU = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < u.size(); ++i) {
      if (std::abs(y[i]) > 1e-4f) continue;  // the ball
      ASSERT_NEAR(u[i], v[i], 0.28f) << "channel " << c << " pixel " << i;
      sumDiff += u[i] - v[i];
      sumU += u[i];
      ++n;
    }
    ASSERT_GT(n, 1000u);
    EXPECT_NEAR(sumDiff / static_cast<double>(n), 0.0, 0.28 / std::sqrt(static_cast<double>(n)))
        << "channel " << c;
    EXPECT_GT(sumU / static_cast<double>(n), 0.2);  // not trivially dark
  }
}

}  // namespace
}  // namespace pf
