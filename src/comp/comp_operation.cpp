// The rules compile functions share: resolved inputs, channel picks, located errors.
#include "comp/comp_operation.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace pf {

std::string StepInput::describe() const {
  if (isConstant()) return fmt::format("constant ({} value{})", count(), count() == 1 ? "" : "s");
  return fmt::format("{} ({} channel{}: {})", label, count(), count() == 1 ? "" : "s",
                     fmt::join(names, ","));
}

std::vector<int> colorChannels(const std::vector<std::string>& names) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (names[i] != "A") out.push_back(i);
  return out;
}

int findName(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<int> iota(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

StepInput pick(const StepInput& input, const std::vector<int>& positions) {
  StepInput out = input;
  out.value.channels.clear();
  out.names.clear();
  for (int p : positions) {
    out.value.channels.push_back(input.value.channels[p]);
    if (!input.isConstant()) out.names.push_back(input.names[p]);
  }
  return out;
}

void CompileContext::fail(const std::string& jsonPath, const std::string& what) const {
  throw InputError(
      recipe_.locate ? recipe_.locate(jsonPath) : SourceLocation{recipe_.origin, jsonPath, 0, 0},
      what);
}

void CompileContext::requireImage(const StepInput& input) const {
  if (input.isConstant()) fail(input.path, "must name an image");
}

std::vector<std::string> CompileContext::unify(std::vector<StepInput>& inputs,
                                               const std::string& opPath) const {
  const StepInput* shape = nullptr;
  for (const StepInput& input : inputs)
    if (!input.isConstant() && (!shape || input.count() > shape->count())) shape = &input;
  if (!shape) fail(opPath, "needs at least one image operand, not only constants");
  const StepInput reference = *shape;
  const int nch = reference.count();
  for (StepInput& input : inputs) {
    if (input.count() == nch) continue;
    if (input.count() != 1)
      fail(input.path, fmt::format("channel-count mismatch: {} against {}; counts must match or "
                                   "be 1 (select channels with {{\"name\", \"channels\"}})",
                                   input.describe(), reference.describe()));
    input = pick(input, std::vector<int>(nch, 0));
  }
  return reference.names;
}

std::vector<float> CompileContext::colorWeights(const std::vector<std::string>& names,
                                                const std::vector<float>& factors, float scale,
                                                const std::string& path) const {
  std::vector<int> colors = colorChannels(names);
  if (!factors.empty() && factors.size() != 1 && factors.size() != colors.size())
    fail(path, fmt::format("{} gain values for {} color channels ({})", factors.size(),
                           colors.size(), fmt::join(names, ",")));
  std::vector<float> w(names.size(), 1.f);
  for (size_t k = 0; k < colors.size(); ++k)
    w[colors[k]] = scale * (factors.empty() ? 1.f : factors.size() == 1 ? factors[0] : factors[k]);
  return w;
}

}  // namespace pf
