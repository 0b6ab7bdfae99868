// Recipe JSON -> Recipe, with located errors for every bad key and value.
#include "comp/recipe_parse.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/exr_names.h"
#include "core/input_file.h"
#include "core/json_source.h"
#include "core/limits.h"

namespace pf {

namespace {

// Each operation's name and the keys it accepts besides "op" and "out".
struct OpSyntax {
  OpKind kind;
  const char* name;
  std::set<std::string> keys;
};

const std::vector<OpSyntax>& opSyntax() {
  static const std::vector<OpSyntax> table{
      {OpKind::Plus, "plus", {"inputs"}},
      {OpKind::Multiply, "multiply", {"inputs"}},
      {OpKind::Subtract, "subtract", {"a", "b"}},
      {OpKind::Divide, "divide", {"a", "b"}},
      {OpKind::MultiplyAdd, "multiply_add", {"a", "b", "c"}},
      {OpKind::Exposure, "exposure", {"in", "stops"}},
      {OpKind::Gain, "gain", {"in", "gain"}},
      {OpKind::Remix, "remix", {"terms"}},
      {OpKind::AoMultiply, "ao", {"in", "occlusion", "strength"}},
      {OpKind::Over, "over", {"in", "plate"}},
      {OpKind::CopyAlpha, "copy_alpha", {"in", "from"}},
      {OpKind::Shuffle, "shuffle", {"in", "channels", "names"}},
  };
  return table;
}

const OpSyntax* syntaxOf(OpKind kind) {
  for (const OpSyntax& op : opSyntax())
    if (op.kind == kind) return &op;
  return nullptr;
}

}  // namespace

const char* toString(OpKind kind) {
  const OpSyntax* op = syntaxOf(kind);
  return op ? op->name : "?";
}

namespace {

using nlohmann::json;

class Parser {
 public:
  Parser(const JsonSource& source, std::string baseDir)
      : source_(source), baseDir_(std::move(baseDir)) {}

  // Recipes call the root "/" in messages.
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    SourceLocation where = source_.locate(path);
    if (where.jsonPath.empty()) where.jsonPath = "/";
    throw InputError(where, what);
  }
  [[noreturn]] void fail(const JsonNode& v, const std::string& what) const { fail(v.path(), what); }

  Recipe parse(const JsonNode& root) {
    if (!root.json().is_object()) fail(root, "a recipe is a JSON object");
    checkKeys(root, {"passforge_recipe", "description", "layers", "operations", "output"});
    Recipe recipe;
    recipe.origin = source_.fileName();
    if (root.has("passforge_recipe")) {
      const json& v = root["passforge_recipe"].json();
      if (!v.is_number_integer() || v.get<int>() != 1)
        fail("/passforge_recipe", "unsupported recipe version " + jsonExcerpt(v) + " (expected 1)");
    }
    if (root.has("description")) recipe.description = string(root["description"]);
    if (root.has("layers")) {
      const JsonNode layers = root["layers"];
      if (!layers.json().is_object())
        fail(layers, "expected an object mapping recipe names to layer names in the file");
      for (const auto& item : layers.json().items())
        recipe.layerNames[item.key()] = string(layers[item.key()]);
    }
    if (!root.has("operations")) fail(root, "missing \"operations\"");
    const JsonNode ops = root["operations"];
    if (!ops.json().is_array() || ops.json().empty()) fail(ops, "expected a non-empty array");
    checkOperationCount(ops);
    recipe.operations.reserve(ops.size());
    for (size_t i = 0; i < ops.size(); ++i) recipe.operations.push_back(operation(ops[i]));
    recipe.output = root.has("output") ? string(root["output"]) : recipe.operations.back().out;
    if (recipe.output.empty()) fail("/output", "must name a result");
    return recipe;
  }

 private:
  // Before any operation is parsed: each one costs a compiled step, and its result a buffer.
  void checkOperationCount(const JsonNode& ops) const {
    const double limit = limitValue(Limit::RecipeOperations);
    if (double(ops.size()) <= limit) return;
    const size_t first = size_t(limit);  // the first operation over the limit
    fail(ops[first], fmt::format("the recipe has {} operations, more than the {} limit of {}; {}",
                                 ops.size(), limitDef(Limit::RecipeOperations).name, first,
                                 limitHint(Limit::RecipeOperations)));
  }

  void checkKeys(const JsonNode& obj, const std::set<std::string>& allowed) const {
    std::vector<std::string> keys(allowed.begin(), allowed.end());
    if (std::optional<std::string> key = obj.unknownKey(keys))
      fail(obj[*key], fmt::format("unknown key \"{}\" (expected {})", *key, fmt::join(keys, ", ")));
  }

  std::string string(const JsonNode& v) const {
    if (!v.json().is_string()) fail(v, "expected a string, got " + jsonExcerpt(v.json()));
    return v.json().get<std::string>();
  }

  float number(const JsonNode& v) const {
    if (!v.json().is_number()) fail(v, "expected a number, got " + jsonExcerpt(v.json()));
    double d = v.json().get<double>();
    if (!std::isfinite(d) || std::fabs(d) > 3.0e38)
      fail(v, "number out of range: " + jsonExcerpt(v.json()));
    return static_cast<float>(d);
  }

  // A number or an array of numbers.
  std::vector<float> numbers(const JsonNode& v) const {
    if (v.json().is_number()) return {number(v)};
    if (!v.json().is_array() || v.json().empty())
      fail(v, "expected a number or an array of numbers");
    std::vector<float> out;
    for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i]));
    return out;
  }

  std::string resolveFile(const std::string& file) const {
    if (file.empty() || baseDir_.empty() || std::filesystem::path(file).is_absolute()) return file;
    return (std::filesystem::path(baseDir_) / file).lexically_normal().string();
  }

  // The "name" and optional "file" and "view" of an object operand (its keys already checked).
  Operand namedOperand(const JsonNode& v) const {
    Operand op;
    op.jsonPath = v.path();
    if (!v.has("name")) fail(v, "missing \"name\"");
    op.name = string(v["name"]);
    if (op.name.empty()) fail(v["name"], "empty name");
    if (v.has("file")) op.file = resolveFile(string(v["file"]));
    if (v.has("view")) {
      op.view = string(v["view"]);
      if (op.view.empty()) fail(v["view"], "empty view");
    }
    return op;
  }

  Operand operand(const JsonNode& v) const {
    const json& j = v.json();
    Operand op;
    op.jsonPath = v.path();
    if (j.is_string()) {
      op.name = j.get<std::string>();
      if (op.name.empty()) fail(v, "empty name");
    } else if (j.is_number() || j.is_array()) {
      op.constant = numbers(v);
    } else if (j.is_object()) {
      checkKeys(v, {"name", "file", "view", "channels"});
      op = namedOperand(v);
      if (v.has("channels")) {
        const JsonNode ch = v["channels"];
        if (!ch.json().is_array() || ch.json().empty())
          fail(ch, "expected an array of channel names");
        for (size_t i = 0; i < ch.size(); ++i) op.channels.push_back(string(ch[i]));
      }
    } else {
      fail(v, "expected a layer name, a number, an array of numbers or {\"name\": ...}, got " +
                  jsonExcerpt(j));
    }
    return op;
  }

  Operand required(const JsonNode& obj, const std::string& key) const {
    if (!obj.has(key)) fail(obj, "missing \"" + key + "\"");
    return operand(obj[key]);
  }

  Operand optionalName(const JsonNode& obj, const std::string& key,
                       const std::string& fallback) const {
    if (obj.has(key)) return operand(obj[key]);
    Operand op;
    op.name = fallback;
    op.jsonPath = obj.path();
    return op;
  }

  ShuffleChannel shuffleChannel(const JsonNode& v, const JsonNode& op) const {
    ShuffleChannel sc;
    const json& j = v.json();
    if (j.is_number()) {
      sc.source.constant = {number(v)};
      sc.source.jsonPath = v.path();
    } else if (j.is_string()) {
      if (!op.has("in")) fail(v, "a channel name needs the operation's \"in\" image");
      sc.source = operand(op["in"]);
      if (sc.source.isConstant()) fail(op["in"], "must name an image");
      sc.source.channels = {j.get<std::string>()};
      sc.source.jsonPath = v.path();
    } else if (j.is_object()) {
      checkKeys(v, {"name", "file", "view", "channel"});
      if (!v.has("channel")) fail(v, "missing \"channel\"");
      if (!v.has("name")) {
        if (!op.has("in")) fail(v, "missing \"name\" (and the operation has no \"in\")");
        sc.source = operand(op["in"]);
      } else {
        sc.source = namedOperand(v);
      }
      sc.source.channels = {string(v["channel"])};
      sc.source.jsonPath = v.path();
    } else {
      fail(v, "expected a channel name, a number or {\"name\", \"channel\"}");
    }
    return sc;
  }

  Operation operation(const JsonNode& v) const {
    const std::string& path = v.path();
    if (!v.json().is_object()) fail(v, "an operation is an object with an \"op\" key");
    if (!v.has("op")) fail(v, "missing \"op\"");
    std::string opName = string(v["op"]);
    Operation op;
    op.jsonPath = path;
    const OpSyntax* syntax = nullptr;
    std::vector<std::string> known;
    for (const OpSyntax& candidate : opSyntax()) {
      if (opName == candidate.name) syntax = &candidate;
      known.push_back(candidate.name);
    }
    if (!syntax)
      fail(v["op"],
           fmt::format("unknown operation \"{}\" (known: {})", opName, fmt::join(known, ", ")));
    op.kind = syntax->kind;
    std::set<std::string> allowed = syntax->keys;
    allowed.insert({"op", "out"});
    checkKeys(v, allowed);

    switch (op.kind) {
      case OpKind::Plus:
      case OpKind::Multiply: {
        if (!v.has("inputs")) fail(v, "missing \"inputs\"");
        const JsonNode in = v["inputs"];
        if (!in.json().is_array() || in.json().empty()) fail(in, "expected a non-empty array");
        for (size_t i = 0; i < in.size(); ++i) op.inputs.push_back(operand(in[i]));
        break;
      }
      case OpKind::Subtract:
      case OpKind::Divide:
        op.inputs = {required(v, "a"), required(v, "b")};
        break;
      case OpKind::MultiplyAdd:
        op.inputs = {required(v, "a"), required(v, "b"), required(v, "c")};
        break;
      case OpKind::Exposure:
        op.inputs = {required(v, "in")};
        if (!v.has("stops")) fail(v, "missing \"stops\"");
        op.stops = number(v["stops"]);
        break;
      case OpKind::Gain:
        op.inputs = {required(v, "in")};
        if (!v.has("gain")) fail(v, "missing \"gain\"");
        op.gain = numbers(v["gain"]);
        break;
      case OpKind::Remix: {
        if (!v.has("terms")) fail(v, "missing \"terms\"");
        const JsonNode terms = v["terms"];
        if (!terms.json().is_array() || terms.json().empty())
          fail(terms, "expected a non-empty array");
        for (size_t i = 0; i < terms.size(); ++i) {
          const JsonNode t = terms[i];
          RemixTerm term;
          if (t.json().is_object()) {
            checkKeys(t, {"in", "stops", "gain"});
            term.source = required(t, "in");
            if (t.has("stops")) term.stops = number(t["stops"]);
            if (t.has("gain")) term.gain = numbers(t["gain"]);
          } else {
            term.source = operand(t);
          }
          op.terms.push_back(std::move(term));
        }
        break;
      }
      case OpKind::AoMultiply:
        op.inputs = {required(v, "in"), optionalName(v, "occlusion", "occlusion")};
        if (v.has("strength")) op.strength = number(v["strength"]);
        break;
      case OpKind::Over:
        op.inputs = {required(v, "in"), required(v, "plate")};
        break;
      case OpKind::CopyAlpha:
        op.inputs = {required(v, "in"), optionalName(v, "from", "beauty")};
        break;
      case OpKind::Shuffle: {
        if (!v.has("channels")) fail(v, "missing \"channels\"");
        const JsonNode ch = v["channels"];
        if (!ch.json().is_array() || ch.json().empty()) fail(ch, "expected a non-empty array");
        for (size_t i = 0; i < ch.size(); ++i) op.shuffle.push_back(shuffleChannel(ch[i], v));
        if (v.has("names")) {
          const JsonNode names = v["names"];
          if (!names.json().is_array() || names.size() != ch.size())
            fail(names, fmt::format("expected {} channel names, one per channel", ch.size()));
          for (size_t i = 0; i < names.size(); ++i) {
            op.channelNames.push_back(string(names[i]));
            // They name the output's channels: the EXR writer would refuse them after the work.
            if (const std::string why = exrNameProblem(op.channelNames.back()); !why.empty())
              fail(names[i], "the channel name " + why);
          }
        } else if (ch.size() > 4) {
          fail(path + "/names", "more than 4 channels need explicit \"names\"");
        }
        break;
      }
    }

    if (v.has("out")) {
      op.out = string(v["out"]);
      if (op.out.empty()) fail(v["out"], "empty result name");
    } else {
      const Operand* first = op.kind == OpKind::Remix ? &op.terms[0].source
                             : op.inputs.empty()      ? nullptr
                                                      : &op.inputs[0];
      if (!first || first->isConstant() || !first->file.empty())
        fail(v, "missing \"out\" (the result's name)");
      op.out = first->name;  // modify in place: later operands see the new image
    }
    return op;
  }

  const JsonSource& source_;
  std::string baseDir_;
};

}  // namespace

Recipe parseRecipe(const std::string& jsonText, const std::string& origin,
                   const std::string& baseDir) {
  auto source = std::make_shared<const JsonSource>(jsonText, origin, "invalid JSON: ");
  Recipe recipe = Parser(*source, baseDir).parse(JsonNode(*source, source->root(), ""));
  recipe.locate = [source](const std::string& path) {
    SourceLocation where = source->locate(path);
    if (where.jsonPath.empty()) where.jsonPath = "/";
    return where;
  };
  return recipe;
}

Recipe loadRecipeFile(const std::string& path, std::string* text) {
  const std::string contents = readInputFile(path, "recipe file", Limit::TextFile);
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (text) *text = contents;
  return parseRecipe(contents, path, dir);
}

}  // namespace pf
