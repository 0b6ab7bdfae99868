// multiply, subtract, divide and multiply_add: per-channel arithmetic on operands brought to
// one channel count.
#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"

namespace pf {
namespace {

// out = terms[0] * terms[1] * ... left to right.
void product(const std::vector<ChannelView>& terms, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float* o = out + p * nch;
    for (int c = 0; c < nch; ++c) o[c] = terms[0].at(p, c);
  }
  for (size_t t = 1; t < terms.size(); ++t) {
    const ChannelView& v = terms[t];
    for (size_t p = 0; p < n; ++p) {
      float* o = out + p * nch;
      for (int c = 0; c < nch; ++c) o[c] *= v.at(p, c);
    }
  }
}

void subtract(const std::vector<ChannelView>& in, float* out, int nch, size_t n) {
  const ChannelView& a = in[0];
  const ChannelView& b = in[1];
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) out[p * nch + c] = a.at(p, c) - b.at(p, c);
}

// a / b, and 0 wherever b == 0 (so 0 / 0 is 0, not NaN).
void divide(const std::vector<ChannelView>& in, float* out, int nch, size_t n) {
  const ChannelView& a = in[0];
  const ChannelView& b = in[1];
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) {
      float d = b.at(p, c);
      out[p * nch + c] = d == 0.f ? 0.f : a.at(p, c) / d;
    }
}

// out = a * b + c.
void multiplyAdd(const std::vector<ChannelView>& in, float* out, int nch, size_t n) {
  const ChannelView& a = in[0];
  const ChannelView& b = in[1];
  const ChannelView& c = in[2];
  for (size_t p = 0; p < n; ++p)
    for (int k = 0; k < nch; ++k) out[p * nch + k] = a.at(p, k) * b.at(p, k) + c.at(p, k);
}

void parseInputList(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = reader.operandList(object, "inputs");
}

void parseAB(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "a"), reader.required(object, "b")};
}

void parseABC(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "a"), reader.required(object, "b"),
               reader.required(object, "c")};
}

// `kernel` on the inputs brought to one channel count.
CompiledOperation unified(const CompileContext& context, const Operation& op,
                          std::vector<StepInput> in, StepKernel kernel) {
  std::vector<std::string> channels = context.unify(in, op.jsonPath);
  return {std::move(channels), std::move(in), std::move(kernel)};
}

CompiledOperation compileMultiply(const CompileContext& context, const Operation& op,
                                  std::vector<StepInput> in) {
  return unified(context, op, std::move(in), product);
}

CompiledOperation compileSubtract(const CompileContext& context, const Operation& op,
                                  std::vector<StepInput> in) {
  return unified(context, op, std::move(in), subtract);
}

CompiledOperation compileDivide(const CompileContext& context, const Operation& op,
                                std::vector<StepInput> in) {
  return unified(context, op, std::move(in), divide);
}

CompiledOperation compileMultiplyAdd(const CompileContext& context, const Operation& op,
                                     std::vector<StepInput> in) {
  return unified(context, op, std::move(in), multiplyAdd);
}

}  // namespace

const CompOperation& multiplyOperation() {
  static const CompOperation op{
      .name = "multiply",
      .keys = {{"inputs", "(list)"}},
      .result = "the product, left to right",
      .outDefaultsToFirstOperand = true,
      .parse = parseInputList,
      .compile = compileMultiply,
  };
  return op;
}

const CompOperation& subtractOperation() {
  static const CompOperation op{
      .name = "subtract",
      .keys = {{"a", ""}, {"b", ""}},
      .result = "a − b",
      .outDefaultsToFirstOperand = true,
      .parse = parseAB,
      .compile = compileSubtract,
  };
  return op;
}

const CompOperation& divideOperation() {
  static const CompOperation op{
      .name = "divide",
      .keys = {{"a", ""}, {"b", ""}},
      .result = "a / b, and 0 wherever b is 0 (0/0 gives 0, not NaN)",
      .outDefaultsToFirstOperand = true,
      .parse = parseAB,
      .compile = compileDivide,
  };
  return op;
}

const CompOperation& multiplyAddOperation() {
  static const CompOperation op{
      .name = "multiply_add",
      .keys = {{"a", ""}, {"b", ""}, {"c", ""}},
      .result = "a × b + c",
      .outDefaultsToFirstOperand = true,
      .parse = parseABC,
      .compile = compileMultiplyAdd,
  };
  return op;
}

}  // namespace pf
