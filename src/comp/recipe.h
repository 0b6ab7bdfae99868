// A compositing recipe as plain data: an ordered list of operations on named layers.
// The JSON format is documented in docs/compositing.md; recipe_parse.h reads it.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"

namespace pf {

// An image or constant an operation reads.
struct Operand {
  std::string name;                   // a layer of the file or an earlier result; "" = constant
  std::string file;                   // another EXR to read `name` from ("" = the input file)
  std::string view;                   // the view of a multi-view file ("" = the default view)
  std::vector<std::string> channels;  // pick these channels by short name; empty = all
  std::vector<float> constant;        // for constants: one value (broadcast) or one per channel
  std::string jsonPath;               // where it was written, for error messages

  bool isConstant() const { return name.empty(); }
};

enum class OpKind {
  Plus,         // inputs summed left to right
  Multiply,     // inputs multiplied left to right
  Subtract,     // a - b
  Divide,       // a / b, 0 where b == 0
  MultiplyAdd,  // a * b + c
  Exposure,     // in * 2^stops (color channels)
  Gain,         // in * gain, per channel (color channels)
  Remix,        // sum of terms, each scaled by its own stops and gain
  AoMultiply,   // in * mix(1, occlusion, strength) (color channels)
  Over,         // premultiplied in over plate
  CopyAlpha,    // in's color channels + A taken from `from`
  Shuffle,      // channels picked from images or set to constants
};

const char* toString(OpKind kind);

struct RemixTerm {
  Operand source;
  float stops = 0.f;
  std::vector<float> gain;  // empty, one value, or one per channel
};

struct ShuffleChannel {
  Operand source;  // name + exactly one channel, or a one-value constant
};

struct Operation {
  OpKind kind = OpKind::Plus;
  std::string jsonPath;          // e.g. /operations/3
  std::string out;               // result name; later operands refer to it by this name
  std::vector<Operand> inputs;   // Plus/Multiply: 2+; Subtract/Divide: a, b; MultiplyAdd: a, b, c;
                                 // Exposure/Gain: in; AoMultiply: in, occlusion;
                                 // Over: in, plate; CopyAlpha: in, from
  float stops = 0.f;             // Exposure
  std::vector<float> gain;       // Gain: one value or one per color channel
  float strength = 1.f;          // AoMultiply
  std::vector<RemixTerm> terms;  // Remix
  std::vector<ShuffleChannel> shuffle;    // Shuffle
  std::vector<std::string> channelNames;  // Shuffle: names of the result's channels
};

struct Recipe {
  std::string origin;  // the recipe file, or "<file>: passforge/recipe"
  std::string description;
  std::map<std::string, std::string> layerNames;  // recipe name -> layer name in the file
  std::vector<Operation> operations;
  std::string output;  // the result written out
  // Where a JSON pointer of the recipe text is (file:line:column), for the
  // errors found when the recipe is compiled against a file; null for
  // recipes that were not parsed from text.
  std::function<SourceLocation(const std::string& jsonPath)> locate;
};

}  // namespace pf
