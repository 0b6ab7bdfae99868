// Keyframed values in a scene file: found in the JSON, checked where they are written,
// and evaluated at a frame into a plain JSON value, so the rest of the parser reads an
// animated scene one frame at a time exactly as it reads a still one.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/json_source.h"
#include "core/keyframe_curve.h"
#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

// At most this many keys in one scene: each key frame is checked by parsing the scene
// at that frame, so the count bounds the load time of a hostile file.
inline constexpr size_t kMaxSceneKeys = 4096;

// One keyframed value: `{"keys": [[frame, value], ...], "interpolation": ...}`.
struct AnimatedValue {
  std::string pointer;  // where the value is, e.g. /camera/eye
  Interpolation interpolation = Interpolation::Linear;
  std::vector<Key> keys;              // components of each key's value, by frame
  bool number = false;                // a single number (not a one-element array)
  bool matrix = false;                // 16 numbers, interpolated per transform part
  std::vector<TransformParts> parts;  // matrix: each key decomposed
  // The value at `frame` as the JSON the parser reads for a still scene.
  nlohmann::json at(double frame) const;
};

class SceneAnimation {
 public:
  // Every `{"keys": ...}` object of `source`: where it may be (camera view, instance
  // transform parts, and the scalar, color and vector parameters of lights and shader
  // nodes) and what its keys hold are checked here; anything else throws InputError.
  SceneAnimation(const JsonSource& source, const ShaderRegistry& shaders,
                 const LightRegistry& lights);

  bool empty() const { return values_.empty(); }
  const std::vector<AnimatedValue>& values() const { return values_; }
  // Every frame some value has a key at, sorted, without repeats.
  std::vector<double> keyFrames() const;
  // `root` with every animated value replaced by its value at `frame`.
  nlohmann::json evaluate(const nlohmann::json& root, double frame) const;
  // Whether some animated value lies under `pointer` (e.g. "/shaders").
  bool animatesUnder(const std::string& pointer) const;
  // Whether some animated value lies under `pointer` or holds it.
  bool touches(const std::string& pointer) const;

 private:
  std::vector<AnimatedValue> values_;
};

const char* toString(Interpolation mode);

}  // namespace pf
