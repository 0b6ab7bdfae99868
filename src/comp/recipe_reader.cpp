// The value readers of recipe JSON, with located errors.
#include "comp/recipe_reader.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace pf {

using nlohmann::json;

void RecipeReader::fail(const std::string& path, const std::string& what) const {
  SourceLocation where = source_.locate(path);
  if (where.jsonPath.empty()) where.jsonPath = "/";
  throw InputError(where, what);
}

std::string RecipeReader::string(const JsonNode& v) const {
  if (!v.json().is_string()) fail(v, "expected a string, got " + jsonExcerpt(v.json()));
  return v.json().get<std::string>();
}

float RecipeReader::number(const JsonNode& v) const {
  if (!v.json().is_number()) fail(v, "expected a number, got " + jsonExcerpt(v.json()));
  double d = v.json().get<double>();
  if (!std::isfinite(d) || std::fabs(d) > 3.0e38)
    fail(v, "number out of range: " + jsonExcerpt(v.json()));
  return static_cast<float>(d);
}

std::vector<float> RecipeReader::numbers(const JsonNode& v) const {
  if (v.json().is_number()) return {number(v)};
  if (!v.json().is_array() || v.json().empty()) fail(v, "expected a number or an array of numbers");
  std::vector<float> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i]));
  return out;
}

JsonNode RecipeReader::require(JsonObjectReader& object, const std::string& key) const {
  std::optional<JsonNode> member = object.find(key);
  if (!member) fail(object.node(), "missing \"" + key + "\"");
  return *member;
}

JsonNode RecipeReader::nonEmptyArray(JsonObjectReader& object, const std::string& key) const {
  JsonNode array = require(object, key);
  if (!array.json().is_array() || array.json().empty()) fail(array, "expected a non-empty array");
  return array;
}

std::string RecipeReader::resolveFile(const std::string& file) const {
  if (file.empty() || baseDir_.empty() || std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(baseDir_) / file).lexically_normal().string();
}

RecipeReader::OperandKeys RecipeReader::operandKeys(const JsonNode& v, const char* what,
                                                    const char* extraKey) const {
  JsonObjectReader object(v, what);
  OperandKeys keys{object.find("name"), object.find("file"), object.find("view"),
                   object.find(extraKey)};
  object.reportUnread();
  return keys;
}

Operand RecipeReader::namedOperand(const JsonNode& v, const OperandKeys& keys) const {
  const std::optional<JsonNode>& name = keys.name;
  const std::optional<JsonNode>& file = keys.file;
  const std::optional<JsonNode>& view = keys.view;
  Operand op;
  op.jsonPath = v.path();
  if (!name) fail(v, "missing \"name\"");
  op.name = string(*name);
  if (op.name.empty()) fail(*name, "empty name");
  if (file) op.file = resolveFile(string(*file));
  if (view) {
    op.view = string(*view);
    if (op.view.empty()) fail(*view, "empty view");
  }
  return op;
}

Operand RecipeReader::operand(const JsonNode& v) const {
  const json& j = v.json();
  Operand op;
  op.jsonPath = v.path();
  if (j.is_string()) {
    op.name = j.get<std::string>();
    if (op.name.empty()) fail(v, "empty name");
  } else if (j.is_number() || j.is_array()) {
    op.constant = numbers(v);
  } else if (j.is_object()) {
    const OperandKeys keys = operandKeys(v, "an operand", "channels");
    op = namedOperand(v, keys);
    if (const std::optional<JsonNode>& channels = keys.extra) {
      if (!channels->json().is_array() || channels->json().empty())
        fail(*channels, "expected an array of channel names");
      for (size_t i = 0; i < channels->size(); ++i) op.channels.push_back(string((*channels)[i]));
    }
  } else {
    fail(v, "expected a layer name, a number, an array of numbers or {\"name\": ...}, got " +
                jsonExcerpt(j));
  }
  return op;
}

std::vector<Operand> RecipeReader::operandList(JsonObjectReader& object,
                                               const std::string& key) const {
  const JsonNode list = nonEmptyArray(object, key);
  std::vector<Operand> operands;
  for (size_t i = 0; i < list.size(); ++i) operands.push_back(operand(list[i]));
  return operands;
}

Operand RecipeReader::required(JsonObjectReader& object, const std::string& key) const {
  return operand(require(object, key));
}

Operand RecipeReader::optionalName(JsonObjectReader& object, const std::string& key,
                                   const std::string& fallback) const {
  if (std::optional<JsonNode> member = object.find(key)) return operand(*member);
  Operand op;
  op.name = fallback;
  op.jsonPath = object.node().path();
  return op;
}

}  // namespace pf
