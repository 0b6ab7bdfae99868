// Parameter values and the row helpers that declare a shader parameter.
#include "shading/param.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace pf {

const char* toString(ParamType t) {
  switch (t) {
    case ParamType::Color:
      return "color";
    case ParamType::Scalar:
      return "scalar";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::Vector:
      return "vector";
    case ParamType::Transform:
      return "transform";
    case ParamType::Shader:
      return "shader";
    case ParamType::LightArray:
      return "array light";
    case ParamType::ColorArray:
      return "array color";
    case ParamType::String:
      return "string";
    case ParamType::File:
      return "file";
  }
  return "?";
}

bool isConnectable(ParamType t) {
  return t == ParamType::Color || t == ParamType::Scalar || t == ParamType::Vector;
}

ParamValue ParamValue::ofType(ParamType t) {
  ParamValue v;
  v.type = t;
  return v;
}
ParamValue ParamValue::ofColor(float r, float g, float b, float a) {
  ParamValue v = ofType(ParamType::Color);
  v.color = Color(r, g, b, a);
  return v;
}
ParamValue ParamValue::ofScalar(float s) {
  ParamValue v = ofType(ParamType::Scalar);
  v.scalar = s;
  return v;
}
ParamValue ParamValue::ofInteger(int i) {
  ParamValue v = ofType(ParamType::Integer);
  v.integer = i;
  return v;
}
ParamValue ParamValue::ofBoolean(bool b) {
  ParamValue v = ofType(ParamType::Boolean);
  v.boolean = b;
  return v;
}
ParamValue ParamValue::ofVector(float x, float y, float z) {
  ParamValue v = ofType(ParamType::Vector);
  v.vector = Vec3(x, y, z);
  return v;
}

std::string ParamValue::describe() const {
  switch (type) {
    case ParamType::Color:
      return fmt::format("{} {} {} {}", color.r, color.g, color.b, color.a);
    case ParamType::Scalar:
      return fmt::format("{}", scalar);
    case ParamType::Integer:
      return fmt::format("{}", integer);
    case ParamType::Boolean:
      return boolean ? "on" : "off";
    case ParamType::Vector:
      return fmt::format("{} {} {}", vector.x, vector.y, vector.z);
    case ParamType::Transform: {
      std::string s;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) s += fmt::format("{}{}", s.empty() ? "" : " ", matrix[r][c]);
      return s;
    }
    case ParamType::Shader:
      return shader.empty() ? "none" : shader;
    case ParamType::LightArray:
      return lights.empty() ? "[]" : fmt::format("{} lights", lights.size());
    case ParamType::ColorArray:
      return colors.empty() ? "[]" : fmt::format("{} colors", colors.size());
    case ParamType::String:
    case ParamType::File:
      return "\"" + string + "\"";
  }
  return "";
}

std::string paramValueError(const ParamDecl& d, const ParamValue& v) {
  if (d.type == ParamType::String && !d.choices.empty() &&
      std::find(d.choices.begin(), d.choices.end(), v.string) == d.choices.end())
    return fmt::format("{} \"{}\" is not one of {}", d.name, v.string, fmt::join(d.choices, ", "));
  if (d.range && (d.type == ParamType::Integer || d.type == ParamType::Scalar)) {
    const double x = d.type == ParamType::Integer ? v.integer : v.scalar;
    if (!(x >= d.range->min && x <= d.range->max))
      return fmt::format("{} {} is not in [{}, {}]", d.name, x, d.range->min, d.range->max);
  }
  return "";
}

std::string constraintText(const ParamDecl& d) {
  if (!d.choices.empty()) return fmt::format("one of {}", fmt::join(d.choices, ", "));
  if (d.range) return fmt::format("in [{}, {}]", d.range->min, d.range->max);
  return "";
}

ParamDecl colorParam(std::string name, Color def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::Color);
  v.color = def;
  return {
      .name = std::move(name), .type = ParamType::Color, .defaultValue = v, .doc = std::move(doc)};
}
ParamDecl scalarParam(std::string name, float def, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Scalar,
          .defaultValue = ParamValue::ofScalar(def),
          .doc = std::move(doc)};
}
ParamDecl integerParam(std::string name, int def, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Integer,
          .defaultValue = ParamValue::ofInteger(def),
          .doc = std::move(doc)};
}
ParamDecl booleanParam(std::string name, bool def, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Boolean,
          .defaultValue = ParamValue::ofBoolean(def),
          .doc = std::move(doc)};
}
ParamDecl vectorParam(std::string name, Vec3 def, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Vector,
          .defaultValue = ParamValue::ofVector(def.x, def.y, def.z),
          .doc = std::move(doc)};
}
ParamDecl transformParam(std::string name, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Transform,
          .defaultValue = ParamValue::ofType(ParamType::Transform),
          .doc = std::move(doc)};
}
ParamDecl shaderParam(std::string name, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::Shader,
          .defaultValue = ParamValue::ofType(ParamType::Shader),
          .doc = std::move(doc)};
}
ParamDecl lightArrayParam(std::string name, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::LightArray,
          .defaultValue = ParamValue::ofType(ParamType::LightArray),
          .doc = std::move(doc)};
}
ParamDecl colorArrayParam(std::string name, std::vector<Color> def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::ColorArray);
  v.colors = std::move(def);
  return {.name = std::move(name),
          .type = ParamType::ColorArray,
          .defaultValue = v,
          .doc = std::move(doc)};
}

ParamDecl stringParam(std::string name, std::string def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::String);
  v.string = std::move(def);
  return {
      .name = std::move(name), .type = ParamType::String, .defaultValue = v, .doc = std::move(doc)};
}
ParamDecl choiceParam(std::string name, std::string def, std::vector<std::string> choices,
                      std::string doc) {
  ParamDecl d = stringParam(std::move(name), std::move(def), std::move(doc));
  d.choices = std::move(choices);
  return d;
}
ParamDecl fileParam(std::string name, std::string doc) {
  return {.name = std::move(name),
          .type = ParamType::File,
          .defaultValue = ParamValue::ofType(ParamType::File),
          .doc = std::move(doc)};
}
ParamDecl integerParam(std::string name, int def, ParamRange range, std::string doc) {
  ParamDecl d = integerParam(std::move(name), def, std::move(doc));
  d.range = range;
  return d;
}

}  // namespace pf
