// Tests of the glTF reader: node transforms, attributes, cameras, lights and materials read
// from files built here, the scene document made of them, and hostile files.
#include "scene/gltf_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <regex>

#include "core/error.h"
#include "scene/gltf_json.h"
#include "scene/gltf_scene.h"
#include "support/gltf_builder.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

using nlohmann::json;

constexpr float kEps = 1e-5f;

void expectNear(const Vec3& a, const Vec3& b, float eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// One triangle (0,0,0) (1,0,0) (0,1,0) facing +Z with uvs, under a parent translated by
// (1, 2, 3) and a child rotated +90 degrees about Y and scaled by 2.
test::GltfBuilder hierarchy() {
  test::GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.floats({0, 0, 1, 0, 0, 0.25f}, "VEC2");
  const int tan = b.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  b.mesh("tri", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"TANGENT", tan}},
         b.indices({0, 1, 2}));
  const float s = std::sqrt(0.5f);
  const int child =
      b.node({{"name", "child"}, {"mesh", 0}, {"rotation", {0, s, 0, s}}, {"scale", {2, 2, 2}}});
  const int root = b.node({{"name", "root"}, {"translation", {1, 2, 3}}, {"children", {child}}});
  b.scene({root});
  return b;
}

TEST(GltfFile, NodeTransformsApplyScaleThenRotationThenTheParent) {
  test::TempDir dir("pf-gltf-");
  GltfFile file(hierarchy().writeGltf(dir.path().string(), "h"));
  ASSERT_EQ(file.meshNodes().size(), 1u);
  EXPECT_EQ(file.meshNodes()[0].name, "child");
  const TriangleMesh flat = file.flattened();
  ASSERT_EQ(flat.positions.size(), 3u);
  // p -> 2p -> rotate +90 about Y ((x, y, z) -> (z, y, -x)) -> + (1, 2, 3).
  expectNear(flat.positions[0], Vec3(1, 2, 3));
  expectNear(flat.positions[1], Vec3(1, 2, 1));
  expectNear(flat.positions[2], Vec3(1, 4, 3));
  expectNear(transformPoint(file.meshNodes()[0].objectToWorld, Vec3(1, 0, 0)), Vec3(1, 2, 1));
  // The normal +Z turns to +X (and stays unit length under the scale); the tangent +X to -Z.
  ASSERT_EQ(flat.normals.size(), 3u);
  expectNear(flat.normals[0], Vec3(1, 0, 0));
  ASSERT_EQ(flat.tangents.size(), 3u);
  expectNear(normalize(flat.tangents[1]), Vec3(0, 0, -1));
  // glTF's v runs down the image, passforge's up.
  ASSERT_EQ(flat.uvs.size(), 3u);
  EXPECT_FLOAT_EQ(flat.uvs[0].y, 1.f);
  EXPECT_FLOAT_EQ(flat.uvs[2].y, 0.75f);
  // mesh() is the mesh in its own space.
  const TriangleMesh own = file.mesh(file.findMesh("tri"));
  expectNear(own.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(file.findMesh("nope"), -1);
}

TEST(GltfFile, ReadsTheCameraAndThePunctualLights) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["cameras"] = {{{"type", "perspective"},
                       {"perspective", {{"yfov", 0.5}, {"aspectRatio", 2.0}, {"znear", 0.1}}}}};
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 683}},
      {{"type", "spot"},
       {"intensity", 100},
       {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}},
      {{"type", "directional"}, {"intensity", 2}}};
  const float s = std::sqrt(0.5f);
  const int cam = b.node({{"name", "cam"}, {"camera", 0}, {"translation", {0, 0, 5}}});
  b.node({{"name", "bulb"},
          {"translation", {1, 2, 3}},
          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.node({{"name", "cone"},
          {"translation", {0, 4, 0}},
          {"rotation", {-s, 0, 0, s}},
          {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  b.scene({cam, cam + 1, cam + 2, cam + 3});  // the mesh hierarchy is not in the scene
  GltfFile file(b.writeGltf(dir.path().string(), "cl"));

  ASSERT_EQ(file.cameras().size(), 1u);
  const GltfCamera& c = file.cameras()[0];
  EXPECT_EQ(c.name, "cam");
  EXPECT_NEAR(c.yfovDegrees, 0.5 * 180.0 / M_PI, 1e-4);
  EXPECT_FLOAT_EQ(c.aspectRatio, 2.f);
  expectNear(transformPoint(c.cameraToWorld, Vec3(0.f)), Vec3(0, 0, 5));

  ASSERT_EQ(file.lights().size(), 3u);
  const GltfLight& point = file.lights()[0];
  EXPECT_EQ(point.name, "bulb");  // the node's name
  EXPECT_EQ(point.type, "point");
  EXPECT_FLOAT_EQ(point.intensity, 683.f);
  EXPECT_FLOAT_EQ(point.color.g, 0.5f);
  expectNear(point.position, Vec3(1, 2, 3));
  const GltfLight& spot = file.lights()[1];
  // -90 degrees about X turns the light's -Z to -Y: it shines down.
  expectNear(spot.direction, Vec3(0, -1, 0));
  EXPECT_NEAR(spot.outerConeDegrees, 0.4 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(file.lights()[2].name, "light2");
  expectNear(file.lights()[2].direction, Vec3(0, 0, -1));

  // As a scene: photometric units over 683 lm/W, inverse-square, the spot's full cone.
  const json scene = gltfSceneDocument(file, "dir/cl.gltf");
  EXPECT_EQ(scene["options"]["width"], 640);
  EXPECT_EQ(scene["options"]["height"], 320);
  EXPECT_NEAR(scene["camera"]["fov"].get<double>(), 0.5 * 180.0 / M_PI, 1e-4);
  const json& lights = scene["lights"];
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_DOUBLE_EQ(lights[0]["intensity"].get<double>(), 1.0);
  EXPECT_EQ(lights[0]["falloff"], "inverse_square");
  EXPECT_NEAR(lights[1]["cone"].get<double>(), 2 * 0.4 * 180.0 / M_PI, 1e-4);
  EXPECT_NEAR(lights[1]["penumbra"].get<double>(), 0.2 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(lights[2]["type"], "directional");
  EXPECT_EQ(scene["outputs"]["exr"], "cl.exr");
  EXPECT_TRUE(scene["instances"].empty());  // the mesh node is not in the scene
}

TEST(GltfFile, ReadsPbrMaterialsWithTheirExtensions) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["materials"] = {{{"name", "paint"},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {0.5, 0.25, 0.125, 1}},
                           {"metallicFactor", 0.25},
                           {"roughnessFactor", 0.5}}},
                         {"emissiveFactor", {1, 0.5, 0}},
                         {"extensions",
                          {{"KHR_materials_specular",
                            {{"specularFactor", 0.5}, {"specularColorFactor", {1, 0.5, 0.25}}}},
                           {"KHR_materials_ior", {{"ior", 1.33}}},
                           {"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}},
                        {{"name", "paint"}}};  // a second of the same name, all defaults
  b.doc["meshes"][0]["primitives"][0]["material"] = 1;
  GltfFile file(b.writeGltf(dir.path().string(), "m"));
  const TriangleMesh m = file.flattened();
  ASSERT_EQ(m.materials.size(), 2u);
  ASSERT_EQ(m.materialSlots, std::vector<int>({1}));
  const GltfMaterial& g = std::get<GltfMaterial>(m.materials[0]);
  EXPECT_EQ(g.name, "paint");
  EXPECT_FLOAT_EQ(g.baseColor.g, 0.25f);
  EXPECT_FLOAT_EQ(g.metallic, 0.25f);
  EXPECT_FLOAT_EQ(g.roughness, 0.5f);
  EXPECT_FLOAT_EQ(g.specularColor.r, 0.5f);
  EXPECT_FLOAT_EQ(g.specularColor.b, 0.125f);
  EXPECT_FLOAT_EQ(g.ior, 1.33f);
  EXPECT_FLOAT_EQ(g.emission.r, 4.f);
  EXPECT_FLOAT_EQ(g.emission.g, 2.f);
  const GltfMaterial& d = std::get<GltfMaterial>(m.materials[1]);
  EXPECT_EQ(d.name, "paint.2");  // names are unique
  EXPECT_FLOAT_EQ(d.baseColor.r, 1.f);
  EXPECT_FLOAT_EQ(d.metallic, 1.f);  // glTF's defaults
  EXPECT_FLOAT_EQ(d.ior, 1.5f);
  EXPECT_TRUE(d.emission.isBlack());
}

TEST(GltfFile, ReadsStripsFansAndGlbWithAnEmbeddedImage) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
  b.mesh("strip", {{"POSITION", pos}}, -1, 0, 5);
  b.mesh("fan", {{"POSITION", pos}}, b.indices({0, 1, 3, 2}), -1, 6);
  const std::string png("\x89PNG\r\n\x1a\n-not-decoded-here-", 26);
  const int image = b.view(png.data(), png.size());
  b.doc["images"] = {{{"bufferView", image}, {"mimeType", "image/png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.node({{"mesh", 0}});
  b.node({{"mesh", 1}});
  b.scene({0, 1});
  GltfFile file(b.writeGlb(dir.path().string(), "sf"));
  const TriangleMesh strip = file.mesh(0);
  // A strip keeps every triangle's winding: (0 1 2), (2 1 3).
  EXPECT_EQ(strip.indices, std::vector<uint32_t>({0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(file.mesh(1).indices, std::vector<uint32_t>({0, 1, 3, 0, 3, 2}));
  const GltfMaterial& g = std::get<GltfMaterial>(strip.materials[0]);
  ASSERT_TRUE(g.baseColorTexture.bytes);
  EXPECT_EQ(*g.baseColorTexture.bytes, png);
  EXPECT_EQ(g.baseColorTexture.extension, ".png");
  EXPECT_EQ(file.meshNames(), std::vector<std::string>({"strip", "fan"}));
  Vec3 lo, hi;
  ASSERT_TRUE(file.bounds(lo, hi));
  expectNear(hi, Vec3(1, 1, 0));
}

// The message of the InputError reading the file `edit` makes of a valid one throws.
template <typename Edit>
std::string errorOf(Edit edit) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  edit(b, dir);
  try {
    GltfFile file(b.writeGltf(dir.path().string(), "bad"));
    file.flattened();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GltfFile, RefusesHostileFilesNamingWhatIsWrong) {
  using B = test::GltfBuilder;
  using D = test::TempDir;
  EXPECT_NE(
      errorOf([](B& b, D&) { b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; })
          .find("at /meshes/0/primitives/0/attributes/POSITION: invalid glTF: index 99 is not "
                "in `accessors`, which has 5 items"),
      std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["bufferViews"][0]["byteLength"] = 1u << 30; })
                .find("at /bufferViews/0/byteLength: invalid glTF: mesh 0 primitive 0 POSITION "
                      "(accessor 0): buffer view 0 runs past the end of buffer 0"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["accessors"][0]["count"] = 1000000; })
                .find("at /accessors/0/count: invalid glTF: mesh 0 primitive 0 POSITION (accessor "
                      "0): 1000000 elements run past the end of buffer view 0"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["nodes"][0]["children"] = {1}; }).find("reached twice"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["children"] = {1};
            }).find("at /nodes/1/children/0: invalid glTF: node 1 is reached twice"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["children"] = {7};
            }).find("at /nodes/1/children/0: invalid glTF: index 7 is not in `nodes`"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["meshes"][0]["primitives"][0]["indices"] = b.indices({0, 1, 40000});
            })
                .find("at /accessors/5: invalid glTF: mesh 0 primitive 0: index 40000 is outside "
                      "its 3 vertices"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["accessors"][0]["sparse"] = {
                  {"count", 1},
                  {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                  {"values", {{"bufferView", 0}}}};
            })
                .find("at /accessors/0/sparse: invalid glTF: mesh 0 primitive 0 POSITION (accessor "
                      "0): sparse accessors are not supported"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; })
                .find("at /extensionsRequired/0: invalid glTF: it requires extension "
                      "KHR_draco_mesh_compression"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["meshes"][0]["primitives"][0]["material"] = 3; })
                .find("at /meshes/0/primitives/0/material: invalid glTF: index 3 is not in "
                      "`materials`, which has 0 items"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["rotation"] = {0, 0, 0, 0};
            }).find("at /nodes/1/rotation: invalid glTF: its rotation quaternion is zero"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["translation"] = {1e300, 0, 0};
            }).find("at /nodes/1/translation/0: invalid glTF: 1e+300 is out of float range"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][0]["scale"] = {3e38, 3e38, 3e38};
              b.doc["nodes"][1]["translation"] = {3e38, 3e38, 3e38};
            })
                .find("at /nodes/0: invalid glTF: mesh 0 primitive 0: vertex 2 is not finite in "
                      "world space"),
            std::string::npos);
  // A buffer that is a device is never read (it would never end).
  const std::string device = errorOf([](B&, D& dir) {
    std::filesystem::remove(dir.file("bad.bin"));
    std::filesystem::create_symlink("/dev/zero", dir.file("bad.bin"));
  });
  EXPECT_NE(device.find("bad.bin : cannot read the glTF file: it is a character device"),
            std::string::npos)
      << device;
  // Not glTF at all, and a file that is not there.
  test::TempDir dir("pf-gltf-");
  std::ofstream(dir.file("junk.glb")) << "glTF\x02\x00\x00\x00 truncated";
  EXPECT_THROW(GltfFile(dir.file("junk.glb")), InputError);
  EXPECT_THROW(GltfFile(dir.file("missing.gltf")), InputError);
}

// The error `edit` makes, with the file's name and line:column removed ("bad.gltf:12:5: at
// /x: ..." becomes "at /x: ..."), and whether a line:column was there.
std::string locatedErrorOf(const std::function<void(test::GltfBuilder&)>& edit,
                           bool* located = nullptr) {
  const std::string e = errorOf([&](test::GltfBuilder& b, test::TempDir&) { edit(b); });
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(e, r, std::regex("bad\\.gltf(:[0-9]+:[0-9]+)?: (at .*)"));
    return r;
  }();
  if (m.empty()) return e;
  if (located) *located = m[1].matched;
  return m[2];
}

TEST(GltfFile, WronglyTypedValuesAreErrorsAtTheirGltfPointer) {
  using B = test::GltfBuilder;
  struct Case {
    std::function<void(B&)> edit;
    std::string error;
  };
  const std::vector<Case> cases = {
      {[](B& b) {
         b.doc["materials"] = {
             {{"pbrMetallicRoughness",
               {{"baseColorFactor", {"a", nullptr, json::object(), json::array()}}}}}};
       },
       "at /materials/0/pbrMetallicRoughness/baseColorFactor/0: invalid glTF: expected a number, "
       "got \"a\""},
      {[](B& b) {
         b.doc["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", "1"}}}}};
       },
       "at /materials/0/pbrMetallicRoughness/metallicFactor: invalid glTF: expected a number, got "
       "\"1\""},
      {[](B& b) {
         b.doc["materials"] = {{{"emissiveFactor", {1, 1}}}};
       },
       "at /materials/0/emissiveFactor: invalid glTF: expected 3 numbers, got 2"},
      {[](B& b) {
         b.doc["materials"] = {{{"extensions", {{"KHR_materials_ior", {{"ior", "1.5"}}}}}}};
       },
       "at /materials/0/extensions/KHR_materials_ior/ior: invalid glTF: expected a number"},
      {[](B& b) { b.doc["bufferViews"][0]["byteOffset"] = -4; },
       "at /bufferViews/0/byteOffset: invalid glTF: -4 is negative, expected at least 0"},
      {[](B& b) { b.doc["accessors"][1]["byteOffset"] = -4; },
       "at /accessors/1/byteOffset: invalid glTF: -4 is negative, expected at least 0"},
      {[](B& b) { b.doc["scene"] = 3; },
       "at /scene: invalid glTF: index 3 is not in `scenes`, which has 1 item"},
      {[](B& b) { b.doc["asset"]["version"] = "7.0"; },
       "at /asset/version: invalid glTF: glTF version \"7.0\" is not 2.x"},
      {[](B& b) { b.doc["asset"]["minVersion"] = "3.0"; },
       "at /asset/minVersion: invalid glTF: minimum glTF version \"3.0\" is not 2.x"},
      {[](B& b) { b.doc["asset"]["version"] = 2; },
       "at /asset/version: invalid glTF: expected a string, got 2"},
      {[](B& b) {
         b.doc["nodes"][0]["scale"] = {"x", 1, 1};
       },
       "at /nodes/0/scale/0: invalid glTF: expected a number, got \"x\""},
      {[](B& b) { b.doc["nodes"][1]["matrix"] = std::vector<double>(15, 0.0); },
       "at /nodes/1/matrix: invalid glTF: expected 16 numbers, got 15"},
      {[](B& b) { b.doc["nodes"][1]["children"] = {"0"}; },
       "at /nodes/1/children/0: invalid glTF: expected an index, got \"0\""},
      {[](B& b) { b.doc["nodes"][0]["mesh"] = 0.5; },
       "at /nodes/0/mesh: invalid glTF: expected an index, got 0.5"},
      {[](B& b) { b.doc["meshes"][0]["primitives"][0]["indices"] = -1; },
       "at /meshes/0/primitives/0/indices: invalid glTF: index -1 is not in `accessors`"},
      {[](B& b) {
         b.doc["cameras"] = {
             {{"type", "perspective"},
              {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", "wide"}}}}};
       },
       "at /cameras/0/perspective/aspectRatio: invalid glTF: expected a number, got \"wide\""},
      {[](B& b) {
         b.doc["cameras"] = {
             {{"type", "perspective"},
              {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", -2}}}}};
       },
       "at /cameras/0/perspective/aspectRatio: invalid glTF: the aspect ratio -2 is not > 0"},
      {[](B& b) {
         b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
             {{"type", "point"}, {"color", {1, "x", 1}}}};
       },
       "at /extensions/KHR_lights_punctual/lights/0/color/1: invalid glTF: expected a number"},
      {[](B& b) {
         b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
         b.doc["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = "0";
       },
       "at /nodes/1/extensions/KHR_lights_punctual/light: invalid glTF: expected an integer"},
      {[](B& b) {
         b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "spot"}}};
       },
       "at /extensions/KHR_lights_punctual/lights/0: invalid glTF: a spot light needs `spot`"},
      {[](B& b) {  // was refused later by the texture cache, naming no value of the file
         b.doc["images"] = {{{"uri", "missing.png"}}};
         b.doc["textures"] = {{{"source", 0}}};
         b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
       },
       "at /images/0/uri: invalid glTF: the image file \""},
      {[](B& b) {
         b.doc["images"] = {{{"mimeType", "image/png"}}};
       },
       "at /images/0: invalid glTF: an image needs a `uri` or a `bufferView`"},
  };
  for (const Case& c : cases) {
    bool located = false;
    const std::string e = locatedErrorOf(c.edit, &located);
    EXPECT_EQ(e.rfind(c.error, 0), 0u) << e;
    EXPECT_TRUE(located) << e;  // with the line:column of the .gltf
  }
}

TEST(GltfFile, SingularTransformsAreErrorsAtTheValueThatMakesThem) {
  // The mesh node's own scale, a parent's scale above a camera, a matrix of determinant 0.
  EXPECT_EQ(locatedErrorOf([](test::GltfBuilder& b) {
              b.doc["nodes"][0]["scale"] = {2, 0, 2};
            }),
            "at /nodes/0/scale/1: invalid glTF: the transform is singular (a zero scale?), so the "
            "mesh of node 0 cannot be placed");
  EXPECT_EQ(locatedErrorOf([](test::GltfBuilder& b) {
              b.doc["cameras"] = {
                  {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
              b.doc["nodes"][1]["scale"] = {0, 1, 1};
              b.doc["nodes"][1]["children"] = {0, 2};
              b.doc["nodes"][0].erase("mesh");
              b.node({{"camera", 0}});
            }),
            "at /nodes/1/scale/0: invalid glTF: the transform is singular (a zero scale?), so the "
            "camera of node 2 cannot be placed");
  EXPECT_EQ(locatedErrorOf([](test::GltfBuilder& b) {
              b.doc["nodes"][0] = {{"mesh", 0}, {"matrix", std::vector<double>(16, 0.0)}};
              b.doc["nodes"][0]["matrix"][15] = 1.0;
            }),
            "at /nodes/0/matrix: invalid glTF: the transform is singular (a zero scale?), so the "
            "mesh of node 0 cannot be placed");
}

TEST(GltfFile, OneLineFilesAreLocatedByColumn) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["nodes"][0]["scale"] = {0, 1, 1};
  const std::string path = b.writeGltf(dir.path().string(), "one");
  {  // the builder writes indented JSON; make it one line
    nlohmann::json doc = nlohmann::json::parse(std::ifstream(path));
    std::ofstream(path) << doc.dump();
  }
  try {
    GltfFile file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().jsonPath, "/nodes/0/scale/0");
    EXPECT_EQ(e.where().line, 1);
    EXPECT_GT(e.where().column, 100);  // the node's scale, far into the line
  }
}

TEST(GltfFile, GlbContainerVersionAndVersionsOtherThan2AreRefused) {
  test::TempDir dir("pf-gltf-");
  const std::string path = hierarchy().writeGlb(dir.path().string(), "v1");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[4] = 1;  // the container version
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    GltfFile file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ": invalid glTF: GLB container version 1 (at byte 4); "
                                         "passforge reads version 2 only");
  }
}

TEST(GltfFile, TextThatIsNotJsonIsLocatedLikeASceneFile) {
  test::TempDir dir("pf-gltf-");
  std::ofstream(dir.file("s.gltf")) << "{\"asset\": {\"version\": \"2.0\"},\n \"nodes\": [1, 2,,]}";
  try {
    GltfFile file(dir.file("s.gltf"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 17);
    EXPECT_EQ(e.message().rfind("invalid glTF: invalid JSON: syntax error", 0), 0u) << e.what();
  }
}

TEST(GltfFile, NestingDeeperThanTheJsonLimitIsRefusedBeforeTinygltf) {
  // 100 000 nested arrays in `extras`: tinygltf's recursive conversion overflowed the stack.
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["extras"] = "@";
  std::string text = b.doc.dump();
  text.replace(text.find("\"@\""), 3, std::string(100000, '[') + std::string(100000, ']'));
  std::ofstream(dir.file("deep.gltf")) << text;
  try {
    GltfFile file(dir.file("deep.gltf"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(static_cast<size_t>(e.where().column),
              text.find('[', text.find("extras")) + 256);  // the 256th '[' opens level 257
    EXPECT_EQ(e.message(), "invalid glTF: nesting deeper than 256 levels of arrays and objects");
  }
  // In a .glb, by its byte offset.
  b.doc["extras"] = json::array();
  json* deep = &b.doc["extras"];
  for (int i = 0; i < 300; ++i) deep = &(*deep)[0];
  try {
    GltfFile file(b.writeGlb(dir.path().string(), "deep"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("nesting deeper than 256 levels of arrays and objects (at byte "),
              std::string::npos)
        << e.what();
  }
}

TEST(GltfFile, QuotedDataInMessagesIsCut) {
  // A 5 MiB data URI whose byteLength disagrees: our check names the value, quotes nothing.
  test::GltfBuilder b = hierarchy();
  const std::string zeros = "data:application/octet-stream;base64," + std::string(5 << 20, 'A');
  auto withUri = [&](size_t byteLength, const std::string& uri) {
    test::TempDir dir("pf-gltf-");
    nlohmann::json doc = b.doc;
    doc["buffers"] = {{{"byteLength", byteLength}, {"uri", uri}}};
    std::ofstream(dir.file("u.gltf")) << doc.dump(1);
    try {
      GltfFile file(dir.file("u.gltf"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string length = withUri(100, zeros);
  EXPECT_NE(length.find("at /buffers/0/byteLength: invalid glTF: byteLength 100 differs from the "
                        "3932160 bytes of the buffer's data URI"),
            std::string::npos)
      << length.substr(0, 300);
  EXPECT_LT(length.size(), 300u);
  const std::string text =
      withUri(3932160, "data:application/octet-stream;base64," + std::string(5 << 20, '!'));
  EXPECT_NE(text.find("at /buffers/0/uri: invalid glTF: the data URI is not base64: byte 37 of "
                      "it is \"!\""),
            std::string::npos)
      << text.substr(0, 300);
  // tinygltf's own messages quote the URI whole (a buffer file that is not there): cut.
  const std::string missing = withUri(16, std::string(5 << 20, 'x') + ".bin");
  EXPECT_NE(missing.find("invalid glTF: "), std::string::npos);
  EXPECT_NE(missing.find("bytes more)"), std::string::npos) << missing.substr(0, 300);
  EXPECT_LT(missing.size(), 2000u);
  EXPECT_EQ(cutMessage(std::string(1000, 'x'), 10), "xxxxxxxxxx... (990 bytes more)");
  EXPECT_EQ(cutMessage("\xC3\xA9\xC3\xA9", 3),
            "\xC3\xA9... (2 bytes more)");  // not in a code point
}

TEST(GltfFile, AnAbsurdAspectRatioMakesASmallFrameAndAWarning) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["cameras"] = {{{"type", "perspective"},
                       {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 1e-9}}}}};
  b.node({{"camera", 0}});
  b.doc["scenes"][0]["nodes"].push_back(2);
  GltfFile file(b.writeGltf(dir.path().string(), "a"));
  std::vector<std::string> warnings;
  const json scene = gltfSceneDocument(file, "a.gltf", nullptr, &warnings);
  EXPECT_EQ(scene["options"]["width"], 1);  // was 640 x 16384 (12 s and 1.6 GB to render)
  EXPECT_EQ(scene["options"]["height"], 640);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("a.gltf:"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(": at /cameras/0/perspective/aspectRatio: the camera's aspect ratio "
                             "1e-09 is outside [1/64, 64]; the frame is 1 x 640 pixels"),
            std::string::npos)
      << warnings[0];
  // A portrait frame keeps 640 on its longer side too; no warning within [1/64, 64].
  b.doc["cameras"][0]["perspective"]["aspectRatio"] = 0.5;
  GltfFile portrait(b.writeGltf(dir.path().string(), "p"));
  warnings.clear();
  const json p = gltfSceneDocument(portrait, "p.gltf", nullptr, &warnings);
  EXPECT_EQ(p["options"]["width"], 320);
  EXPECT_EQ(p["options"]["height"], 640);
  EXPECT_TRUE(warnings.empty());
}

TEST(GltfFile, DuplicateNamesAreMadeUniqueInLinearTime) {
  // 40 000 nodes called "cube" (and one "cube.3" first): probing "cube.2", "cube.3", ... from
  // 2 for each was quadratic, over 30 s for 20 000.
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["nodes"] = json::array();
  b.doc["nodes"].push_back({{"name", "cube.3"}, {"mesh", 0}});
  for (int i = 0; i < 40000; ++i) b.doc["nodes"].push_back({{"name", "cube"}, {"mesh", 0}});
  std::vector<int> roots(40001);
  for (int i = 0; i < 40001; ++i) roots[static_cast<size_t>(i)] = i;
  b.scene(roots);
  const auto start = std::chrono::steady_clock::now();
  GltfFile file(b.writeGltf(dir.path().string(), "dup"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<GltfMeshNode>& nodes = file.meshNodes();
  ASSERT_EQ(nodes.size(), 40001u);
  EXPECT_EQ(nodes[0].name, "cube.3");
  EXPECT_EQ(nodes[1].name, "cube");
  EXPECT_EQ(nodes[2].name, "cube.2");
  EXPECT_EQ(nodes[3].name, "cube.4");  // "cube.3" is taken
  EXPECT_EQ(nodes[40000].name, "cube.40001");
  EXPECT_LT(seconds, 30.0);  // generous: about 0.3 s here
}

TEST(GltfFile, TellsGltfPathsByExtension) {
  EXPECT_TRUE(isGltfPath("a/b.glb"));
  EXPECT_TRUE(isGltfPath("B.GLTF"));
  EXPECT_FALSE(isGltfPath("scene.json"));
  EXPECT_FALSE(isGltfPath("gltf"));
}

}  // namespace
}  // namespace pf
