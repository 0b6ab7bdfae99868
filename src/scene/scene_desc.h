// The scene as plain data, straight from the scene file, each part with where
// it came from. Render objects are built from this (scene_builder), never from JSON.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "core/math.h"
#include "io/color_manager.h"
#include "io/image_types.h"
#include "shading/param.h"

namespace pf {

struct FinalGatherDesc {
  bool enabled = false;
  int rays = 64;
  float maxDistance = 0.f;  // 0 = unbounded
};

struct OptionsDesc {
  int width = 640, height = 480;
  int samples = 4;  // camera samples per pixel
  int tileSize = 32;
  bool shadows = true;
  int maxReflectionDepth = 2;  // mental ray's trace depth defaults
  int maxRefractionDepth = 2;
  FinalGatherDesc finalGather;
  ColorSettings color;
  SourceLocation where;
};

struct CameraDesc {
  std::string projection = "perspective";  // or "orthographic"
  Vec3 eye{0.f, 0.f, 5.f}, target{0.f, 0.f, 0.f}, up{0.f, 1.f, 0.f};
  float fovDegrees = 40.f;            // vertical field of view (perspective)
  float orthoHeight = 2.f;            // height of the view (orthographic)
  std::optional<Mat4> cameraToWorld;  // overrides eye/target/up; looks down -Z, Y up
  SourceLocation where;
};

// The environment types: the scene's `environment` section and the
// passforge_environment node (its `type` choices) accept exactly these.
inline const std::vector<std::string>& environmentTypes() {
  static const std::vector<std::string> types{"none", "constant", "latlong"};
  return types;
}

// The scene ("camera") environment, also usable as a shader node.
struct EnvironmentDesc {
  std::string type = "none";  // none, constant, latlong
  Color color{0.f, 0.f, 0.f, 0.f};
  std::string file;        // latlong: lat-long HDR image
  std::string colorSpace;  // "" = the config's file rules
  float intensity = 1.f;
  float rotationDegrees = 0.f;  // about +Y
  SourceLocation where;
};

struct LightDesc {
  std::string name;
  std::string type;  // point, spot, directional, rect, disc, sphere, user
  Color color{1.f, 1.f, 1.f, 1.f};
  float intensity = 1.f;
  Vec3 position{0.f};
  Vec3 direction{0.f, -1.f, 0.f};  // spot, directional, rect/disc facing
  float coneDegrees = 45.f;        // spot: full cone angle
  float penumbraDegrees = 0.f;     // spot: soft edge width inside the cone
  Vec3 uAxis{1.f, 0.f, 0.f};       // rect: edge vectors (full lengths)
  Vec3 vAxis{0.f, 0.f, 1.f};
  float radius = 0.5f;                          // disc, sphere
  int samples = 1;                              // area lights
  std::string falloff = "none";                 // none, inverse_square, linear
  float falloffStart = 0.f, falloffStop = 0.f;  // linear
  bool shadows = true;
  std::string group;   // light group name, "" = none
  std::string shader;  // user lights: a shader node (mib_amb_occlusion)
  SourceLocation where;
};

// A shader parameter as written: a literal, or a connection to another node.
struct ParamBinding {
  ParamValue value;        // literal (type checked against the table)
  std::string connection;  // node name for connected / shader-typed params
  SourceLocation where;
};

struct ShaderDesc {
  std::string name;
  std::string type;                            // e.g. mib_illum_phong
  std::map<std::string, ParamBinding> params;  // only those given; defaults come from the table
  SourceLocation where;
};

struct MaterialDesc {
  std::string name;
  std::string surface;      // shader node name
  std::string environment;  // optional shader node for reflections of this material
  SourceLocation where;
};

struct ObjectDesc {
  std::string name;
  std::string type;             // mesh, sphere, quad, box
  std::string file;             // mesh: OBJ path, resolved against the scene file's directory
  float radius = 1.f;           // sphere
  Vec2 size{1.f, 1.f};          // quad: extent in X and Z, facing +Y
  Vec3 boxSize{1.f, 1.f, 1.f};  // box
  SourceLocation where;
};

struct InstanceDesc {
  std::string name;
  std::string object;
  Mat4 transform;        // object to world
  std::string material;  // "" = the object's own (OBJ/MTL) or the default
  int label = 0;
  std::optional<std::vector<std::string>> lights;  // instance light list
  SourceLocation where;
};

struct OutputDesc {
  std::string exr = "out.exr";  // relative to the working directory
  std::string preview;          // "" = <exr stem>.png; "none" = no preview
  std::vector<std::string> passes{"beauty", "lighting", "data"};  // names or groups
  std::map<std::string, PixelType> pixelTypes;                    // per pass override
  std::string compression = "zip";
  bool multipart = false;
  std::vector<std::string> lightGroups;  // explicit; else every group named by a light
  SourceLocation where;
};

struct SceneDesc {
  std::string file;       // the scene file path
  std::string directory;  // for resolving relative paths
  OptionsDesc options;
  CameraDesc camera;
  EnvironmentDesc environment;
  std::vector<LightDesc> lights;
  std::vector<ShaderDesc> shaders;
  std::vector<MaterialDesc> materials;
  std::vector<ObjectDesc> objects;
  std::vector<InstanceDesc> instances;
  OutputDesc outputs;
};

}  // namespace pf
