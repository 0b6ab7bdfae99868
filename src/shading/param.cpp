// Parameter values and the row helpers that declare a shader parameter.
#include "shading/param.h"
#include "core/enum_names.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace pf {

const char* toString(ParamType t) {
  static constexpr EnumName<ParamType> kNames[] = {{ParamType::Color, "color"},
                                                   {ParamType::Scalar, "scalar"},
                                                   {ParamType::Integer, "integer"},
                                                   {ParamType::Boolean, "boolean"},
                                                   {ParamType::Vector, "vector"},
                                                   {ParamType::Transform, "transform"},
                                                   {ParamType::Shader, "shader"},
                                                   {ParamType::LightArray, "array light"},
                                                   {ParamType::ColorArray, "array color"},
                                                   {ParamType::String, "string"},
                                                   {ParamType::File, "file"}};
  return nameOf(kNames, t);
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

namespace {

std::string rangeText(const ParamRange& r) {
  if (r.max >= kUnbounded) return fmt::format("{} {}", r.minOpen ? ">" : ">=", r.min);
  return fmt::format("in {}{}, {}]", r.minOpen ? "(" : "[", r.min, r.max);
}

bool inRange(const ParamRange& r, double x) {
  return (r.minOpen ? x > r.min : x >= r.min) && x <= r.max;
}

}  // namespace

std::string paramValueError(const ParamDecl& d, const ParamValue& v) {
  if (d.type == ParamType::String && !d.choices.empty() &&
      std::find(d.choices.begin(), d.choices.end(), v.string) == d.choices.end())
    return fmt::format("{} \"{}\" is not one of {}", d.name, v.string, fmt::join(d.choices, ", "));
  if (!d.range) return "";
  if (d.type == ParamType::Vector) {
    const double length = v.vector.length();
    if (inRange(*d.range, length)) return "";
    if (length == 0.) return fmt::format("{} is a zero-length vector", d.name);
    return fmt::format("{} has length {}, not {}", d.name, length, rangeText(*d.range));
  }
  if (d.type == ParamType::Integer || d.type == ParamType::Scalar) {
    const double x = d.type == ParamType::Integer ? v.integer : v.scalar;
    if (!inRange(*d.range, x))
      return fmt::format("{} {} is not {}", d.name, x, rangeText(*d.range));
  }
  return "";
}

std::string constraintText(const ParamDecl& d) {
  if (!d.choices.empty()) return fmt::format("one of {}", fmt::join(d.choices, ", "));
  if (!d.range) return "";
  if (d.type == ParamType::Vector)
    return d.range->min == 0. && d.range->minOpen && d.range->max >= kUnbounded
               ? "not zero"
               : "length " + rangeText(*d.range);
  return rangeText(*d.range);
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
namespace {
ParamDecl ranged(ParamDecl d, ParamRange range) {
  d.range = range;
  return d;
}
}  // namespace

ParamDecl integerParam(std::string name, int def, ParamRange range, std::string doc) {
  return ranged(integerParam(std::move(name), def, std::move(doc)), range);
}
ParamDecl scalarParam(std::string name, float def, ParamRange range, std::string doc) {
  return ranged(scalarParam(std::move(name), def, std::move(doc)), range);
}
ParamDecl vectorParam(std::string name, Vec3 def, ParamRange lengthRange, std::string doc) {
  return ranged(vectorParam(std::move(name), def, std::move(doc)), lengthRange);
}

}  // namespace pf
