// ao: a term multiplied by its occlusion, mixed in by a strength.
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"

namespace pf {
namespace {

// out = in * (1 - strength + strength * occlusion) on every channel except `alphaChannel`
// (-1 for none), which is copied.
void aoMultiply(const ChannelView& in, const ChannelView& occlusion, float strength,
                int alphaChannel, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) {
      float v = in.at(p, c);
      out[p * nch + c] =
          c == alphaChannel ? v : v * (1.f - strength + strength * occlusion.at(p, c));
    }
}

struct AoSettings : OperationSettings {
  float strength = 1.f;
};

void parseAo(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "in"),
               reader.optionalName(object, "occlusion", "occlusion")};
  auto settings = std::make_shared<AoSettings>();
  if (std::optional<JsonNode> strength = object.find("strength"))
    settings->strength = reader.number(*strength);
  op.settings = settings;
}

CompiledOperation compileAo(const CompileContext& context, const Operation& op,
                            std::vector<StepInput> in) {
  const float strength = static_cast<const AoSettings&>(*op.settings).strength;
  const StepInput& term = in[0];
  context.requireImage(term);
  std::vector<std::string> channels = term.names;
  std::vector<int> colors = colorChannels(channels);
  std::vector<int> occColors =
      in[1].isConstant() ? iota(in[1].count()) : colorChannels(in[1].names);
  if (occColors.size() != 1 && occColors.size() != colors.size())
    context.fail(in[1].path,
                 fmt::format("occlusion {} must have 1 or {} color channels to multiply {}",
                             in[1].describe(), colors.size(), term.describe()));
  // Occlusion's color channels line up with the term's; A (copied) reads any of them.
  std::vector<int> positions;
  for (size_t c = 0, k = 0; c < channels.size(); ++c)
    positions.push_back(channels[c] == "A" ? occColors[0]
                                           : occColors[occColors.size() == 1 ? 0 : k++]);
  in[1] = pick(in[1], positions);
  const int alphaChannel = findName(channels, "A");
  StepKernel kernel = [strength, alphaChannel](const std::vector<ChannelView>& v, float* out,
                                               int nch, size_t n) {
    aoMultiply(v[0], v[1], strength, alphaChannel, out, nch, n);
  };
  return {std::move(channels), std::move(in), std::move(kernel)};
}

}  // namespace

const CompOperation& aoOperation() {
  static const CompOperation op{
      .name = "ao",
      .keys = {{"in", ""}, {"occlusion", "(default `\"occlusion\"`)"}, {"strength", "(default 1)"}},
      .result =
          "color channels × (1 − strength + strength × occlusion); occlusion's color "
          "channels match the term's, or one channel serves all",
      .outDefaultsToFirstOperand = true,
      .parse = parseAo,
      .compile = compileAo,
  };
  return op;
}

}  // namespace pf
