// Compiles a recipe against the layers of its files into read sources and steps.
#include "comp/comp_program.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "comp/operations.h"
#include "core/error.h"
#include "io/exr_reader.h"

namespace pf {
namespace {

using Kind = CompiledValue::Kind;

// A value while compiling: what it refers to plus its channel names (for messages).
struct Img {
  CompiledValue value;
  std::vector<std::string> names;  // per channel; empty for constants
  std::string label;
  std::string path;

  bool isConstant() const { return value.kind == Kind::Constant; }
  int count() const { return static_cast<int>(value.channels.size()); }
  std::string describe() const {
    if (isConstant()) return fmt::format("constant ({} value{})", count(), count() == 1 ? "" : "s");
    return fmt::format("{} ({} channel{}: {})", label, count(), count() == 1 ? "" : "s",
                       fmt::join(names, ","));
  }
};

std::vector<int> iota(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

int findName(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<int> colorChannels(const std::vector<std::string>& names) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (names[i] != "A") out.push_back(i);
  return out;
}

// Picks channel positions of an image (composing with what it already refers to).
Img pick(const Img& img, const std::vector<int>& positions) {
  Img out = img;
  out.value.channels.clear();
  out.names.clear();
  for (int p : positions) {
    out.value.channels.push_back(img.value.channels[p]);
    if (!img.isConstant()) out.names.push_back(img.names[p]);
  }
  return out;
}

class Compiler {
 public:
  Compiler(const Recipe& recipe, const LayerCatalog& catalog) : recipe_(recipe), catalog_(catalog) {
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
    program_.steps.insert(program_.steps.begin(), regrades_.begin(), regrades_.end());
    finalizeSources();
    return std::move(program_);
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(
        recipe_.locate ? recipe_.locate(path) : SourceLocation{recipe_.origin, path, 0, 0}, what);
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

  Img resolve(const Operand& op) {
    Img img;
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

  // Brings operands to one channel count: one-channel images and one-value constants broadcast.
  std::vector<std::string> unify(std::vector<Img>& imgs, const std::string& opPath) const {
    const Img* shape = nullptr;
    for (const Img& img : imgs)
      if (!img.isConstant() && (!shape || img.count() > shape->count())) shape = &img;
    if (!shape) fail(opPath, "needs at least one image operand, not only constants");
    const Img reference = *shape;
    const int nch = reference.count();
    for (Img& img : imgs) {
      if (img.count() == nch) continue;
      if (img.count() != 1)
        fail(img.path, fmt::format("channel-count mismatch: {} against {}; counts must match or "
                                   "be 1 (select channels with {{\"name\", \"channels\"}})",
                                   img.describe(), reference.describe()));
      img = pick(img, std::vector<int>(nch, 0));
    }
    return reference.names;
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

  // Per-channel factors: `factors` (one, or one per color channel) on color channels, 1 on A.
  std::vector<float> colorWeights(const std::vector<std::string>& names,
                                  const std::vector<float>& factors, float scale,
                                  const std::string& path) const {
    std::vector<int> colors = colorChannels(names);
    if (!factors.empty() && factors.size() != 1 && factors.size() != colors.size())
      fail(path, fmt::format("{} gain values for {} color channels ({})", factors.size(),
                             colors.size(), fmt::join(names, ",")));
    std::vector<float> w(names.size(), 1.f);
    for (size_t k = 0; k < colors.size(); ++k)
      w[colors[k]] = scale * (factors.empty()       ? 1.f
                              : factors.size() == 1 ? factors[0]
                                                    : factors[k]);
    return w;
  }

  void step(const Operation& op) {
    CompiledStep s;
    s.kind = op.kind;
    std::vector<Img> in;
    for (const Operand& o : op.inputs) in.push_back(resolve(o));
    std::vector<std::string> channels;

    switch (op.kind) {
      case OpKind::Plus:
      case OpKind::Multiply:
      case OpKind::Subtract:
      case OpKind::Divide:
      case OpKind::MultiplyAdd:
        channels = unify(in, op.jsonPath);
        if (op.kind == OpKind::Plus)
          s.weights.assign(in.size(), std::vector<float>(channels.size(), 1.f));
        break;
      case OpKind::Exposure:
      case OpKind::Gain:
        if (in[0].isConstant()) fail(in[0].path, "must name an image");
        channels = in[0].names;
        s.kind = OpKind::Plus;
        s.weights = {op.kind == OpKind::Exposure
                         ? colorWeights(channels, {}, std::exp2(op.stops), op.jsonPath)
                         : colorWeights(channels, op.gain, 1.f, op.jsonPath + "/gain")};
        break;
      case OpKind::Remix: {
        for (const RemixTerm& t : op.terms) in.push_back(resolve(t.source));
        channels = unify(in, op.jsonPath);
        s.kind = OpKind::Plus;
        for (size_t i = 0; i < op.terms.size(); ++i)
          s.weights.push_back(colorWeights(channels, op.terms[i].gain, std::exp2(op.terms[i].stops),
                                           op.terms[i].source.jsonPath));
        break;
      }
      case OpKind::AoMultiply: {
        const Img& term = in[0];
        if (term.isConstant()) fail(term.path, "must name an image");
        channels = term.names;
        std::vector<int> colors = colorChannels(channels);
        std::vector<int> occColors =
            in[1].isConstant() ? iota(in[1].count()) : colorChannels(in[1].names);
        if (occColors.size() != 1 && occColors.size() != colors.size())
          fail(in[1].path,
               fmt::format("occlusion {} must have 1 or {} color channels to multiply {}",
                           in[1].describe(), colors.size(), term.describe()));
        std::vector<int> positions;
        for (size_t c = 0, k = 0; c < channels.size(); ++c)
          positions.push_back(channels[c] == "A" ? occColors[0]
                                                 : occColors[occColors.size() == 1 ? 0 : k++]);
        in[1] = pick(in[1], positions);
        s.alphaChannel = findName(channels, "A");
        s.strength = op.strength;
        break;
      }
      case OpKind::Over: {
        const Img& fg = in[0];
        if (fg.isConstant()) fail(fg.path, "must name an image");
        channels = fg.names;
        s.alphaChannel = findName(channels, "A");
        if (s.alphaChannel < 0)
          fail(fg.path, fmt::format("over needs the foreground's alpha, but {} has no A channel "
                                    "(add one with copy_alpha)",
                                    fg.describe()));
        const int nch = static_cast<int>(channels.size());
        const int plateCount = in[1].count();
        if (plateCount != nch) {
          if (plateCount != nch - 1 && plateCount != 1)
            fail(in[1].path,
                 fmt::format("plate {} does not fit foreground {}: it needs {} channels "
                             "(or {} without alpha, or 1)",
                             in[1].describe(), fg.describe(), nch, nch - 1));
          std::vector<int> positions;
          for (int c = 0, k = 0; c < nch; ++c)
            positions.push_back(c == s.alphaChannel ? 0 : plateCount == 1 ? 0 : k++);
          in[1] = pick(in[1], positions);
          s.plateIsOpaque = true;
        }
        break;
      }
      case OpKind::CopyAlpha: {
        const Img& base = in[0];
        if (base.isConstant()) fail(base.path, "must name an image");
        const Img& from = in[1];
        int alpha = from.isConstant() ? (from.count() == 1 ? 0 : -1) : findName(from.names, "A");
        if (alpha < 0 && from.count() == 1) alpha = 0;
        if (alpha < 0) fail(from.path, fmt::format("{} has no A channel to copy", from.describe()));
        s.kind = OpKind::Shuffle;
        std::vector<Img> perChannel;
        for (int c : colorChannels(base.names)) {
          perChannel.push_back(pick(base, {c}));
          channels.push_back(base.names[c]);
        }
        perChannel.push_back(pick(from, {alpha}));
        channels.push_back("A");
        in = std::move(perChannel);
        break;
      }
      case OpKind::Shuffle: {
        static const char* kDefaultNames[] = {"R", "G", "B", "A"};
        in.clear();
        for (size_t i = 0; i < op.shuffle.size(); ++i) {
          Img img = resolve(op.shuffle[i].source);
          if (img.count() != 1)
            fail(img.path, "each shuffle channel is one channel name or one number");
          in.push_back(img);
          channels.push_back(op.channelNames.empty() ? kDefaultNames[i] : op.channelNames[i]);
        }
        break;
      }
    }
    for (const Img& img : in) s.inputs.push_back(img.value);
    s.result = addResult(op, std::move(channels));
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
      const std::string groupLayer = gain.pass.rfind(source.layer + "_", 0) == 0
                                         ? gain.pass
                                         : source.layer + "_" + gain.pass;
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
      CompiledStep& step = regradeOf(static_cast<int>(i));
      CompiledValue value;
      value.kind = Kind::Source;
      value.index = group;
      value.channels = iota(static_cast<int>(channels->size()));
      step.inputs.push_back(value);
      step.weights.push_back(delta);
    }
    return matched;
  }

  // The step that regrades source `source` (created on first use): a weighted sum starting
  // from the pass itself, which every step reading the pass reads instead.
  CompiledStep& regradeOf(int source) {
    for (CompiledStep& r : regrades_)
      if (r.inputs.front().index == source) return r;
    const std::vector<std::string>& channels = layerChannels_[size_t(source)];
    CompiledStep step;
    step.kind = OpKind::Plus;
    CompiledValue pass;
    pass.kind = Kind::Source;
    pass.index = source;
    pass.channels = iota(static_cast<int>(channels.size()));
    step.inputs.push_back(pass);
    step.weights.push_back(std::vector<float>(channels.size(), 1.f));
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
    regrades_.push_back(std::move(step));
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
  CompProgram program_;
  std::map<std::string, int> latest_;                    // result name -> newest result index
  std::vector<std::vector<std::string>> layerChannels_;  // per source: all channels of the layer
  std::vector<std::vector<float>> fullScale_;            // per source, per layer channel
  std::vector<CompiledStep> regrades_;                   // light-group regrading, run first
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
    switch (step.kind) {
      case OpKind::Plus:
        weightedSum(views, step.weights, out.data(), nch, n);
        break;
      case OpKind::Multiply:
        product(views, out.data(), nch, n);
        break;
      case OpKind::Subtract:
        subtract(views[0], views[1], out.data(), nch, n);
        break;
      case OpKind::Divide:
        divide(views[0], views[1], out.data(), nch, n);
        break;
      case OpKind::MultiplyAdd:
        multiplyAdd(views[0], views[1], views[2], out.data(), nch, n);
        break;
      case OpKind::AoMultiply:
        aoMultiply(views[0], views[1], step.strength, step.alphaChannel, out.data(), nch, n);
        break;
      case OpKind::Over:
        over(views[0], views[1], step.alphaChannel, step.plateIsOpaque, out.data(), nch, n);
        break;
      case OpKind::Shuffle:
        shuffle(views, out.data(), n);
        break;
      case OpKind::Exposure:
      case OpKind::Gain:
      case OpKind::Remix:
      case OpKind::CopyAlpha:
        break;  // lowered to Plus / Shuffle by the compiler
    }
  }
  return buffers_[size_t(slots_.slotOf[size_t(prog.output)])].data();
}

}  // namespace pf
