#include "comp/recipe_parse.h"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.h"

namespace pf {

const char* toString(OpKind kind) {
  switch (kind) {
    case OpKind::Plus:
      return "plus";
    case OpKind::Multiply:
      return "multiply";
    case OpKind::Subtract:
      return "subtract";
    case OpKind::Divide:
      return "divide";
    case OpKind::MultiplyAdd:
      return "multiply_add";
    case OpKind::Exposure:
      return "exposure";
    case OpKind::Gain:
      return "gain";
    case OpKind::Remix:
      return "remix";
    case OpKind::AoMultiply:
      return "ao";
    case OpKind::Over:
      return "over";
    case OpKind::CopyAlpha:
      return "copy_alpha";
    case OpKind::Shuffle:
      return "shuffle";
  }
  return "?";
}

namespace {

using nlohmann::json;

constexpr OpKind kAllOps[] = {OpKind::Plus,   OpKind::Multiply,    OpKind::Subtract,
                              OpKind::Divide, OpKind::MultiplyAdd, OpKind::Exposure,
                              OpKind::Gain,   OpKind::Remix,       OpKind::AoMultiply,
                              OpKind::Over,   OpKind::CopyAlpha,   OpKind::Shuffle};

// The keys each operation accepts besides "op" and "out".
std::set<std::string> keysOf(OpKind kind) {
  switch (kind) {
    case OpKind::Plus:
    case OpKind::Multiply:
      return {"inputs"};
    case OpKind::Subtract:
    case OpKind::Divide:
      return {"a", "b"};
    case OpKind::MultiplyAdd:
      return {"a", "b", "c"};
    case OpKind::Exposure:
      return {"in", "stops"};
    case OpKind::Gain:
      return {"in", "gain"};
    case OpKind::Remix:
      return {"terms"};
    case OpKind::AoMultiply:
      return {"in", "occlusion", "strength"};
    case OpKind::Over:
      return {"in", "plate"};
    case OpKind::CopyAlpha:
      return {"in", "from"};
    case OpKind::Shuffle:
      return {"in", "channels", "names"};
  }
  return {};
}

class Parser {
 public:
  Parser(std::string origin, std::string baseDir)
      : origin_(std::move(origin)), baseDir_(std::move(baseDir)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(SourceLocation{origin_, path.empty() ? "/" : path, 0, 0}, what);
  }

  Recipe parse(const json& root) {
    if (!root.is_object()) fail("", "a recipe is a JSON object");
    checkKeys(root, "", {"passforge_recipe", "description", "layers", "operations", "output"});
    Recipe recipe;
    recipe.origin = origin_;
    if (root.contains("passforge_recipe")) {
      const json& v = root["passforge_recipe"];
      if (!v.is_number_integer() || v.get<int>() != 1)
        fail("/passforge_recipe", "unsupported recipe version " + v.dump() + " (expected 1)");
    }
    if (root.contains("description"))
      recipe.description = string(root["description"], "/description");
    if (root.contains("layers")) {
      const json& layers = root["layers"];
      if (!layers.is_object())
        fail("/layers", "expected an object mapping recipe names to layer names in the file");
      for (auto it = layers.begin(); it != layers.end(); ++it)
        recipe.layerNames[it.key()] = string(it.value(), "/layers/" + escape(it.key()));
    }
    if (!root.contains("operations")) fail("", "missing \"operations\"");
    const json& ops = root["operations"];
    if (!ops.is_array() || ops.empty()) fail("/operations", "expected a non-empty array");
    for (size_t i = 0; i < ops.size(); ++i)
      recipe.operations.push_back(operation(ops[i], "/operations/" + std::to_string(i)));
    recipe.output =
        root.contains("output") ? string(root["output"], "/output") : recipe.operations.back().out;
    if (recipe.output.empty()) fail("/output", "must name a result");
    return recipe;
  }

 private:
  // JSON-pointer escaping of one path segment (RFC 6901).
  static std::string escape(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
  }

  void checkKeys(const json& obj, const std::string& path,
                 const std::set<std::string>& allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (allowed.count(it.key())) continue;
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      fail(path + "/" + escape(it.key()),
           "unknown key \"" + it.key() + "\" (expected " + list + ")");
    }
  }

  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

  float number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + v.dump());
    double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > 3.0e38) fail(path, "number out of range: " + v.dump());
    return static_cast<float>(d);
  }

  // A number or an array of numbers.
  std::vector<float> numbers(const json& v, const std::string& path) const {
    if (v.is_number()) return {number(v, path)};
    if (!v.is_array() || v.empty()) fail(path, "expected a number or an array of numbers");
    std::vector<float> out;
    for (size_t i = 0; i < v.size(); ++i)
      out.push_back(number(v[i], path + "/" + std::to_string(i)));
    return out;
  }

  std::string resolveFile(const std::string& file) const {
    if (file.empty() || baseDir_.empty() || std::filesystem::path(file).is_absolute()) return file;
    return (std::filesystem::path(baseDir_) / file).lexically_normal().string();
  }

  Operand operand(const json& v, const std::string& path) const {
    Operand op;
    op.jsonPath = path;
    if (v.is_string()) {
      op.name = v.get<std::string>();
      if (op.name.empty()) fail(path, "empty name");
    } else if (v.is_number() || v.is_array()) {
      op.constant = numbers(v, path);
    } else if (v.is_object()) {
      checkKeys(v, path, {"name", "file", "channels"});
      if (!v.contains("name")) fail(path, "missing \"name\"");
      op.name = string(v["name"], path + "/name");
      if (op.name.empty()) fail(path + "/name", "empty name");
      if (v.contains("file")) op.file = resolveFile(string(v["file"], path + "/file"));
      if (v.contains("channels")) {
        const json& ch = v["channels"];
        if (!ch.is_array() || ch.empty())
          fail(path + "/channels", "expected an array of channel names");
        for (size_t i = 0; i < ch.size(); ++i)
          op.channels.push_back(string(ch[i], path + "/channels/" + std::to_string(i)));
      }
    } else {
      fail(path, "expected a layer name, a number, an array of numbers or {\"name\": ...}, got " +
                     v.dump());
    }
    return op;
  }

  Operand required(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.contains(key)) fail(path, "missing \"" + key + "\"");
    return operand(obj[key], path + "/" + key);
  }

  Operand optionalName(const json& obj, const std::string& key, const std::string& path,
                       const std::string& fallback) const {
    if (obj.contains(key)) return operand(obj[key], path + "/" + key);
    Operand op;
    op.name = fallback;
    op.jsonPath = path;
    return op;
  }

  ShuffleChannel shuffleChannel(const json& v, const std::string& path, const json& op,
                                const std::string& opPath) const {
    ShuffleChannel sc;
    if (v.is_number()) {
      sc.source.constant = {number(v, path)};
      sc.source.jsonPath = path;
    } else if (v.is_string()) {
      if (!op.contains("in")) fail(path, "a channel name needs the operation's \"in\" image");
      sc.source = operand(op["in"], opPath + "/in");
      if (sc.source.isConstant()) fail(opPath + "/in", "must name an image");
      sc.source.channels = {v.get<std::string>()};
      sc.source.jsonPath = path;
    } else if (v.is_object()) {
      checkKeys(v, path, {"name", "file", "channel"});
      if (!v.contains("channel")) fail(path, "missing \"channel\"");
      if (!v.contains("name")) {
        if (!op.contains("in")) fail(path, "missing \"name\" (and the operation has no \"in\")");
        sc.source = operand(op["in"], opPath + "/in");
      } else {
        sc.source = operand(v.contains("file") ? json{{"name", v["name"]}, {"file", v["file"]}}
                                               : json{{"name", v["name"]}},
                            path);
      }
      sc.source.channels = {string(v["channel"], path + "/channel")};
      sc.source.jsonPath = path;
    } else {
      fail(path, "expected a channel name, a number or {\"name\", \"channel\"}");
    }
    return sc;
  }

  Operation operation(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "an operation is an object with an \"op\" key");
    if (!v.contains("op")) fail(path, "missing \"op\"");
    std::string opName = string(v["op"], path + "/op");
    Operation op;
    op.jsonPath = path;
    bool known = false;
    for (OpKind k : kAllOps)
      if (opName == toString(k)) op.kind = k, known = true;
    if (!known) {
      std::string list;
      for (OpKind k : kAllOps) list += (list.empty() ? "" : ", ") + std::string(toString(k));
      fail(path + "/op", "unknown operation \"" + opName + "\" (known: " + list + ")");
    }
    std::set<std::string> allowed = keysOf(op.kind);
    allowed.insert({"op", "out"});
    checkKeys(v, path, allowed);

    switch (op.kind) {
      case OpKind::Plus:
      case OpKind::Multiply: {
        if (!v.contains("inputs")) fail(path, "missing \"inputs\"");
        const json& in = v["inputs"];
        if (!in.is_array() || in.empty()) fail(path + "/inputs", "expected a non-empty array");
        for (size_t i = 0; i < in.size(); ++i)
          op.inputs.push_back(operand(in[i], path + "/inputs/" + std::to_string(i)));
        break;
      }
      case OpKind::Subtract:
      case OpKind::Divide:
        op.inputs = {required(v, "a", path), required(v, "b", path)};
        break;
      case OpKind::MultiplyAdd:
        op.inputs = {required(v, "a", path), required(v, "b", path), required(v, "c", path)};
        break;
      case OpKind::Exposure:
        op.inputs = {required(v, "in", path)};
        if (!v.contains("stops")) fail(path, "missing \"stops\"");
        op.stops = number(v["stops"], path + "/stops");
        break;
      case OpKind::Gain:
        op.inputs = {required(v, "in", path)};
        if (!v.contains("gain")) fail(path, "missing \"gain\"");
        op.gain = numbers(v["gain"], path + "/gain");
        break;
      case OpKind::Remix: {
        if (!v.contains("terms")) fail(path, "missing \"terms\"");
        const json& terms = v["terms"];
        if (!terms.is_array() || terms.empty()) fail(path + "/terms", "expected a non-empty array");
        for (size_t i = 0; i < terms.size(); ++i) {
          std::string tp = path + "/terms/" + std::to_string(i);
          const json& t = terms[i];
          RemixTerm term;
          if (t.is_object()) {
            checkKeys(t, tp, {"in", "stops", "gain"});
            term.source = required(t, "in", tp);
            if (t.contains("stops")) term.stops = number(t["stops"], tp + "/stops");
            if (t.contains("gain")) term.gain = numbers(t["gain"], tp + "/gain");
          } else {
            term.source = operand(t, tp);
          }
          op.terms.push_back(std::move(term));
        }
        break;
      }
      case OpKind::AoMultiply:
        op.inputs = {required(v, "in", path), optionalName(v, "occlusion", path, "occlusion")};
        if (v.contains("strength")) op.strength = number(v["strength"], path + "/strength");
        break;
      case OpKind::Over:
        op.inputs = {required(v, "in", path), required(v, "plate", path)};
        break;
      case OpKind::CopyAlpha:
        op.inputs = {required(v, "in", path), optionalName(v, "from", path, "beauty")};
        break;
      case OpKind::Shuffle: {
        if (!v.contains("channels")) fail(path, "missing \"channels\"");
        const json& ch = v["channels"];
        if (!ch.is_array() || ch.empty()) fail(path + "/channels", "expected a non-empty array");
        for (size_t i = 0; i < ch.size(); ++i)
          op.shuffle.push_back(
              shuffleChannel(ch[i], path + "/channels/" + std::to_string(i), v, path));
        if (v.contains("names")) {
          const json& names = v["names"];
          if (!names.is_array() || names.size() != ch.size())
            fail(path + "/names",
                 fmt::format("expected {} channel names, one per channel", ch.size()));
          for (size_t i = 0; i < names.size(); ++i)
            op.channelNames.push_back(string(names[i], path + "/names/" + std::to_string(i)));
        } else if (ch.size() > 4) {
          fail(path + "/names", "more than 4 channels need explicit \"names\"");
        }
        break;
      }
    }

    if (v.contains("out")) {
      op.out = string(v["out"], path + "/out");
      if (op.out.empty()) fail(path + "/out", "empty result name");
    } else {
      const Operand* first = op.kind == OpKind::Remix ? &op.terms[0].source
                             : op.inputs.empty()      ? nullptr
                                                      : &op.inputs[0];
      if (!first || first->isConstant() || !first->file.empty())
        fail(path, "missing \"out\" (the result's name)");
      op.out = first->name;  // modify in place: later operands see the new image
    }
    return op;
  }

  std::string origin_;
  std::string baseDir_;
};

// Byte offset -> 1-based line and column.
void lineColumn(const std::string& text, size_t offset, int& line, int& column) {
  line = 1;
  column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

}  // namespace

Recipe parseRecipe(const std::string& jsonText, const std::string& origin,
                   const std::string& baseDir) {
  json root;
  try {
    root = json::parse(jsonText);
  } catch (const json::parse_error& e) {
    SourceLocation where{origin, "", 0, 0};
    lineColumn(jsonText, e.byte > 0 ? e.byte - 1 : 0, where.line, where.column);
    std::string what = e.what();
    // nlohmann prefixes "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    size_t colon = what.find(": ");
    throw InputError(
        where, "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
  return Parser(origin, baseDir).parse(root);
}

Recipe loadRecipeFile(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream contents;
  if (in) contents << in.rdbuf();
  if (!in || in.bad())
    throw InputError(SourceLocation{path, "", 0, 0}, "cannot read the recipe file");
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (text) *text = contents.str();
  return parseRecipe(contents.str(), path, dir);
}

}  // namespace pf
