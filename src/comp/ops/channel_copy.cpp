// copy_alpha and shuffle: results assembled channel by channel from one-channel picks.
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"
#include "core/exr_names.h"

namespace pf {
namespace {

// Each output channel copied from a one-channel view (a constant is a stride-0 view).
void shuffle(const std::vector<ChannelView>& perChannel, float* out, int /*nch*/, size_t n) {
  const size_t nch = perChannel.size();
  for (size_t c = 0; c < nch; ++c) {
    const ChannelView& v = perChannel[c];
    for (size_t p = 0; p < n; ++p) out[p * nch + c] = v.at(p, 0);
  }
}

// --- copy_alpha: in's color channels + A taken from `from`.

void parseCopyAlpha(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "in"), reader.optionalName(object, "from", "beauty")};
}

CompiledOperation compileCopyAlpha(const CompileContext& context, const Operation& /*op*/,
                                   std::vector<StepInput> in) {
  const StepInput& base = in[0];
  context.requireImage(base);
  const StepInput& from = in[1];
  int alpha = from.isConstant() ? (from.count() == 1 ? 0 : -1) : findName(from.names, "A");
  if (alpha < 0 && from.count() == 1) alpha = 0;
  if (alpha < 0)
    context.fail(from.path, fmt::format("{} has no A channel to copy", from.describe()));
  CompiledOperation step;
  for (int c : colorChannels(base.names)) {
    step.inputs.push_back(pick(base, {c}));
    step.channels.push_back(base.names[c]);
  }
  step.inputs.push_back(pick(from, {alpha}));
  step.channels.push_back("A");
  step.kernel = shuffle;
  return step;
}

// --- shuffle: channels picked from images or set to constants.

struct ShuffleSettings : OperationSettings {
  std::vector<std::string> channelNames;  // names of the result's channels; empty = R,G,B,A
};

// One entry of "channels": a channel name of the operation's "in", {"name", "channel"} (the
// name defaulting to "in"), or a number.
Operand shuffleChannel(const RecipeReader& reader, const JsonNode& v, JsonObjectReader& op) {
  Operand source;
  const nlohmann::json& j = v.json();
  if (j.is_number()) {
    source.constant = {reader.number(v)};
  } else if (j.is_string()) {
    const std::optional<JsonNode> in = op.find("in");
    if (!in) reader.fail(v, "a channel name needs the operation's \"in\" image");
    source = reader.operand(*in);
    if (source.isConstant()) reader.fail(*in, "must name an image");
    source.channels = {j.get<std::string>()};
  } else if (j.is_object()) {
    const RecipeReader::OperandKeys keys = reader.operandKeys(v, "a shuffle channel", "channel");
    const std::optional<JsonNode>& channel = keys.extra;
    if (!channel) reader.fail(v, "missing \"channel\"");
    if (!keys.name) {
      const std::optional<JsonNode> in = op.find("in");
      if (!in) reader.fail(v, "missing \"name\" (and the operation has no \"in\")");
      source = reader.operand(*in);
    } else {
      source = reader.namedOperand(v, keys);
    }
    source.channels = {reader.string(*channel)};
  } else {
    reader.fail(v, "expected a channel name, a number or {\"name\", \"channel\"}");
  }
  source.jsonPath = v.path();
  return source;
}

void parseShuffle(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  const JsonNode ch = reader.nonEmptyArray(object, "channels");
  for (size_t i = 0; i < ch.size(); ++i) op.inputs.push_back(shuffleChannel(reader, ch[i], object));
  auto settings = std::make_shared<ShuffleSettings>();
  if (std::optional<JsonNode> names = object.find("names")) {
    if (!names->json().is_array() || names->size() != ch.size())
      reader.fail(*names, fmt::format("expected {} channel names, one per channel", ch.size()));
    for (size_t i = 0; i < names->size(); ++i) {
      settings->channelNames.push_back(reader.string((*names)[i]));
      // They name the output's channels: the EXR writer would refuse them after the work.
      if (const std::string why = exrNameProblem(settings->channelNames.back()); !why.empty())
        reader.fail((*names)[i], "the channel name " + why);
    }
  } else if (ch.size() > 4) {
    reader.fail(object.node().path() + "/names", "more than 4 channels need explicit \"names\"");
  }
  op.settings = settings;
}

CompiledOperation compileShuffle(const CompileContext& context, const Operation& op,
                                 std::vector<StepInput> in) {
  static const char* kDefaultNames[] = {"R", "G", "B", "A"};
  const auto& settings = static_cast<const ShuffleSettings&>(*op.settings);
  std::vector<std::string> channels;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i].count() != 1)
      context.fail(in[i].path, "each shuffle channel is one channel name or one number");
    channels.push_back(settings.channelNames.empty() ? kDefaultNames[i] : settings.channelNames[i]);
  }
  return {std::move(channels), std::move(in), shuffle};
}

}  // namespace

const CompOperation& copyAlphaOperation() {
  static const CompOperation op{
      .name = "copy_alpha",
      .keys = {{"in", ""}, {"from", "(default `\"beauty\"`)"}},
      .result = "in's color channels plus `A` from `from` (its `A`, or its only channel)",
      .outDefaultsToFirstOperand = true,
      .parse = parseCopyAlpha,
      .compile = compileCopyAlpha,
  };
  return op;
}

const CompOperation& shuffleOperation() {
  static const CompOperation op{
      .name = "shuffle",
      .keys = {{"channels", ""}, {"in", "(optional)"}, {"names", "(optional)"}},
      .result =
          "one channel per entry: a channel name of `in`, `{\"name\", \"channel\"}` from "
          "any image, or a number (constant); named `R,G,B,A` by position unless `names` "
          "says otherwise (needed beyond 4; each a valid EXR channel name: not empty, at "
          "most 255 bytes, no NUL, checked with the recipe's other errors before any work)",
      // Its operands are single channels, none of them a result to work on in place.
      .outDefaultsToFirstOperand = false,
      .parse = parseShuffle,
      .compile = compileShuffle,
  };
  return op;
}

}  // namespace pf
