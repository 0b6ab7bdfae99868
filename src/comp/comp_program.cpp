// Compiles a recipe against the layers of its files into read sources and steps.
#include "comp/comp_program.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "comp/comp_operation.h"
#include "comp/ops/weighted_sum.h"
#include "core/error.h"
#include "io/exr_reader.h"
#include "passes/light_groups.h"

namespace pf {
namespace {

using Kind = CompiledValue::Kind;

// A light-group regrade (--gain GROUP=...): a weighted sum of the pass and its groups' changes.
struct Regrade {
  CompiledStep step;
  std::vector<std::vector<float>> weights;  // per input of the step
};

class Compiler {
 public:
  Compiler(const Recipe& recipe, const LayerCatalog& catalog)
      : recipe_(recipe), catalog_(catalog), context_(recipe) {
    program_.files.push_back("");
    program_.fileChannels.emplace_back();
  }

  CompProgram compile(const std::vector<PassGain>& gains) {
    for (const Operation& op : recipe_.operations) step(op);
    auto it = latest_.find(recipe_.output);
    if (it == latest_.end())
      fail("/output", fmt::format("no result named \"{}\" (results: {})", recipe_.output,
                                  fmt::join(program_.resultNames, ", ")));
    program_.output = it->second;
    for (const PassGain& g : gains) applyGain(g);
    // The regrading steps run first: every step that read a regraded pass now reads them.
    std::vector<CompiledStep> regradeSteps;
    for (Regrade& r : regrades_) {
      r.step.kernel = weightedSumKernel(std::move(r.weights));
      regradeSteps.push_back(std::move(r.step));
    }
    program_.steps.insert(program_.steps.begin(), std::make_move_iterator(regradeSteps.begin()),
                          std::make_move_iterator(regradeSteps.end()));
    finalizeSources();
    return std::move(program_);
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    context_.fail(path, what);
  }

  int fileIndex(const std::string& file) {
    int f = findName(program_.files, file);
    if (f >= 0) return f;
    program_.files.push_back(file);
    program_.fileChannels.emplace_back();
    return static_cast<int>(program_.files.size()) - 1;
  }

  int sourceIndex(const std::string& file, const std::string& layer, const std::string& recipeName,
                  const std::vector<std::string>& channels) {
    int f = fileIndex(file);
    for (size_t i = 0; i < program_.sources.size(); ++i)
      if (program_.sources[i].file == f && program_.sources[i].layer == layer)
        return static_cast<int>(i);
    SourceRead s;
    s.file = f;
    s.layer = layer;
    s.recipeName = recipeName;
    program_.sources.push_back(s);
    layerChannels_.push_back(channels);
    fullScale_.emplace_back();
    return static_cast<int>(program_.sources.size()) - 1;
  }

  StepInput resolve(const Operand& op) {
    StepInput img;
    img.path = op.jsonPath;
    if (op.isConstant()) {
      img.value.kind = Kind::Constant;
      img.value.constant = op.constant;
      img.value.channels = iota(static_cast<int>(op.constant.size()));
      return img;
    }
    auto result = latest_.find(op.name);
    if (op.file.empty() && op.view.empty() && result != latest_.end()) {
      img.value.kind = Kind::Result;
      img.value.index = result->second;
      img.names = program_.resultChannels[result->second];
      img.value.channels = iota(static_cast<int>(img.names.size()));
      img.label = "result \"" + op.name + "\"";
    } else {
      std::string layer = op.name;
      auto mapped = recipe_.layerNames.find(op.name);
      bool isMapped = op.file.empty() && mapped != recipe_.layerNames.end();
      if (isMapped) layer = mapped->second;
      if (!op.view.empty()) layer = layerLabel(layer, op.view);  // the catalog's key
      const std::vector<std::string>* channels = catalog_.findLayer(op.file, layer);
      if (!channels) {
        std::string what = isMapped
                               ? fmt::format("\"{}\" maps to layer \"{}\", which {} does not have",
                                             op.name, layer, catalog_.displayName(op.file))
                               : fmt::format("no layer{} named \"{}\" in {}",
                                             op.file.empty() && op.view.empty() ? " or result" : "",
                                             layer, catalog_.displayName(op.file));
        what +=
            fmt::format("; the file has: {}", fmt::join(catalog_.describeLayers(op.file), ", "));
        if (op.file.empty() && !program_.resultNames.empty())
          what += fmt::format("; results so far: {}", fmt::join(program_.resultNames, ", "));
        fail(op.jsonPath, what);
      }
      img.value.kind = Kind::Source;
      img.value.index = sourceIndex(op.file, layer, op.name, *channels);
      img.names = *channels;
      img.value.channels = iota(static_cast<int>(channels->size()));
      img.label = "layer \"" + op.name + "\"";
    }
    if (!op.channels.empty()) {
      std::vector<int> positions;
      for (const std::string& ch : op.channels) {
        int p = findName(img.names, ch);
        if (p < 0)
          fail(op.jsonPath, fmt::format("{} has no channel \"{}\" (it has {})", img.label, ch,
                                        fmt::join(img.names, ", ")));
        positions.push_back(p);
      }
      img = pick(img, positions);
    }
    return img;
  }

  int addResult(const Operation& op, std::vector<std::string> channels) {
    std::set<std::string> seen;
    for (const std::string& c : channels)
      if (!seen.insert(c).second)
        fail(op.jsonPath, fmt::format("result \"{}\" would have channel \"{}\" twice", op.out, c));
    program_.resultNames.push_back(op.out);
    program_.resultChannels.push_back(std::move(channels));
    int index = static_cast<int>(program_.resultNames.size()) - 1;
    latest_[op.out] = index;
    return index;
  }

  // The operation's row compiles its resolved operands into the step (comp/ops/).
  void step(const Operation& op) {
    std::vector<StepInput> in;
    for (const Operand& o : op.inputs) in.push_back(resolve(o));
    CompiledOperation compiled = op.type->compile(context_, op, std::move(in));
    CompiledStep s;
    for (const StepInput& input : compiled.inputs) s.inputs.push_back(input.value);
    s.kernel = std::move(compiled.kernel);
    s.result = addResult(op, std::move(compiled.channels));
    program_.steps.push_back(std::move(s));
  }

  void applyGain(const PassGain& gain) {
    bool matched = false;
    std::vector<std::string> read;
    for (size_t i = 0; i < program_.sources.size(); ++i) {
      const SourceRead& s = program_.sources[i];
      if (s.file == 0) read.push_back(s.recipeName);
      if (s.file != 0 || (s.recipeName != gain.pass && s.layer != gain.pass)) continue;
      matched = true;
      std::vector<int> colors = colorChannels(layerChannels_[i]);
      if (gain.factors.size() != 1 && gain.factors.size() != colors.size())
        throw InputError(fmt::format("--gain {}: {} values, but layer \"{}\" has {} color channels",
                                     gain.text, gain.factors.size(), gain.pass, colors.size()));
      std::vector<float>& scale = fullScale_[i];
      if (scale.empty()) scale.assign(layerChannels_[i].size(), 1.f);
      for (size_t k = 0; k < colors.size(); ++k)
        scale[colors[k]] *= gain.factors.size() == 1 ? gain.factors[0] : gain.factors[k];
    }
    if (!matched && !applyGroupGain(gain))
      throw InputError(fmt::format(
          "--gain {}: the recipe reads no layer named \"{}\", and no layer it reads has a light "
          "group of that name (it reads: {})",
          gain.text, gain.pass, fmt::join(read, ", ")));
  }

  // --gain GROUP=... (e.g. key=1,0.9,0.8) or --gain PASS_GROUP=... (diffuse_key=-1): a light
  // group's share of a pass the recipe reads, regraded as a change on top of the pass:
  // PASS + (gain - 1) x PASS_GROUP, for every such pass. At gain 1 that is PASS bit for bit;
  // rebuilding PASS from its groups would not be (they sum to it only up to float rounding).
  bool applyGroupGain(const PassGain& gain) {
    bool matched = false;
    const size_t sourceCount = program_.sources.size();
    for (size_t i = 0; i < sourceCount; ++i) {
      const SourceRead source = program_.sources[i];  // a copy: sourceIndex grows the list
      if (source.file != 0) continue;
      // --gain names a group ("key") or one of its passes ("diffuse_key").
      const std::string groupLayer = gain.pass.rfind(lightGroupPassName(source.layer, ""), 0) == 0
                                         ? gain.pass
                                         : lightGroupPassName(source.layer, gain.pass);
      const std::vector<std::string>* channels = catalog_.findLayer("", groupLayer);
      if (!channels) continue;
      if (*channels != layerChannels_[i])
        throw InputError(fmt::format("--gain {}: light group layer \"{}\" has channels {}, but "
                                     "\"{}\" has {}",
                                     gain.text, groupLayer, fmt::join(*channels, ","),
                                     source.layer, fmt::join(layerChannels_[i], ",")));
      const std::vector<int> colors = colorChannels(*channels);
      if (gain.factors.size() != 1 && gain.factors.size() != colors.size())
        throw InputError(fmt::format("--gain {}: {} values, but layer \"{}\" has {} color channels",
                                     gain.text, gain.factors.size(), groupLayer, colors.size()));
      matched = true;
      std::vector<float> delta(channels->size(), 0.f);  // A stays
      for (size_t k = 0; k < colors.size(); ++k)
        delta[colors[k]] = (gain.factors.size() == 1 ? gain.factors[0] : gain.factors[k]) - 1.f;
      const int group = sourceIndex("", groupLayer, groupLayer, *channels);
      Regrade& regrade = regradeOf(static_cast<int>(i));
      CompiledValue value;
      value.kind = Kind::Source;
      value.index = group;
      value.channels = iota(static_cast<int>(channels->size()));
      regrade.step.inputs.push_back(value);
      regrade.weights.push_back(delta);
    }
    return matched;
  }

  // The step that regrades source `source` (created on first use): a weighted sum starting
  // from the pass itself, which every step reading the pass reads instead.
  Regrade& regradeOf(int source) {
    for (Regrade& r : regrades_)
      if (r.step.inputs.front().index == source) return r;
    const std::vector<std::string>& channels = layerChannels_[size_t(source)];
    Regrade regrade;
    CompiledStep& step = regrade.step;
    CompiledValue pass;
    pass.kind = Kind::Source;
    pass.index = source;
    pass.channels = iota(static_cast<int>(channels.size()));
    step.inputs.push_back(pass);
    regrade.weights.push_back(std::vector<float>(channels.size(), 1.f));
    program_.resultNames.push_back(program_.sources[size_t(source)].layer + " (light groups regraded)");
    program_.resultChannels.push_back(channels);
    step.result = static_cast<int>(program_.resultNames.size()) - 1;
    // Result channels are the layer's channels in order, so channel positions carry over.
    for (CompiledStep& s : program_.steps)
      for (CompiledValue& v : s.inputs)
        if (v.kind == Kind::Source && v.index == source) {
          v.kind = Kind::Result;
          v.index = step.result;
        }
    regrades_.push_back(std::move(regrade));
    return regrades_.back();
  }

  // Reads only the channels some step uses, in the layer's order, and points values at them.
  void finalizeSources() {
    std::vector<std::set<int>> used(program_.sources.size());
    for (const CompiledStep& s : program_.steps)
      for (const CompiledValue& v : s.inputs)
        if (v.kind == Kind::Source) used[v.index].insert(v.channels.begin(), v.channels.end());
    std::vector<std::map<int, int>> position(program_.sources.size());
    for (size_t i = 0; i < program_.sources.size(); ++i) {
      SourceRead& s = program_.sources[i];
      std::vector<ChannelRef>& strip = program_.fileChannels[s.file];
      s.firstChannel = static_cast<int>(strip.size());
      bool scaled = false;
      for (int c : used[i]) {
        position[i][c] = static_cast<int>(s.channels.size());
        s.channels.push_back(layerChannels_[i][c]);
        strip.push_back({s.layer, layerChannels_[i][c]});
        float f = fullScale_[i].empty() ? 1.f : fullScale_[i][c];
        s.scale.push_back(f);
        scaled |= f != 1.f;
      }
      if (!scaled) s.scale.clear();
    }
    for (CompiledStep& s : program_.steps)
      for (CompiledValue& v : s.inputs)
        if (v.kind == Kind::Source)
          for (int& c : v.channels) c = position[v.index][c];
  }

  const Recipe& recipe_;
  const LayerCatalog& catalog_;
  CompileContext context_;
  CompProgram program_;
  std::map<std::string, int> latest_;                    // result name -> newest result index
  std::vector<std::vector<std::string>> layerChannels_;  // per source: all channels of the layer
  std::vector<std::vector<float>> fullScale_;            // per source, per layer channel
  std::vector<Regrade> regrades_;                        // light-group regrading, run first
};

}  // namespace

PassGain parsePassGain(const std::string& text) {
  const std::string usage = "expected PASS=STOPS or PASS=R,G,B, e.g. diffuse=1 or key=1,0.9,0.8";
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(fmt::format("--gain '{}': {}", text, usage));
  PassGain gain;
  gain.pass = text.substr(0, eq);
  gain.text = text;
  std::vector<float> values;
  size_t start = eq + 1;
  while (true) {
    size_t comma = text.find(',', start);
    std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t used = 0;
    float v = 0.f;
    try {
      v = std::stof(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw InputError(fmt::format("--gain '{}': '{}' is not a number; {}", text, item, usage));
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() == 1) {
    gain.factors = {std::exp2(values[0])};
  } else if (values.size() == 3) {
    gain.factors = values;
  } else {
    throw InputError(fmt::format("--gain '{}': {} values; {}", text, values.size(), usage));
  }
  return gain;
}

CompProgram compileRecipe(const Recipe& recipe, const LayerCatalog& catalog,
                          const std::vector<PassGain>& gains) {
  return Compiler(recipe, catalog).compile(gains);
}

namespace {

ChannelView viewOf(const CompiledValue& v, const CompProgram& program,
                   const std::vector<float*>& fileStrips, const ResultSlots& slots,
                   const std::vector<std::vector<float>>& buffers) {
  ChannelView view;
  view.offset = v.channels;
  switch (v.kind) {
    case Kind::Source: {
      const SourceRead& s = program.sources[v.index];
      view.base = fileStrips[s.file];
      view.stride = program.fileChannels[s.file].size();
      for (int& o : view.offset) o += s.firstChannel;
      break;
    }
    case Kind::Result:
      view.base = buffers[size_t(slots.slotOf[size_t(v.index)])].data();
      view.stride = program.resultChannels[v.index].size();
      break;
    case Kind::Constant:
      view.base = v.constant.data();
      view.stride = 0;
      break;
  }
  return view;
}

}  // namespace

const float* StripEvaluator::run(const std::vector<float*>& fileStrips, size_t n) {
  const CompProgram& prog = program_;
  for (const SourceRead& s : prog.sources) {
    if (s.scale.empty()) continue;
    const size_t stride = prog.fileChannels[s.file].size();
    float* base = fileStrips[s.file] + s.firstChannel;
    for (size_t p = 0; p < n; ++p)
      for (size_t c = 0; c < s.scale.size(); ++c) base[p * stride + c] *= s.scale[c];
  }
  buffers_.resize(slots_.slotChannels.size());
  std::vector<ChannelView> views;
  for (const CompiledStep& step : prog.steps) {
    const int nch = static_cast<int>(prog.resultChannels[step.result].size());
    const size_t slot = size_t(slots_.slotOf[size_t(step.result)]);
    std::vector<float>& out = buffers_[slot];
    // Sized once for the largest result the slot holds: no reallocation between steps.
    const size_t need = n * size_t(slots_.slotChannels[slot]);
    if (out.size() < need) out.resize(need);
    views.clear();
    for (const CompiledValue& v : step.inputs)
      views.push_back(viewOf(v, prog, fileStrips, slots_, buffers_));
    step.kernel(views, out.data(), nch, n);
  }
  return buffers_[size_t(slots_.slotOf[size_t(prog.output)])].data();
}

}  // namespace pf
