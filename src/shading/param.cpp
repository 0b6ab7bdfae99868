#include "shading/param.h"

#include <fmt/core.h>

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
      return "\"" + string + "\"";
  }
  return "";
}

ParamDecl colorParam(std::string name, Color def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::Color);
  v.color = def;
  return {std::move(name), ParamType::Color, v, std::move(doc)};
}
ParamDecl scalarParam(std::string name, float def, std::string doc) {
  return {std::move(name), ParamType::Scalar, ParamValue::ofScalar(def), std::move(doc)};
}
ParamDecl integerParam(std::string name, int def, std::string doc) {
  return {std::move(name), ParamType::Integer, ParamValue::ofInteger(def), std::move(doc)};
}
ParamDecl booleanParam(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::Boolean, ParamValue::ofBoolean(def), std::move(doc)};
}
ParamDecl vectorParam(std::string name, Vec3 def, std::string doc) {
  return {std::move(name), ParamType::Vector, ParamValue::ofVector(def.x, def.y, def.z),
          std::move(doc)};
}
ParamDecl transformParam(std::string name, std::string doc) {
  return {std::move(name), ParamType::Transform, ParamValue::ofType(ParamType::Transform),
          std::move(doc)};
}
ParamDecl shaderParam(std::string name, std::string doc) {
  return {std::move(name), ParamType::Shader, ParamValue::ofType(ParamType::Shader),
          std::move(doc)};
}
ParamDecl lightArrayParam(std::string name, std::string doc) {
  return {std::move(name), ParamType::LightArray, ParamValue::ofType(ParamType::LightArray),
          std::move(doc)};
}
ParamDecl colorArrayParam(std::string name, std::vector<Color> def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::ColorArray);
  v.colors = std::move(def);
  return {std::move(name), ParamType::ColorArray, v, std::move(doc)};
}

}  // namespace pf

namespace pf {
ParamDecl stringParam(std::string name, std::string def, std::string doc) {
  ParamValue v = ParamValue::ofType(ParamType::String);
  v.string = std::move(def);
  return {std::move(name), ParamType::String, v, std::move(doc)};
}
}  // namespace pf
