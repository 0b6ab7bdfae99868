// Recipe JSON -> Recipe, with located errors for every bad key and value.
#include "comp/recipe_parse.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "comp/comp_operation.h"
#include "comp/recipe_reader.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/json_object_reader.h"
#include "core/json_source.h"
#include "core/limits.h"

namespace pf {

namespace {

using nlohmann::json;

class Parser {
 public:
  Parser(const JsonSource& source, std::string baseDir)
      : source_(source), reader_(source, baseDir) {}

  Recipe parse(const JsonNode& rootNode) {
    if (!rootNode.json().is_object()) reader_.fail(rootNode, "a recipe is a JSON object");
    JsonObjectReader root(rootNode, "the recipe");
    const std::optional<JsonNode> version = root.find("passforge_recipe");
    const std::optional<JsonNode> description = root.find("description");
    const std::optional<JsonNode> layers = root.find("layers");
    root.find("operations");  // read below, once the keys are known to be right
    const std::optional<JsonNode> output = root.find("output");
    root.reportUnread();  // before the values: a misspelt key is named first
    Recipe recipe;
    recipe.origin = source_.fileName();
    if (version) {
      const json& v = version->json();
      if (!v.is_number_integer() || v.get<int>() != 1)
        reader_.fail(*version, "unsupported recipe version " + jsonExcerpt(v) + " (expected 1)");
    }
    if (description) recipe.description = reader_.string(*description);
    if (layers) {
      if (!layers->json().is_object())
        reader_.fail(*layers, "expected an object mapping recipe names to layer names in the file");
      for (const auto& item : layers->json().items())
        recipe.layerNames[item.key()] = reader_.string((*layers)[item.key()]);
    }
    const JsonNode ops = reader_.nonEmptyArray(root, "operations");
    checkOperationCount(ops);
    recipe.operations.reserve(ops.size());
    for (size_t i = 0; i < ops.size(); ++i) recipe.operations.push_back(operation(ops[i]));
    recipe.output = output ? reader_.string(*output) : recipe.operations.back().out;
    if (recipe.output.empty()) reader_.fail("/output", "must name a result");
    return recipe;
  }

 private:
  // Before any operation is parsed: each one costs a compiled step, and its result a buffer.
  void checkOperationCount(const JsonNode& ops) const {
    const double limit = limitValue(Limit::RecipeOperations);
    if (double(ops.size()) <= limit) return;
    const size_t first = size_t(limit);  // the first operation over the limit
    reader_.fail(ops[first],
                 fmt::format("the recipe has {} operations, more than the {} limit of {}; {}",
                             ops.size(), limitDef(Limit::RecipeOperations).name, first,
                             limitHint(Limit::RecipeOperations)));
  }

  // "op" picks the operation's row (comp/comp_operation.h), which reads the rest.
  Operation operation(const JsonNode& v) const {
    if (!v.json().is_object()) reader_.fail(v, "an operation is an object with an \"op\" key");
    if (!v.has("op")) reader_.fail(v, "missing \"op\"");
    const std::string opName = reader_.string(v["op"]);
    Operation op;
    op.jsonPath = v.path();
    op.type = findCompOperation(opName);
    if (!op.type) {
      std::vector<std::string> known;
      for (const CompOperation* candidate : compOperations()) known.push_back(candidate->name);
      reader_.fail(v["op"], fmt::format("unknown operation \"{}\"{} (known: {})", opName,
                                        didYouMean(opName, known), fmt::join(known, ", ")));
    }
    JsonObjectReader object(v, fmt::format("the \"{}\" operation", opName));
    object.find("op");
    rejectKeysNotInTheRow(object, *op.type);
    op.type->parse(reader_, object, op);

    if (std::optional<JsonNode> out = object.find("out")) {
      op.out = reader_.string(*out);
      if (op.out.empty()) reader_.fail(*out, "empty result name");
    } else {
      const Operand* first =
          op.type->outDefaultsToFirstOperand && !op.inputs.empty() ? &op.inputs[0] : nullptr;
      if (!first || first->isConstant() || !first->file.empty())
        reader_.fail(v, "missing \"out\" (the result's name)");
      op.out = first->name;  // modify in place: later operands see the new image
    }
    return op;
  }

  // The row's keys are what an operation accepts, checked before it reads any: a misspelt key
  // is named first, and a key the row does not list is unknown even where parse would read it.
  static void rejectKeysNotInTheRow(const JsonObjectReader& object, const CompOperation& type) {
    auto inRow = [&type](const std::string& key) {
      if (key == "op" || key == "out") return true;
      for (const OperationKey& k : type.keys)
        if (key == k.name) return true;
      return false;
    };
    bool allKnown = true;  // the text's order costs a lookup per key: only for a bad key
    for (const auto& item : object.node().json().items()) allKnown &= inRow(item.key());
    if (allKnown) return;
    std::vector<std::string> candidates{"out"};
    for (const OperationKey& k : type.keys) candidates.push_back(k.name);
    for (const std::string& key : object.unreadKeys())
      if (!inRow(key)) object.failUnknownKey(key, candidates);
  }

  const JsonSource& source_;
  RecipeReader reader_;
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
