// Scene parser: good scenes give the expected plain data; every bad scene in
// tests/bad_scenes fails with the InputError its first line announces.
#include "scene/scene_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/json_source.h"
#include "shaders/registry.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

// One fake shader type per ParamType, so every reader is exercised.
const ShaderType kEveryType{
    "test_every_type",
    "one parameter of every type",
    {colorParam("color", Color(0.5f, 0.5f, 0.5f, 1.f), ""), scalarParam("scalar", 1.f, ""),
     integerParam("integer", 3, ""), booleanParam("boolean", false, ""),
     vectorParam("vector", Vec3(0.f, 0.f, 1.f), ""), transformParam("matrix", ""),
     shaderParam("input", ""), lightArrayParam("lights", ""), colorArrayParam("colors", {}, ""),
     fileParam("file", ""), stringParam("colorspace", "", "")},
    nullptr};

// Parameters with table-driven constraints: choices and ranges.
const ShaderType kConstrained{
    "test_constrained",
    "choices and ranges",
    {choiceParam("wrap", "clamp", {"clamp", "mirror"}, ""), integerParam("samples", 4, {1, 64}, ""),
     [] {
       ParamDecl d = scalarParam("weight", 0.5f, "");
       d.range = ParamRange{0.0, 1.0};
       return d;
     }()},
    nullptr};

// Mirrors of the real tables the bad-scene corpus relies on (names and types).
const ShaderType kPhongMirror{
    "mib_illum_phong",
    "",
    {colorParam("ambience", Color(0.f, 0.f, 0.f, 0.f), ""),
     colorParam("ambient", Color(0.f, 0.f, 0.f, 0.f), ""),
     colorParam("diffuse", Color(0.f, 0.f, 0.f, 0.f), ""),
     colorParam("specular", Color(0.f, 0.f, 0.f, 0.f), ""), scalarParam("exponent", 0.f, ""),
     integerParam("mode", 0, ""), lightArrayParam("lights", "")},
    nullptr};
const ShaderType kOcclusionMirror{
    "mib_amb_occlusion",
    "",
    {integerParam("samples", 16, ""), colorParam("bright", Color(1.f, 1.f, 1.f, 1.f), ""),
     colorParam("dark", Color(0.f, 0.f, 0.f, 0.f), ""), scalarParam("spread", 0.8f, ""),
     scalarParam("max_distance", 0.f, ""), booleanParam("reflective", false, ""),
     integerParam("output_mode", 0, ""), booleanParam("occlusion_in_alpha", false, ""),
     scalarParam("falloff", 1.f, ""), integerParam("id_inclexcl", 0, ""),
     integerParam("id_nonself", 0, "")},
    nullptr};

const ShaderRegistry& testShaders() {
  static const ShaderRegistry registry(
      {&kEveryType, &kPhongMirror, &kOcclusionMirror, &kConstrained});
  return registry;
}

// The real tables once they exist, so the corpus also checks them; the mirrors before.
const ShaderRegistry& corpusShaders() {
  const ShaderRegistry& real = builtinShaders();
  if (real.find("mib_illum_phong") && real.find("mib_amb_occlusion")) return real;
  return testShaders();
}

class SceneParserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("pf-scene-parser-" + std::to_string(rd()));
    fs::create_directories(dir_ / "assets");
    write("assets/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write("assets/sky.exr", "not really an image: the parser only checks existence");
    write("assets/wood.jpg", "x");
    write("assets/config.ocio", "ocio_profile_version: 2\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  SceneDesc parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
    return parseSceneText(text, "test.json", dir_.string(), overrides, testShaders(),
                          builtinLights());
  }
  // The InputError `text` raises (fails the test when it parses).
  InputError parseError(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      parse(text, overrides);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "expected an InputError for:\n" << text;
    return InputError("none");
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  Mat4 transformOf(const std::string& transformJson) {
    return parse(R"({"objects": [{"name": "b", "type": "sphere"}],
                     "instances": [{"name": "i", "object": "b", "transform": )" +
                 transformJson + "}]}")
        .instances[0]
        .transform;
  }

  fs::path dir_;
};

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}
void expectColor(const Color& c, float r, float g, float b, float a) {
  EXPECT_FLOAT_EQ(c.r, r);
  EXPECT_FLOAT_EQ(c.g, g);
  EXPECT_FLOAT_EQ(c.b, b);
  EXPECT_FLOAT_EQ(c.a, a);
}

const char* kFullScene = R"({
  // comments are allowed
  "options": {
    "width": 320, "height": 240, "samples": 9, "tile_size": 16, "shadows": false,
    "max_reflection_depth": 3, "max_refraction_depth": 5,
    "final_gather": {"enabled": true, "rays": 128, "max_distance": 4.5},
    "color": {"config": "assets/config.ocio", "scene_color_space": "sRGB - Texture",
              "display": "sRGB", "view": "Raw"}
  },
  "camera": {"projection": "orthographic", "eye": [1, 2, 3], "target": [0, 1, 0],
             "up": [0, 1, 0], "fov": 55, "ortho_height": 4},
  "environment": {"type": "latlong", "file": "assets/sky.exr", "colorspace": "ACEScg",
                  "intensity": 2, "rotation": 90, "color": [0.1, 0.2, 0.3]},
  "lights": [
    {"name": "key", "type": "spot", "color": [1, 0.5, 0.25, 1], "intensity": 10,
     "position": [0, 5, 0], "direction": [0, -1, 0], "cone": 60, "penumbra": 10,
     "falloff": "linear", "falloff_start": 1, "falloff_stop": 8, "shadows": false,
     "group": "rim"},
    {"name": "panel", "type": "rect", "position": [0, 3, 0], "u_axis": [2, 0, 0],
     "v_axis": [0, 0, 1], "samples": 16},
    {"name": "ao", "type": "user", "shader": "occ"}
  ],
  "shaders": [
    {"name": "phong1", "type": "mib_illum_phong",
     "params": {"diffuse": [0.8, 0.7, 0.6], "exponent": 40, "mode": 1, "lights": ["key"]}},
    {"name": "occ", "type": "mib_amb_occlusion", "params": {"samples": 32, "reflective": true}}
  ],
  "materials": [{"name": "mat", "surface": "phong1", "environment": "occ"}],
  "objects": [
    {"name": "tri", "type": "mesh", "file": "assets/tri.obj"},
    {"name": "ball", "type": "sphere", "radius": 0.25},
    {"name": "floor", "type": "quad", "size": [10, 20]},
    {"name": "crate", "type": "box", "box_size": [1, 2, 3]}
  ],
  "instances": [
    {"name": "ball1", "object": "ball", "material": "mat", "label": 7, "lights": ["key", "panel"],
     "transform": {"translate": [1, 2, 3]}},
    {"name": "floor1", "object": "floor"}
  ],
  "outputs": {"exr": "render.exr", "preview": "none", "passes": ["beauty", "diffuse", "depth"],
              "pixel_types": {"diffuse": "half", "depth": "float"}, "compression": "dwaa",
              "multipart": true, "light_groups": ["rim", "default"]}
})";

TEST_F(SceneParserTest, FullSceneParsesEverySection) {
  SceneDesc s = parse(kFullScene);
  EXPECT_EQ(s.file, "test.json");
  EXPECT_EQ(s.directory, dir_.string());

  const OptionsDesc& o = s.options;
  EXPECT_EQ(o.width, 320);
  EXPECT_EQ(o.height, 240);
  EXPECT_EQ(o.samples, 9);
  EXPECT_EQ(o.tileSize, 16);
  EXPECT_FALSE(o.shadows);
  EXPECT_EQ(o.maxReflectionDepth, 3);
  EXPECT_EQ(o.maxRefractionDepth, 5);
  EXPECT_TRUE(o.finalGather.enabled);
  EXPECT_EQ(o.finalGather.rays, 128);
  EXPECT_FLOAT_EQ(o.finalGather.maxDistance, 4.5f);
  EXPECT_EQ(o.color.configPath, path("assets/config.ocio"));
  EXPECT_EQ(o.color.sceneColorSpace, "sRGB - Texture");
  EXPECT_EQ(o.color.display, "sRGB");
  EXPECT_EQ(o.color.view, "Raw");
  EXPECT_EQ(o.where.jsonPath, "/options");
  EXPECT_EQ(o.where.line, 3);

  const CameraDesc& c = s.camera;
  EXPECT_EQ(c.projection, "orthographic");
  expectNear(c.eye, Vec3(1, 2, 3));
  expectNear(c.target, Vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(c.fovDegrees, 55.f);
  EXPECT_FLOAT_EQ(c.orthoHeight, 4.f);
  EXPECT_FALSE(c.cameraToWorld.has_value());

  const EnvironmentDesc& e = s.environment;
  EXPECT_EQ(e.type, "latlong");
  EXPECT_EQ(e.file, path("assets/sky.exr"));
  EXPECT_EQ(e.colorSpace, "ACEScg");
  EXPECT_FLOAT_EQ(e.intensity, 2.f);
  EXPECT_FLOAT_EQ(e.rotationDegrees, 90.f);
  expectColor(e.color, 0.1f, 0.2f, 0.3f, 1.f);  // 3 numbers: alpha 1

  ASSERT_EQ(s.lights.size(), 3u);
  const LightDesc& key = s.lights[0];
  EXPECT_EQ(key.name, "key");
  EXPECT_EQ(key.type, "spot");
  expectColor(key.params.at("color").value.color, 1.f, 0.5f, 0.25f, 1.f);
  EXPECT_FLOAT_EQ(key.params.at("intensity").value.scalar, 10.f);
  expectNear(key.params.at("position").value.vector, Vec3(0, 5, 0));
  EXPECT_FLOAT_EQ(key.params.at("cone").value.scalar, 60.f);
  EXPECT_FLOAT_EQ(key.params.at("penumbra").value.scalar, 10.f);
  EXPECT_EQ(key.params.at("falloff").value.string, "linear");
  EXPECT_FLOAT_EQ(key.params.at("falloff_start").value.scalar, 1.f);
  EXPECT_FLOAT_EQ(key.params.at("falloff_stop").value.scalar, 8.f);
  EXPECT_FALSE(key.params.at("shadows").value.boolean);
  EXPECT_EQ(key.group(), "rim");
  EXPECT_EQ(key.params.at("cone").where.jsonPath, "/lights/0/cone");
  EXPECT_EQ(key.where.jsonPath, "/lights/0");
  EXPECT_EQ(key.where.line, 15);
  EXPECT_EQ(key.where.column, 5);
  expectNear(s.lights[1].params.at("u_axis").value.vector, Vec3(2, 0, 0));
  EXPECT_EQ(s.lights[1].params.at("samples").value.integer, 16);
  EXPECT_EQ(s.lights[2].params.at("shader").value.shader, "occ");

  ASSERT_EQ(s.shaders.size(), 2u);
  const ShaderDesc& phong = s.shaders[0];
  EXPECT_EQ(phong.type, "mib_illum_phong");
  ASSERT_EQ(phong.params.size(), 4u);
  expectColor(phong.params.at("diffuse").value.color, 0.8f, 0.7f, 0.6f, 1.f);
  EXPECT_FLOAT_EQ(phong.params.at("exponent").value.scalar, 40.f);
  EXPECT_EQ(phong.params.at("mode").value.integer, 1);
  EXPECT_EQ(phong.params.at("lights").value.lights, std::vector<std::string>{"key"});
  EXPECT_EQ(phong.params.at("exponent").where.jsonPath, "/shaders/0/params/exponent");
  EXPECT_EQ(phong.params.at("exponent").where.line, 25);
  EXPECT_EQ(s.shaders[1].params.at("samples").value.integer, 32);
  EXPECT_TRUE(s.shaders[1].params.at("reflective").value.boolean);

  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].surface, "phong1");
  EXPECT_EQ(s.materials[0].environment, "occ");

  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].file, path("assets/tri.obj"));
  EXPECT_FLOAT_EQ(s.objects[1].radius, 0.25f);
  EXPECT_FLOAT_EQ(s.objects[2].size.x, 10.f);
  EXPECT_FLOAT_EQ(s.objects[2].size.y, 20.f);
  expectNear(s.objects[3].boxSize, Vec3(1, 2, 3));

  ASSERT_EQ(s.instances.size(), 2u);
  const InstanceDesc& ball = s.instances[0];
  EXPECT_EQ(ball.object, "ball");
  EXPECT_EQ(ball.material, "mat");
  EXPECT_EQ(ball.label, 7);
  ASSERT_TRUE(ball.lights.has_value());
  EXPECT_EQ(*ball.lights, (std::vector<std::string>{"key", "panel"}));
  expectNear(transformPoint(ball.transform, Vec3(0.f)), Vec3(1, 2, 3));
  EXPECT_FALSE(s.instances[1].lights.has_value());
  EXPECT_EQ(s.instances[1].material, "");

  const OutputDesc& out = s.outputs;
  EXPECT_EQ(out.exr, "render.exr");
  EXPECT_EQ(out.preview, "none");
  EXPECT_EQ(out.passes, (std::vector<std::string>{"beauty", "diffuse", "depth"}));
  EXPECT_EQ(out.pixelTypes.at("diffuse"), PixelType::Half);
  EXPECT_EQ(out.pixelTypes.at("depth"), PixelType::Float);
  EXPECT_EQ(out.write.compression, "dwaa");
  EXPECT_TRUE(out.write.multipart);
  EXPECT_EQ(out.lightGroups, (std::vector<std::string>{"rim", "default"}));  // default: no group
}

TEST_F(SceneParserTest, OmittedKeysTakeTheDefaults) {
  SceneDesc s = parse(R"({"objects": [{"name": "b", "type": "sphere"}],
                          "lights": [{"name": "p", "type": "point"}],
                          "instances": [{"name": "i", "object": "b"}]})");
  OptionsDesc o;
  EXPECT_EQ(s.options.width, o.width);
  EXPECT_EQ(s.options.height, o.height);
  EXPECT_EQ(s.options.samples, o.samples);
  EXPECT_EQ(s.options.tileSize, o.tileSize);
  EXPECT_TRUE(s.options.shadows);
  EXPECT_FALSE(s.options.finalGather.enabled);
  EXPECT_EQ(s.options.color.configPath, "");
  EXPECT_EQ(s.options.where.jsonPath, "/options");
  EXPECT_EQ(s.camera.projection, "perspective");
  expectNear(s.camera.eye, Vec3(0, 0, 5));
  EXPECT_FLOAT_EQ(s.camera.fovDegrees, 40.f);
  EXPECT_EQ(s.environment.type, "none");
  ASSERT_EQ(s.lights.size(), 1u);
  // Only what was written; the defaults stay in the light type's table.
  EXPECT_EQ(s.lights[0].params.count("color"), 0u);
  EXPECT_EQ(s.lights[0].group(), "");
  EXPECT_FLOAT_EQ(s.objects[0].radius, 1.f);
  EXPECT_EQ(s.instances[0].transform, Mat4());
  EXPECT_EQ(s.instances[0].label, 0);
  EXPECT_EQ(s.outputs.exr, "out.exr");
  EXPECT_EQ(s.outputs.passes, (std::vector<std::string>{"beauty", "lighting", "data"}));
  EXPECT_EQ(s.outputs.write.compression, "zip");
  EXPECT_FALSE(s.outputs.write.multipart);

  SceneDesc empty = parse("{}");
  EXPECT_TRUE(empty.lights.empty());
  EXPECT_TRUE(empty.instances.empty());
}

TEST_F(SceneParserTest, TransformsScaleThenRotateThenTranslate) {
  Mat4 m = transformOf(R"({"translate": [1, 2, 3], "rotate": [0, 0, 90], "scale": 2})");
  // (1,0,0) -> scale (2,0,0) -> +90 deg about Z (0,2,0) -> translate (1,4,3).
  expectNear(transformPoint(m, Vec3(1, 0, 0)), Vec3(1, 4, 3));

  Mat4 s3 = transformOf(R"({"scale": [1, 2, 3]})");
  expectNear(transformPoint(s3, Vec3(1, 1, 1)), Vec3(1, 2, 3));

  // Euler angles apply X first, then Y, then Z: (0,1,0) -X90-> (0,0,1) -Y90-> (1,0,0).
  Mat4 xy = transformOf(R"({"rotate": [90, 90, 0]})");
  expectNear(transformPoint(xy, Vec3(0, 1, 0)), Vec3(1, 0, 0));

  // Axis-angle, right-handed: +90 about Y takes +Z to +X.
  Mat4 aa = transformOf(R"({"rotate": {"axis": [0, 2, 0], "angle": 90}})");
  expectNear(transformPoint(aa, Vec3(0, 0, 1)), Vec3(1, 0, 0));

  // A matrix is row-vector: the translation sits in elements 12, 13, 14.
  Mat4 mm = transformOf(R"({"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 5,6,7,1]})");
  expectNear(transformPoint(mm, Vec3(1, 1, 1)), Vec3(7, 8, 9));
}

TEST_F(SceneParserTest, CameraMatrixIsCameraToWorld) {
  SceneDesc s = parse(R"({"camera": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,1,10,1]}})");
  ASSERT_TRUE(s.camera.cameraToWorld.has_value());
  expectNear(transformPoint(*s.camera.cameraToWorld, Vec3(0, 0, -1)), Vec3(0, 1, 9));
}

TEST_F(SceneParserTest, ShaderParamsOfEveryType) {
  SceneDesc s = parse(R"({
    "lights": [{"name": "l1", "type": "point"}, {"name": "l2", "type": "directional"}],
    "shaders": [
      {"name": "other", "type": "test_every_type"},
      {"name": "n", "type": "test_every_type", "params": {
        "color": [0.1, 0.2, 0.3, 0.4], "scalar": 2.5, "integer": -4, "boolean": true,
        "vector": [1, 2, 3], "matrix": [1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16],
        "input": "other", "lights": ["l2", "l1"], "colors": [[1, 0, 0], [0, 1, 0, 0.5]],
        "file": "assets/wood.jpg", "colorspace": "sRGB - Texture"}},
      {"name": "c", "type": "test_every_type", "params": {
        "color": {"connect": "other"}, "scalar": {"connect": "n"}, "vector": {"connect": "n"},
        "integer": 2.0}}
    ]})");
  const auto& p = s.shaders[1].params;
  ASSERT_EQ(p.size(), 11u);
  expectColor(p.at("color").value.color, 0.1f, 0.2f, 0.3f, 0.4f);
  EXPECT_EQ(p.at("color").value.type, ParamType::Color);
  EXPECT_TRUE(p.at("color").connection.empty());
  EXPECT_FLOAT_EQ(p.at("scalar").value.scalar, 2.5f);
  EXPECT_EQ(p.at("integer").value.integer, -4);
  EXPECT_TRUE(p.at("boolean").value.boolean);
  expectNear(p.at("vector").value.vector, Vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(p.at("matrix").value.matrix[0][1], 2.f);
  EXPECT_FLOAT_EQ(p.at("matrix").value.matrix[3][0], 13.f);
  EXPECT_EQ(p.at("input").connection, "other");
  EXPECT_EQ(p.at("input").value.shader, "other");
  EXPECT_EQ(p.at("lights").value.lights, (std::vector<std::string>{"l2", "l1"}));
  ASSERT_EQ(p.at("colors").value.colors.size(), 2u);
  expectColor(p.at("colors").value.colors[1], 0, 1, 0, 0.5f);
  EXPECT_EQ(p.at("file").value.string, path("assets/wood.jpg"));
  EXPECT_EQ(p.at("colorspace").value.string, "sRGB - Texture");

  const auto& c = s.shaders[2].params;
  EXPECT_EQ(c.at("color").connection, "other");
  EXPECT_EQ(c.at("color").value.type, ParamType::Color);
  EXPECT_EQ(c.at("scalar").connection, "n");
  EXPECT_EQ(c.at("vector").connection, "n");
  EXPECT_EQ(c.at("integer").value.integer, 2);  // integral written as a float
  EXPECT_TRUE(s.shaders[0].params.empty());     // defaults stay in the table
}

TEST_F(SceneParserTest, ChoicesAndRangesComeFromTheTable) {
  SceneDesc s = parse(R"({"shaders": [{"name": "n", "type": "test_constrained",
    "params": {"wrap": "mirror", "samples": 64, "weight": 0}}]})");
  EXPECT_EQ(s.shaders[0].params.at("wrap").value.string, "mirror");
  EXPECT_EQ(s.shaders[0].params.at("samples").value.integer, 64);

  struct Case {
    std::string params, jsonPath, fragment;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"wrap": "mirorr"})", "/shaders/0/params/wrap",
            "unknown value \"mirorr\" (did you mean \"mirror\"?); expected one of: clamp, "
            "mirror"},
           {R"({"samples": 0})", "/shaders/0/params/samples", "samples 0 is not in [1, 64]"},
           {R"({"samples": 65})", "/shaders/0/params/samples", "samples 65 is not in [1, 64]"},
           {R"({"weight": 1.5})", "/shaders/0/params/weight", "weight 1.5 is not in [0, 1]"},
       }) {
    const std::string scene =
        R"({"shaders": [{"name": "n", "type": "test_constrained", "params": )" + c.params + "}]}";
    InputError e = parseError(scene);
    EXPECT_EQ(e.where().jsonPath, c.jsonPath) << c.params;
    EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos)
        << c.params << " gave: " << e.what();
  }
  // The same table check guards inputs that do not come from a scene file.
  std::vector<Input> inputs = literalInputs(kConstrained.params, {});
  inputs[1].value.integer = 0;
  try {
    ShaderInputs("node", kConstrained.params, inputs);
    FAIL() << "samples 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "shader 'node': samples 0 is not in [1, 64]");
  }
}

TEST_F(SceneParserTest, FileParametersMustNameAnExistingFile) {
  InputError e = parseError(R"({"shaders": [{"name": "n", "type": "test_every_type",
    "params": {"file": "assets/missing.png"}}]})");
  EXPECT_EQ(e.where().jsonPath, "/shaders/0/params/file");
  EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  // Only the file type is checked: another string parameter may name anything.
  SceneDesc s = parse(R"({"shaders": [{"name": "n", "type": "test_every_type",
    "params": {"colorspace": "assets/missing.png"}}]})");
  EXPECT_EQ(s.shaders[0].params.at("colorspace").value.string, "assets/missing.png");
}

TEST_F(SceneParserTest, OverridesApplyBeforeParsing) {
  const std::string scene = R"({
    "options": {"samples": 4},
    "lights": [{"name": "key", "type": "point"}, {"name": "fill", "type": "point"}],
    "shaders": [{"name": "phong1", "type": "mib_illum_phong", "params": {"exponent": 10}}]
  })";
  SceneDesc s = parse(scene, {"options.samples=16", "camera.fov=30", "outputs.compression=dwaa",
                              "shaders.phong1.params.exponent=50", "lights.1.intensity=2.5",
                              "lights.key.color=[1, 0, 0]", "options.final_gather.enabled=true",
                              "options.samples=25"});
  EXPECT_EQ(s.options.samples, 25);  // the later override wins
  EXPECT_FLOAT_EQ(s.camera.fovDegrees, 30.f);
  EXPECT_EQ(s.outputs.write.compression, "dwaa");  // not JSON: taken as a string
  EXPECT_FLOAT_EQ(s.shaders[0].params.at("exponent").value.scalar, 50.f);
  EXPECT_FLOAT_EQ(s.lights[1].params.at("intensity").value.scalar, 2.5f);
  expectColor(s.lights[0].params.at("color").value.color, 1, 0, 0, 1);
  EXPECT_TRUE(s.options.finalGather.enabled);
  EXPECT_EQ(s.shaders[0].params.at("exponent").where.file,
            "--set shaders.phong1.params.exponent=50");
}

TEST_F(SceneParserTest, BadOverridesNameTheOverride) {
  const std::string scene = R"({"options": {"samples": 4},
    "shaders": [{"name": "phong1", "type": "mib_illum_phong"}]})";
  struct Case {
    std::string assignment, fragment;
  };
  for (const Case& c : std::vector<Case>{
           {"shaders.phong2.params.exponent=1",
            "no item named \"phong2\" in \"shaders\" (did you mean \"phong1\"?)"},
           {"options.smaples=4", "unknown key \"smaples\" in options (did you mean \"samples\"?)"},
           {"options.samples.x=1", "\"options.samples\" is a number, it has no member \"x\""},
           {"shaders.3.type=x", "\"shaders\" has 1 items, no index 3"},
           {"options.samples=-2", "samples must be at least 1, got -2"},
           {"options.samples", "expected KEY=VALUE"},
           {"options..samples=2", "empty segment"},
           {"shaders.phong1.params.exponnet=2", "unknown key \"exponnet\" in the parameters of"},
       }) {
    InputError e = parseError(scene, {c.assignment});
    EXPECT_EQ(e.where().file, "--set " + c.assignment);
    EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos)
        << c.assignment << " gave: " << e.what();
  }
}

// One sentence for every unknown key, each section with its did-you-mean.
TEST_F(SceneParserTest, UnknownKeysAreOneSentenceWithDidYouMean) {
  struct Case {
    std::string scene, message;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"camera": {"fvo": 30}})",
            "at /camera/fvo: unknown key \"fvo\" in the camera (did you mean \"fov\"?)"},
           {R"({"objects": [{"name": "q", "type": "quad", "szie": [1, 1]}]})",
            "at /objects/0/szie: unknown key \"szie\" in an object (did you mean \"size\"?)"},
           // A key of another object type is a candidate too, then "does not apply".
           {R"({"objects": [{"name": "q", "type": "quad", "radus": 1}]})",
            "at /objects/0/radus: unknown key \"radus\" in an object (did you mean \"radius\"?)"},
           {R"({"lights": [{"name": "k", "type": "point", "intensty": 2}]})",
            "at /lights/0/intensty: unknown key \"intensty\" in a light (did you mean "
            "\"intensity\"?)"},
           {R"({"shaders": [{"name": "p", "type": "mib_illum_phong", "params": {"difuse": 1}}]})",
            "at /shaders/0/params/difuse: unknown key \"difuse\" in the parameters of "
            "mib_illum_phong (did you mean \"diffuse\"?)"},
           {R"({"instances": [{"name": "i", "object": "o", "transfrom": {}}],
                "objects": [{"name": "o", "type": "sphere"}]})",
            "at /instances/0/transfrom: unknown key \"transfrom\" in an instance (did you mean "
            "\"transform\"?)"},
           {R"({"outputs": {"zzzz": 1}})",
            // The list is the keys read, in reading order; its start is enough to pin the
            // wording without pinning every output option.
            "at /outputs/zzzz: unknown key \"zzzz\" in outputs (valid keys: exr, preview, "},
           // A required key misspelt: the typo is named, not the missing key.
           {R"({"materials": [{"name": "m", "surfce": "p"}]})",
            "at /materials/0/surfce: unknown key \"surfce\" in a material (did you mean "
            "\"surface\"?)"},
       }) {
    const std::string message = parseError(c.scene).what();
    EXPECT_NE(message.find(c.message), std::string::npos) << c.scene << " gave: " << message;
  }
}

TEST_F(SceneParserTest, ErrorsCarryLineColumnAndPath) {
  InputError unknownKey =
      parseError("{\n  \"options\": {\n    \"width\": 10,\n    \"smaples\": 4\n  }\n}");
  EXPECT_EQ(unknownKey.where().jsonPath, "/options/smaples");
  EXPECT_EQ(unknownKey.where().line, 4);
  EXPECT_EQ(unknownKey.where().column, 5);
  EXPECT_NE(std::string(unknownKey.what()).find("test.json:4:5: at /options/smaples"),
            std::string::npos);

  // Brackets and comments inside strings do not confuse the position index.
  InputError nested = parseError(R"({"shaders": [
    {"name": "a{[/*", "type": "mib_illum_phong"}, // "}]
    {"name": "b", "type": "mib_illum_phong",
     "params": {"mode": 1, /* ] */ "exponent": "x"}}]})");
  EXPECT_EQ(nested.where().jsonPath, "/shaders/1/params/exponent");
  EXPECT_EQ(nested.where().line, 4);
  EXPECT_EQ(nested.where().column, 36);

  // Non-ASCII text counts one column per character.
  InputError utf8 = parseError("{\"lights\": [{\"name\": \"\xc3\xa9t\xc3\xa9\", \"tpye\": 1}]}");
  EXPECT_EQ(utf8.where().column, 29);

  InputError syntax = parseError("{\n  \"options\": {\"width\": 10,}\n}");
  EXPECT_EQ(syntax.where().line, 2);
  EXPECT_EQ(syntax.where().column, 27);
  EXPECT_NE(std::string(syntax.what()).find("test.json:2:27: syntax error"), std::string::npos);

  InputError overflow =
      parseError("{\"options\": {\"width\": 10},\n \"camera\": {\"fov\": -1e999}}");
  EXPECT_EQ(overflow.where().jsonPath, "/camera/fov");
  EXPECT_EQ(overflow.where().line, 2);
  EXPECT_EQ(overflow.where().column, 20);
}

TEST_F(SceneParserTest, ConnectionCycleNamesThePath) {
  InputError e = parseError(R"({"shaders": [
    {"name": "a", "type": "test_every_type", "params": {"input": "b"}},
    {"name": "b", "type": "test_every_type", "params": {"color": {"connect": "c"}}},
    {"name": "c", "type": "test_every_type", "params": {"scalar": {"connect": "a"}}}]})");
  EXPECT_NE(std::string(e.what()).find("connection cycle: a -> b -> c -> a"), std::string::npos)
      << e.what();
  EXPECT_EQ(e.where().jsonPath, "/shaders/2/params/scalar");

  InputError self = parseError(R"({"shaders": [
    {"name": "s", "type": "test_every_type", "params": {"input": "s"}}]})");
  EXPECT_NE(std::string(self.what()).find("connection cycle: s -> s"), std::string::npos);
}

TEST_F(SceneParserTest, LoadSceneFileResolvesAgainstItsDirectory) {
  write("assets/scene.json", R"({"objects": [{"name": "t", "type": "mesh", "file": "tri.obj"}]})");
  SceneDesc s = loadSceneFile(path("assets/scene.json"), {}, testShaders(), builtinLights());
  EXPECT_EQ(s.file, path("assets/scene.json"));
  EXPECT_EQ(s.directory, path("assets"));
  EXPECT_EQ(s.objects[0].file, path("assets/tri.obj"));

  try {
    loadSceneFile(path("nope.json"), {}, testShaders(), builtinLights());
    FAIL() << "a missing scene file must throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path("nope.json"));
  }
}

// The example in docs/scene-format.md must stay a valid scene.
TEST(SceneFormatDoc, FullExampleParses) {
  const fs::path root(PASSFORGE_SOURCE_DIR);
  std::ifstream in(root / "docs/scene-format.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  size_t begin = text.find("```json", text.find("## Full example"));
  ASSERT_NE(begin, std::string::npos);
  begin += 7;
  const std::string example = text.substr(begin, text.find("```", begin) - begin);
  SceneDesc s =
      parseSceneText(example, "scene-format.md", root.string(), {}, testShaders(), builtinLights());
  EXPECT_EQ(s.options.width, 960);
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.shaders.size(), 3u);
  EXPECT_EQ(s.shaders[2].params.at("ambient").connection, "ao");
  EXPECT_EQ(s.instances.size(), 3u);
  EXPECT_EQ(s.outputs.lightGroups, (std::vector<std::string>{"key", "rim"}));
}

TEST(ClosestMatch, SuggestsOnlyCloseNames) {
  EXPECT_EQ(closestMatch("smaples", {"width", "samples", "shadows"}), "samples");
  EXPECT_EQ(closestMatch("Camera", {"camera", "lights"}), "camera");
  EXPECT_EQ(closestMatch("xyz", {"camera", "lights"}), "");
}

// ---- the bad-scene corpus -------------------------------------------------------------------

struct CorpusCase {
  std::string file;
  std::string expect;        // a fragment of the message
  int line = 0, column = 0;  // from an optional "// at: L:C" second line
};

std::vector<CorpusCase> corpusCases() {
  std::vector<CorpusCase> cases;
  for (const auto& entry :
       fs::directory_iterator(fs::path(PASSFORGE_SOURCE_DIR) / "tests/bad_scenes")) {
    if (entry.path().extension() != ".json") continue;
    CorpusCase c;
    c.file = entry.path().string();
    std::ifstream in(entry.path());
    std::string first, second;
    std::getline(in, first);
    std::getline(in, second);
    const std::string expectTag = "// expect: ", atTag = "// at: ";
    if (first.rfind(expectTag, 0) == 0) c.expect = first.substr(expectTag.size());
    if (second.rfind(atTag, 0) == 0)
      std::sscanf(second.c_str() + atTag.size(), "%d:%d", &c.line, &c.column);
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(),
            [](const CorpusCase& a, const CorpusCase& b) { return a.file < b.file; });
  return cases;
}

void PrintTo(const CorpusCase& c, std::ostream* os) {
  *os << c.file;
}

class BadScene : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(BadScene, FailsWithTheExpectedMessage) {
  const CorpusCase& c = GetParam();
  ASSERT_FALSE(c.expect.empty()) << c.file << " must start with \"// expect: <fragment>\"";
  try {
    loadSceneFile(c.file, {}, corpusShaders(), builtinLights());
    FAIL() << c.file << " parsed without error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos)
        << "expected \"" << c.expect << "\" in: " << e.what();
    EXPECT_EQ(e.where().file, c.file);
    if (c.line > 0) {
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_EQ(e.where().column, c.column) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(corpusCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) {
                           std::string name = fs::path(info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(BadSceneCorpus, HasAtLeastThirtyCases) {
  EXPECT_GE(corpusCases().size(), 30u);
}

}  // namespace
}  // namespace pf
