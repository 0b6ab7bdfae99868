// Reads the values of a recipe's JSON: strings, numbers, operands. What the top level
// (recipe_parse.cpp) and each operation's parse function (comp/ops/) read with; objects are
// read through core/json_object_reader.h, so an unknown key is reported in the one wording.
// Every failure is an InputError at the value's file:line:column and JSON path.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "comp/recipe.h"
#include "core/json_object_reader.h"
#include "core/json_source.h"

namespace pf {

class RecipeReader {
 public:
  // Relative `file` operands resolve against `baseDir` ("" = as written).
  RecipeReader(const JsonSource& source, std::string baseDir)
      : source_(source), baseDir_(std::move(baseDir)) {}

  // Recipes call the root "/" in messages.
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;
  [[noreturn]] void fail(const JsonNode& v, const std::string& what) const { fail(v.path(), what); }

  std::string string(const JsonNode& v) const;
  float number(const JsonNode& v) const;                // finite, in float range
  std::vector<float> numbers(const JsonNode& v) const;  // a number or an array of numbers

  // The member `key`, which must be present ("missing" at the object).
  JsonNode require(JsonObjectReader& object, const std::string& key) const;
  // The member `key`, a non-empty array.
  JsonNode nonEmptyArray(JsonObjectReader& object, const std::string& key) const;

  // A layer or result name, a constant, or {"name", "file", "view", "channels"}.
  Operand operand(const JsonNode& v) const;
  // The members of an object operand ({"name", "file", "view"} and one more key, `extraKey`:
  // "channels" of an operand, "channel" of a shuffle channel), read and its unknown keys
  // reported before any value is checked, so a misspelt key is named first.
  struct OperandKeys {
    std::optional<JsonNode> name, file, view, extra;
  };
  OperandKeys operandKeys(const JsonNode& v, const char* what, const char* extraKey) const;
  // The operand those keys name ("missing" at `v` without a "name").
  Operand namedOperand(const JsonNode& v, const OperandKeys& keys) const;
  // The operands in the non-empty array under `key`.
  std::vector<Operand> operandList(JsonObjectReader& object, const std::string& key) const;
  // The operand under `key`, which must be present.
  Operand required(JsonObjectReader& object, const std::string& key) const;
  // The operand under `key`, else the layer or result named `fallback`.
  Operand optionalName(JsonObjectReader& object, const std::string& key,
                       const std::string& fallback) const;

 private:
  std::string resolveFile(const std::string& file) const;

  const JsonSource& source_;
  std::string baseDir_;
};

}  // namespace pf
