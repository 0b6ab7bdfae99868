// A compositing recipe as plain data: an ordered list of operations on named layers.
// The JSON format is documented in docs/compositing.md; recipe_parse.h reads it.
#pragma once

#include <functional>
#include <map>
#include <memory>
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

struct CompOperation;  // comp/comp_operation.h: an operation's name, keys, parse and compile

// What an operation reads besides its operands (exposure's stops, shuffle's channel names),
// as its parse function found them. Each operation (comp/ops/) derives its own, and only its
// own compile function reads it back.
struct OperationSettings {
  virtual ~OperationSettings() = default;
};

struct Operation {
  const CompOperation* type = nullptr;  // from compOperations()
  std::string jsonPath;                 // e.g. /operations/3
  std::string out;                      // result name; later operands refer to it by this name
  std::vector<Operand> inputs;          // every operand, in the order the operation reads them
  std::shared_ptr<const OperationSettings> settings;  // null when it has none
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
