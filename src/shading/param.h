// Shader parameter declarations: the single table per shader that drives scene
// parsing, validation, `passforge shaders` listings and docs/shader-reference.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/error.h"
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
  String,  // color space names, keywords (see ParamDecl::choices)
  File,    // a file name, resolved against the scene file's folder; must exist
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

// A parameter as written in a scene: a literal, or a connection to another node.
struct ParamBinding {
  ParamValue value;        // literal (type checked against the table)
  std::string connection;  // node name for connected / shader-typed params
  SourceLocation where;
};

// Bounds of an Integer or Scalar parameter, or of a Vector's length; the
// maximum is inclusive, the minimum unless `minOpen` (e.g. a radius > 0).
struct ParamRange {
  double min;
  double max;  // may be infinity
  bool minOpen = false;
};

struct ParamDecl {
  std::string name;
  ParamType type;
  ParamValue defaultValue;
  std::string doc;
  std::vector<std::string> choices = {};           // String: the values allowed (empty: any)
  std::optional<ParamRange> range = std::nullopt;  // Integer, Scalar, Vector length
};

// Why `v` is not a value `d` allows (its choices or range), e.g.
// "samples 0 is not in [1, 65536]"; "" when it is. Scene parsing reports this
// at the value's location; ShaderInputs throws it for any other source.
std::string paramValueError(const ParamDecl& d, const ParamValue& v);
// The constraint for docs: "one of a, b, c", "in [0, 4]", "> 0", "length > 0",
// or "" when none.
std::string constraintText(const ParamDecl& d);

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
ParamDecl choiceParam(std::string name, std::string def, std::vector<std::string> choices,
                      std::string doc);
ParamDecl fileParam(std::string name, std::string doc);
ParamDecl integerParam(std::string name, int def, ParamRange range, std::string doc);
ParamDecl scalarParam(std::string name, float def, ParamRange range, std::string doc);
ParamDecl vectorParam(std::string name, Vec3 def, ParamRange lengthRange, std::string doc);
// Ranges that read as what they mean.
inline constexpr double kUnbounded = 1e300;  // no maximum (shown as such)
inline ParamRange positive() {
  return {0., kUnbounded, true};
}
inline ParamRange nonNegative() {
  return {0., kUnbounded};
}

}  // namespace pf
