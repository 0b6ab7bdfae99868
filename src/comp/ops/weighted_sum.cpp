// plus, exposure, gain and remix: weighted sums of their inputs, one kernel for all four.
#include "comp/ops/weighted_sum.h"

#include <cmath>
#include <memory>
#include <optional>

#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"

namespace pf {
namespace {

void weightedSum(const std::vector<ChannelView>& terms,
                 const std::vector<std::vector<float>>& weights, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float* o = out + p * nch;
    for (int c = 0; c < nch; ++c) o[c] = terms[0].at(p, c) * weights[0][c];
  }
  for (size_t t = 1; t < terms.size(); ++t) {
    const ChannelView& v = terms[t];
    const std::vector<float>& w = weights[t];
    for (size_t p = 0; p < n; ++p) {
      float* o = out + p * nch;
      for (int c = 0; c < nch; ++c) o[c] += v.at(p, c) * w[c];
    }
  }
}

// --- plus: inputs summed left to right.

void parsePlus(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = reader.operandList(object, "inputs");
}

CompiledOperation compilePlus(const CompileContext& context, const Operation& op,
                              std::vector<StepInput> in) {
  std::vector<std::string> channels = context.unify(in, op.jsonPath);
  std::vector<std::vector<float>> weights(in.size(), std::vector<float>(channels.size(), 1.f));
  return {std::move(channels), std::move(in), weightedSumKernel(std::move(weights))};
}

// --- exposure: in * 2^stops on the color channels.

struct ExposureSettings : OperationSettings {
  float stops = 0.f;
};

void parseExposure(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "in")};
  auto settings = std::make_shared<ExposureSettings>();
  settings->stops = reader.number(reader.require(object, "stops"));
  op.settings = settings;
}

CompiledOperation compileExposure(const CompileContext& context, const Operation& op,
                                  std::vector<StepInput> in) {
  const auto& settings = static_cast<const ExposureSettings&>(*op.settings);
  context.requireImage(in[0]);
  std::vector<std::string> channels = in[0].names;
  std::vector<float> weights =
      context.colorWeights(channels, {}, std::exp2(settings.stops), op.jsonPath);
  return {std::move(channels), std::move(in), weightedSumKernel({std::move(weights)})};
}

// --- gain: in * gain, one factor or one per color channel.

struct GainSettings : OperationSettings {
  std::vector<float> gain;
};

void parseGain(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  op.inputs = {reader.required(object, "in")};
  auto settings = std::make_shared<GainSettings>();
  settings->gain = reader.numbers(reader.require(object, "gain"));
  op.settings = settings;
}

CompiledOperation compileGain(const CompileContext& context, const Operation& op,
                              std::vector<StepInput> in) {
  const auto& settings = static_cast<const GainSettings&>(*op.settings);
  context.requireImage(in[0]);
  std::vector<std::string> channels = in[0].names;
  std::vector<float> weights =
      context.colorWeights(channels, settings.gain, 1.f, op.jsonPath + "/gain");
  return {std::move(channels), std::move(in), weightedSumKernel({std::move(weights)})};
}

// --- remix: a sum of terms, each scaled by its own stops and gain.

struct RemixTerm {
  float stops = 0.f;
  std::vector<float> gain;  // empty, one value, or one per color channel
};

struct RemixSettings : OperationSettings {
  std::vector<RemixTerm> terms;  // per input
};

void parseRemix(const RecipeReader& reader, JsonObjectReader& object, Operation& op) {
  const JsonNode terms = reader.nonEmptyArray(object, "terms");
  auto settings = std::make_shared<RemixSettings>();
  for (size_t i = 0; i < terms.size(); ++i) {
    const JsonNode t = terms[i];
    RemixTerm term;
    if (t.json().is_object()) {
      JsonObjectReader termObject(t, "a remix term");
      const std::optional<JsonNode> in = termObject.find("in");
      const std::optional<JsonNode> stops = termObject.find("stops");
      const std::optional<JsonNode> gain = termObject.find("gain");
      termObject.reportUnread();  // before the values: a misspelt key is named first
      if (!in) reader.fail(t, "missing \"in\"");
      op.inputs.push_back(reader.operand(*in));
      if (stops) term.stops = reader.number(*stops);
      if (gain) term.gain = reader.numbers(*gain);
    } else {
      op.inputs.push_back(reader.operand(t));
    }
    settings->terms.push_back(std::move(term));
  }
  op.settings = settings;
}

CompiledOperation compileRemix(const CompileContext& context, const Operation& op,
                               std::vector<StepInput> in) {
  const auto& settings = static_cast<const RemixSettings&>(*op.settings);
  std::vector<std::string> channels = context.unify(in, op.jsonPath);
  std::vector<std::vector<float>> weights;
  for (size_t i = 0; i < settings.terms.size(); ++i)
    weights.push_back(context.colorWeights(channels, settings.terms[i].gain,
                                           std::exp2(settings.terms[i].stops),
                                           op.inputs[i].jsonPath));
  return {std::move(channels), std::move(in), weightedSumKernel(std::move(weights))};
}

}  // namespace

StepKernel weightedSumKernel(std::vector<std::vector<float>> weights) {
  return [weights = std::move(weights)](const std::vector<ChannelView>& in, float* out, int nch,
                                        size_t n) { weightedSum(in, weights, out, nch, n); };
}

const CompOperation& plusOperation() {
  static const CompOperation op{
      .name = "plus",
      .keys = {{"inputs", "(list)"}},
      .result = "the sum, added left to right",
      .outDefaultsToFirstOperand = true,
      .parse = parsePlus,
      .compile = compilePlus,
  };
  return op;
}

const CompOperation& exposureOperation() {
  static const CompOperation op{
      .name = "exposure",
      .keys = {{"in", ""}, {"stops", ""}},
      .result = "color channels × 2^stops",
      .outDefaultsToFirstOperand = true,
      .parse = parseExposure,
      .compile = compileExposure,
  };
  return op;
}

const CompOperation& gainOperation() {
  static const CompOperation op{
      .name = "gain",
      .keys = {{"in", ""}, {"gain", "(number or one per color channel)"}},
      .result = "color channels × gain (a tint)",
      .outDefaultsToFirstOperand = true,
      .parse = parseGain,
      .compile = compileGain,
  };
  return op;
}

const CompOperation& remixOperation() {
  static const CompOperation op{
      .name = "remix",
      .keys = {{"terms", "(a list of `{\"in\", \"stops\", \"gain\"}` or plain names)"}},
      .result = "Σ in × 2^stops × gain, added left to right: light-group remixing",
      .outDefaultsToFirstOperand = true,
      .parse = parseRemix,
      .compile = compileRemix,
  };
  return op;
}

}  // namespace pf
