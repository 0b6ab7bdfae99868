// Keyframed values in a scene file: where they may be, what their keys hold, their
// value at a frame.
#include "scene/scene_animation.h"

#include <fmt/core.h>

#include <algorithm>
#include <functional>
#include <optional>

#include "core/json_object_reader.h"

namespace pf {

using nlohmann::json;

namespace {

const char* const kAnimatable =
    "keys may animate the camera's eye, target, up, fov, ortho_height and matrix; an "
    "instance transform's scale, rotate (or its angle and axis), translate and matrix; and the "
    "scalar, color and vector parameters of lights and shader nodes";

// What the keys of one animated value must hold.
struct KeyShape {
  std::vector<size_t> counts;  // allowed numbers of components (1 = a plain number)
  bool matrix = false;         // 16 numbers, decomposed into transform parts
};

std::vector<std::string> splitPointer(const std::string& pointer) {
  std::vector<std::string> out;
  size_t at = 1;
  while (at <= pointer.size()) {
    size_t next = pointer.find('/', at);
    if (next == std::string::npos) next = pointer.size();
    out.push_back(pointer.substr(at, next - at));
    at = next + 1;
  }
  return out;
}

std::optional<KeyShape> shapeOfParam(const ParamDecl* decl, const JsonNode& node) {
  if (!decl) return std::nullopt;  // an unknown key: the parser names it
  switch (decl->type) {
    case ParamType::Scalar:
      return KeyShape{{1}};
    case ParamType::Color:
      return KeyShape{{3, 4}};
    case ParamType::Vector:
      return KeyShape{{3}};
    default:
      node.fail(
          fmt::format("parameter \"{}\" is of type {}: only scalar, color and vector "
                      "parameters can be animated",
                      decl->name, toString(decl->type)));
  }
}

// The type name of list item `index` of `section`, or "" when it has none (yet).
std::string itemType(const json& root, const std::string& section, const std::string& index) {
  if (!root.contains(section) || !root[section].is_array()) return "";
  const json& list = root[section];
  size_t i = 0;
  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos) return "";
  i = std::stoul(index);
  if (i >= list.size() || !list[i].is_object() || !list[i].contains("type") ||
      !list[i]["type"].is_string())
    return "";
  return list[i]["type"].get<std::string>();
}

class AnimationFinder {
 public:
  AnimationFinder(const JsonSource& source, const ShaderRegistry& shaders,
                  const LightRegistry& lights)
      : source_(source), shaders_(shaders), lights_(lights) {}

  std::vector<AnimatedValue> find() {
    walk(source_.root(), "");
    return std::move(found_);
  }

 private:
  void walk(const json& value, const std::string& pointer) {
    if (value.is_object()) {
      if (value.contains("keys")) {
        found_.push_back(read(JsonNode(source_, value, pointer)));
        return;
      }
      for (const auto& item : value.items())
        walk(item.value(), pointer + "/" + escapeJsonPointer(item.key()));
    } else if (value.is_array()) {
      for (size_t i = 0; i < value.size(); ++i) walk(value[i], pointer + "/" + std::to_string(i));
    }
  }

  KeyShape shapeAt(const JsonNode& node) const {
    const std::vector<std::string> s = splitPointer(node.path());
    auto is = [&](std::initializer_list<const char*> pattern) {
      if (s.size() != pattern.size()) return false;
      size_t k = 0;
      for (const char* p : pattern) {
        if (std::string(p) != "*" && s[k] != p) return false;
        ++k;
      }
      return true;
    };
    std::optional<KeyShape> shape;
    if (is({"camera", "*"})) {
      const std::string& key = s[1];
      if (key == "eye" || key == "target" || key == "up") shape = KeyShape{{3}};
      if (key == "fov" || key == "ortho_height") shape = KeyShape{{1}};
      if (key == "matrix") shape = KeyShape{{16}, true};
    } else if (is({"instances", "*", "transform", "*"})) {
      const std::string& key = s[3];
      if (key == "scale") shape = KeyShape{{1, 3}};
      if (key == "rotate" || key == "translate") shape = KeyShape{{3}};
      if (key == "matrix") shape = KeyShape{{16}, true};
    } else if (is({"instances", "*", "transform", "rotate", "*"})) {
      if (s[4] == "angle") shape = KeyShape{{1}};
      if (s[4] == "axis") shape = KeyShape{{3}};
    } else if (is({"lights", "*", "*"})) {
      if (const LightType* type = lights_.find(itemType(source_.root(), "lights", s[1])))
        shape = shapeOfParam(type->findParam(s[2]), node);
    } else if (is({"shaders", "*", "params", "*"})) {
      if (const ShaderType* type = shaders_.find(itemType(source_.root(), "shaders", s[1])))
        shape = shapeOfParam(type->findParam(s[3]), node);
    }
    if (!shape) node.fail(std::string("this value cannot be animated: ") + kAnimatable);
    return *shape;
  }

  AnimatedValue read(const JsonNode& node) {
    const KeyShape shape = shapeAt(node);
    JsonObjectReader keyframes(node, "keyframes");
    AnimatedValue v;
    v.pointer = node.path();
    v.matrix = shape.matrix;
    std::string mode = "linear";
    keyframes.readChoice("interpolation", mode, {"linear", "step", "smooth"});
    v.interpolation = mode == "step"     ? Interpolation::Step
                      : mode == "smooth" ? Interpolation::Smooth
                                         : Interpolation::Linear;
    JsonNode keys = keyframes.require("keys");
    keyframes.reportUnread();
    keys.expectArray("a list of keys [frame, value]");
    if (keys.size() == 0) keys.fail("the list of keys is empty");
    if (keyCount_ + keys.size() > kMaxSceneKeys)
      keys.fail(fmt::format("too many keys: a scene may have at most {}", kMaxSceneKeys));
    keyCount_ += keys.size();
    for (size_t i = 0; i < keys.size(); ++i) {
      JsonNode key = keys[i];
      if (!key.json().is_array() || key.size() != 2)
        key.fail("expected a key [frame, value], got " + jsonExcerpt(key.json()));
      Key k;
      k.frame = key[0].number();
      if (!v.keys.empty() && k.frame == v.keys.back().frame)
        key[0].fail(fmt::format("a second key at frame {}", k.frame));
      if (!v.keys.empty() && k.frame < v.keys.back().frame)
        key[0].fail(fmt::format("keys out of order: frame {} after frame {}", k.frame,
                                v.keys.back().frame));
      k.value = readValue(key[1], shape, v);
      if (!v.keys.empty() && k.value.size() != v.keys.front().value.size())
        key[1].fail(fmt::format("this key has {} numbers, the first key {}", k.value.size(),
                                v.keys.front().value.size()));
      v.keys.push_back(std::move(k));
    }
    return v;
  }

  std::vector<double> readValue(const JsonNode& value, const KeyShape& shape, AnimatedValue& v) {
    const bool allowsNumber =
        std::find(shape.counts.begin(), shape.counts.end(), size_t{1}) != shape.counts.end();
    std::string expected;
    for (size_t c : shape.counts)
      expected += (expected.empty() ? "" : " or ") +
                  (c == 1 ? std::string("a number") : fmt::format("{} numbers", c));
    if (value.json().is_number() && allowsNumber) {
      v.number = true;
      return {value.number()};
    }
    if (!value.json().is_array() ||
        std::find(shape.counts.begin(), shape.counts.end(), value.size()) == shape.counts.end() ||
        value.size() == 1)
      value.fail("expected " + expected + " as the key's value, got " + jsonExcerpt(value.json()));
    std::vector<double> out;
    for (size_t i = 0; i < value.size(); ++i) out.push_back(value[i].number());
    if (shape.matrix) {
      Mat4 m = value.matrix();
      std::optional<TransformParts> parts = decomposeTransform(m);
      if (!parts)
        value.fail(
            "this matrix is not scale * rotation * translation (it shears, projects or is "
            "singular, or is a column-vector matrix), so it cannot be interpolated: key "
            "scale/rotate/translate instead");
      v.parts.push_back(*parts);
    }
    return out;
  }

  const JsonSource& source_;
  const ShaderRegistry& shaders_;
  const LightRegistry& lights_;
  std::vector<AnimatedValue> found_;
  size_t keyCount_ = 0;
};

}  // namespace

const char* toString(Interpolation mode) {
  switch (mode) {
    case Interpolation::Step:
      return "step";
    case Interpolation::Linear:
      return "linear";
    case Interpolation::Smooth:
      return "smooth";
  }
  return "linear";
}

json AnimatedValue::at(double frame) const {
  if (matrix) {
    std::vector<double> frames;
    for (const Key& k : keys) frames.push_back(k.frame);
    const Mat4 m = composeTransform(evaluateTransformCurve(frames, parts, interpolation, frame));
    json out = json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out.push_back(static_cast<double>(m[r][c]));
    // The last column is exactly (0, 0, 0, 1), whatever the rounding above.
    out[3] = out[7] = out[11] = 0.0;
    out[15] = 1.0;
    return out;
  }
  const std::vector<double> value = evaluateCurve(keys, interpolation, frame);
  if (number) return value.front();
  return json(value);
}

SceneAnimation::SceneAnimation(const JsonSource& source, const ShaderRegistry& shaders,
                               const LightRegistry& lights)
    : values_(AnimationFinder(source, shaders, lights).find()) {}

std::vector<double> SceneAnimation::keyFrames() const {
  std::vector<double> frames;
  for (const AnimatedValue& v : values_)
    for (const Key& k : v.keys) frames.push_back(k.frame);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

json SceneAnimation::evaluate(const json& root, double frame) const {
  json out = root;
  for (const AnimatedValue& v : values_) out[json::json_pointer(v.pointer)] = v.at(frame);
  return out;
}

bool SceneAnimation::animatesUnder(const std::string& pointer) const {
  return std::any_of(values_.begin(), values_.end(), [&](const AnimatedValue& v) {
    return v.pointer == pointer || v.pointer.rfind(pointer + "/", 0) == 0;
  });
}

bool SceneAnimation::touches(const std::string& pointer) const {
  return animatesUnder(pointer) ||
         std::any_of(values_.begin(), values_.end(), [&](const AnimatedValue& v) {
           return pointer.rfind(v.pointer + "/", 0) == 0;
         });
}

}  // namespace pf
