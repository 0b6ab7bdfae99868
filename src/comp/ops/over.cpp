// over: a premultiplied foreground over a plate.
#include <fmt/core.h>

#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"

namespace pf {
namespace {

// Premultiplied over: out = fg + plate * (1 - fg[alphaChannel]), every channel. A plate
// without alpha (plateIsOpaque) counts as alpha 1; its view's alpha offset is not read.
void over(const ChannelView& fg, const ChannelView& plate, int alphaChannel, bool plateIsOpaque,
          float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float transmit = 1.f - fg.at(p, alphaChannel);
    for (int c = 0; c < nch; ++c) {
      float under = plateIsOpaque && c == alphaChannel ? 1.f : plate.at(p, c);
      out[p * nch + c] = fg.at(p, c) + under * transmit;
    }
  }
}

void parseOver(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "in"), reader.required(object, "plate")};
}

CompiledOperation compileOver(const CompileContext& context, const Operation& /*op*/,
                              std::vector<StepInput> in) {
  const StepInput& fg = in[0];
  context.requireImage(fg);
  std::vector<std::string> channels = fg.names;
  const int alphaChannel = findName(channels, "A");
  if (alphaChannel < 0)
    context.fail(fg.path, fmt::format("over needs the foreground's alpha, but {} has no A "
                                      "channel (add one with copy_alpha)",
                                      fg.describe()));
  const int nch = static_cast<int>(channels.size());
  const int plateCount = in[1].count();
  bool plateIsOpaque = false;
  if (plateCount != nch) {
    if (plateCount != nch - 1 && plateCount != 1)
      context.fail(in[1].path, fmt::format("plate {} does not fit foreground {}: it needs {} "
                                           "channels (or {} without alpha, or 1)",
                                           in[1].describe(), fg.describe(), nch, nch - 1));
    std::vector<int> positions;
    for (int c = 0, k = 0; c < nch; ++c)
      positions.push_back(c == alphaChannel ? 0 : plateCount == 1 ? 0 : k++);
    in[1] = pick(in[1], positions);
    plateIsOpaque = true;
  }
  StepKernel kernel = [alphaChannel, plateIsOpaque](const std::vector<ChannelView>& v, float* out,
                                                    int nch, size_t n) {
    over(v[0], v[1], alphaChannel, plateIsOpaque, out, nch, n);
  };
  return {std::move(channels), std::move(in), std::move(kernel)};
}

}  // namespace

const CompOperation& overOperation() {
  static const CompOperation op{
      .name = "over",
      .keys = {{"in", ""}, {"plate", ""}},
      .result =
          "premultiplied over: in + plate × (1 − in.A), every channel; `in` needs an `A`; "
          "a plate without alpha (one channel fewer, or one value) counts as opaque",
      .outDefaultsToFirstOperand = true,
      .parse = parseOver,
      .compile = compileOver,
  };
  return op;
}

}  // namespace pf
