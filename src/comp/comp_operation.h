// A compositing operation as one row (CompOperation): its name, its keys, how a recipe's
// JSON becomes an Operation, how that compiles against the files' layers, and the kernel
// call it leaves in the step. Each is defined beside its kernel in comp/ops/ and listed in
// comp/ops/operation_list.cpp; parsing, compiling and docs/compositing.md's table all go
// through the list, so nothing else names an operation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "comp/comp_program.h"
#include "comp/recipe.h"
#include "core/json_object_reader.h"

namespace pf {

class RecipeReader;  // comp/recipe_reader.h

// A key an operation accepts besides "op" and "out".
struct OperationKey {
  const char* name;
  const char* doc;  // shown after the key in the docs' table, e.g. "(default 1)"; "" for none
};

// An operand resolved against the files: what the step reads, and its channel names.
struct StepInput {
  CompiledValue value;
  std::vector<std::string> names;  // per channel; empty for constants
  std::string label;               // `layer "diffuse"`, `result "x"`: for messages
  std::string path;                // the operand's JSON path

  bool isConstant() const { return value.kind == CompiledValue::Kind::Constant; }
  int count() const { return static_cast<int>(value.channels.size()); }
  std::string describe() const;  // e.g. `layer "diffuse" (3 channels: R,G,B)`
};

// Channel positions of `names`, except one named "A" (the color channels).
std::vector<int> colorChannels(const std::vector<std::string>& names);
// The position of `name` in `names`, or -1.
int findName(const std::vector<std::string>& names, const std::string& name);
// 0, 1, ..., n-1.
std::vector<int> iota(int n);
// Picks channel positions of an input (composing with what it already refers to).
StepInput pick(const StepInput& input, const std::vector<int>& positions);

// What a compile function may use besides its operation: the recipe's located errors and
// the rules several operations share.
class CompileContext {
 public:
  explicit CompileContext(const Recipe& recipe) : recipe_(recipe) {}

  // InputError at the recipe's `jsonPath` (file:line:column when parsed from text).
  [[noreturn]] void fail(const std::string& jsonPath, const std::string& what) const;
  // Fails at the input unless it names an image (not a constant).
  void requireImage(const StepInput& input) const;
  // Brings the inputs to one channel count (one-channel images and one-value constants
  // broadcast) and returns the channel names of the widest image.
  std::vector<std::string> unify(std::vector<StepInput>& inputs, const std::string& opPath) const;
  // Per-channel factors: `factors` (none, one, or one per color channel) times `scale` on the
  // color channels, 1 on A; `path` names the factors in the error.
  std::vector<float> colorWeights(const std::vector<std::string>& names,
                                  const std::vector<float>& factors, float scale,
                                  const std::string& path) const;

 private:
  const Recipe& recipe_;
};

// What an operation's compile function makes of its resolved inputs: one step.
struct CompiledOperation {
  std::vector<std::string> channels;  // the result's channel names
  std::vector<StepInput> inputs;      // what the kernel reads, in its order
  StepKernel kernel;
};

struct CompOperation {
  const char* name;  // the recipe's "op"
  std::vector<OperationKey> keys;
  const char* result;  // what the result is, for the docs' table
  // Without "out", the result takes the name of the first operand when that is a layer or
  // result of the input file, so the operation works in place; else "out" is required.
  bool outDefaultsToFirstOperand;
  // Fills op.inputs (the operands, in the order compile gets them resolved) and
  // op.settings from the operation's object, whose keys are already checked against `keys`
  // (a key not listed there is an unknown key, even if parse would read it).
  void (*parse)(const RecipeReader& reader, JsonObjectReader& object, Operation& op);
  // Builds the step from op.inputs resolved, in order.
  CompiledOperation (*compile)(const CompileContext& context, const Operation& op,
                               std::vector<StepInput> inputs);
};

// Every operation, in the docs' order (comp/ops/operation_list.cpp).
const std::vector<const CompOperation*>& compOperations();
// The operation of that "op" name, or nullptr.
const CompOperation* findCompOperation(const std::string& name);

}  // namespace pf
