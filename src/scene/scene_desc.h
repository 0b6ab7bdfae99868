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
#include "io/exr_writer.h"
#include "io/image_types.h"
#include "shading/param.h"

namespace pf {

struct FinalGatherDesc {
  bool enabled = false;
  int rays = 64;
  float maxDistance = 0.f;  // 0 = unbounded
};

// The frames of a shot, `options.frames`; a still renders `start`.
struct FrameRangeDesc {
  int start = 1, end = 1, step = 1;
  bool endGiven = false;  // only `start`: the frame of a still render
};

// `options.motion_blur`: the shutter, in frames relative to the frame.
struct MotionBlurDesc {
  bool enabled = false;
  float shutterOpen = -0.25f, shutterClose = 0.25f;
  int steps = 3;  // transform samples over the shutter (Embree time steps)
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
  FrameRangeDesc frames;
  float fps = 24.f;
  MotionBlurDesc motionBlur;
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

// A light: its name, its type (a row of the light registry, shading/light_type.h)
// and the values written for the keys of that type's table; the others keep
// their defaults from the table.
struct LightDesc {
  std::string name;
  std::string type;                            // point, spot, directional, rect, disc, sphere, user
  std::map<std::string, ParamBinding> params;  // only those given
  SourceLocation where;

  // For lights built in code (tests, benches): the value of `key`, as the
  // parser would store it; the table checks it when the light is built.
  LightDesc& set(const std::string& key, ParamValue value) {
    params[key].value = std::move(value);
    return *this;
  }
  // The light-group name ("" = none), the `group` key.
  std::string group() const {
    auto it = params.find("group");
    return it == params.end() ? std::string() : it->second.value.string;
  }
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
  std::string type;             // mesh, gltf, sphere, quad, box
  std::string file;             // mesh, gltf: the file, resolved against the scene's directory
  std::string gltfMesh;         // gltf: one mesh by name; "" = the file's scene, flattened
  float radius = 1.f;           // sphere
  Vec2 size{1.f, 1.f};          // quad: extent in X and Z, facing +Y
  Vec3 boxSize{1.f, 1.f, 1.f};  // box
  SourceLocation where;
};

struct InstanceDesc {
  std::string name;
  std::string object;
  std::string asset;     // Cryptomatte asset name; "" = the object's name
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
  ExrWriteOptions write;                 // compression, multipart (io/exr_writer.h)
  std::vector<std::string> lightGroups;  // explicit; else every group named by a light
  int cryptoDepth = 6;                   // ranks per Cryptomatte pass
  SourceLocation where;
};

struct SceneDesc {
  std::string file;       // the scene file path
  std::string directory;  // for resolving relative paths
  double frame = 1.0;     // the frame the animated values were evaluated at
  // A hash of the evaluated scene text (with --set overrides) at this frame, as 16 hex
  // digits: files rendered from the same scene and frame carry the same one.
  std::string sceneHash;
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
