// The value readers of recipe JSON, with located errors.
#include "comp/recipe_reader.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/error.h"

namespace pf {

using nlohmann::json;

void RecipeReader::fail(const std::string& path, const std::string& what) const {
  SourceLocation where = source_.locate(path);
  if (where.jsonPath.empty()) where.jsonPath = "/";
  throw InputError(where, what);
}

void RecipeReader::checkKeys(const JsonNode& obj, const std::vector<std::string>& allowed) const {
  std::vector<std::string> keys = allowed;
  std::sort(keys.begin(), keys.end());
  if (std::optional<std::string> key = obj.unknownKey(keys))
    fail(obj[*key], fmt::format("unknown key \"{}\" (expected {})", *key, fmt::join(keys, ", ")));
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

JsonNode RecipeReader::nonEmptyArray(const JsonNode& obj, const std::string& key) const {
  if (!obj.has(key)) fail(obj, "missing \"" + key + "\"");
  JsonNode array = obj[key];
  if (!array.json().is_array() || array.json().empty()) fail(array, "expected a non-empty array");
  return array;
}

std::string RecipeReader::resolveFile(const std::string& file) const {
  if (file.empty() || baseDir_.empty() || std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(baseDir_) / file).lexically_normal().string();
}

Operand RecipeReader::namedOperand(const JsonNode& v) const {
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

std::vector<Operand> RecipeReader::operandList(const JsonNode& obj, const std::string& key) const {
  const JsonNode list = nonEmptyArray(obj, key);
  std::vector<Operand> operands;
  for (size_t i = 0; i < list.size(); ++i) operands.push_back(operand(list[i]));
  return operands;
}

Operand RecipeReader::required(const JsonNode& obj, const std::string& key) const {
  if (!obj.has(key)) fail(obj, "missing \"" + key + "\"");
  return operand(obj[key]);
}

Operand RecipeReader::optionalName(const JsonNode& obj, const std::string& key,
                                   const std::string& fallback) const {
  if (obj.has(key)) return operand(obj[key]);
  Operand op;
  op.name = fallback;
  op.jsonPath = obj.path();
  return op;
}

}  // namespace pf
