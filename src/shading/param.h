// Shader parameter declarations: the single table per shader that drives scene
// parsing, validation, `passforge shaders` listings and docs/shaders.md.
#pragma once

#include <string>
#include <vector>

#include "core/color.h"
#include "core/math.h"

namespace pf {

enum class ParamType {
  Color,  // RGBA; 3 numbers give alpha 1
  Scalar,
  Integer,
  Boolean,
  Vector,
  Transform,   // 4x4 matrix, 16 numbers row by row
  Shader,      // the name of another shader node
  LightArray,  // names of lights
  ColorArray,
  String,  // file names, color space names (texture nodes)
};

const char* toString(ParamType t);
// Whether a parameter of this type may be fed by another shader node.
bool isConnectable(ParamType t);

// A literal parameter value; only the member of its type is meaningful.
struct ParamValue {
  ParamType type = ParamType::Scalar;
  Color color{0.f, 0.f, 0.f, 0.f};
  float scalar = 0.f;
  int integer = 0;
  bool boolean = false;
  Vec3 vector{0.f, 0.f, 0.f};
  Mat4 matrix;  // identity
  std::string shader;
  std::vector<std::string> lights;
  std::vector<Color> colors;
  std::string string;

  static ParamValue ofColor(float r, float g, float b, float a = 1.f);
  static ParamValue ofScalar(float v);
  static ParamValue ofInteger(int v);
  static ParamValue ofBoolean(bool v);
  static ParamValue ofVector(float x, float y, float z);
  static ParamValue ofType(ParamType t);  // the zero value mental ray uses for undeclared defaults
  std::string describe() const;           // for docs and errors
};

struct ParamDecl {
  std::string name;
  ParamType type;
  ParamValue defaultValue;
  std::string doc;
};

// Helpers to write parameter tables compactly.
ParamDecl colorParam(std::string name, Color def, std::string doc);
ParamDecl scalarParam(std::string name, float def, std::string doc);
ParamDecl integerParam(std::string name, int def, std::string doc);
ParamDecl booleanParam(std::string name, bool def, std::string doc);
ParamDecl vectorParam(std::string name, Vec3 def, std::string doc);
ParamDecl transformParam(std::string name, std::string doc);
ParamDecl shaderParam(std::string name, std::string doc);
ParamDecl lightArrayParam(std::string name, std::string doc);
ParamDecl colorArrayParam(std::string name, std::vector<Color> def, std::string doc);
ParamDecl stringParam(std::string name, std::string def, std::string doc);

}  // namespace pf
