// A JSON document that remembers where each value came from: line:column in the
// source text (a small position index keyed by JSON pointer) or the `--set`
// override that replaced it. JsonNode reads typed values and fails with that location.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "core/math.h"

namespace pf {

// The candidate closest to `word` by edit distance, or "" when none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
// ` (did you mean "x"?)` for the closest candidate, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

// One segment of a JSON pointer, escaped (RFC 6901).
std::string escapeJsonPointer(const std::string& segment);

// The deepest nesting of arrays and objects a JSON text may have (scenes, `--set` values,
// recipes, thresholds). Checked on the text before nlohmann parses it: its serializer
// recurses once per level, and the position index keeps a pointer per level.
inline constexpr int kMaxJsonDepth = 256;

// The byte offset of the `[` or `{` that opens level `maxDepth + 1` of `text` (strings and
// comments skipped), or SIZE_MAX when the text nests no deeper than `maxDepth`. The text
// need not be valid JSON.
size_t findTooDeepNesting(std::string_view text, int maxDepth = kMaxJsonDepth);

// `value` in compact JSON, cut to at most `maxChars` characters ("..." at the end when
// cut). Bounded in time, stack and memory whatever the value's size or depth, and never
// throws on invalid UTF-8: for error messages.
std::string jsonExcerpt(const nlohmann::json& value, size_t maxChars = 40);

class JsonSource {
 public:
  // Parses `text` (comments allowed). Syntax errors, nesting deeper than kMaxJsonDepth,
  // numbers out of range and duplicate keys throw InputError with line:column in
  // `fileName`; `syntaxPrefix` starts the message of a syntax error (recipes and
  // thresholds say "invalid JSON: ").
  JsonSource(std::string text, std::string fileName, std::string syntaxPrefix = "");

  // Applies `KEY=VALUE`: KEY a dot path (array items by index or by "name"),
  // VALUE JSON or else a string. Throws InputError naming the override (cut to 60
  // characters), also when KEY and VALUE together nest deeper than kMaxJsonDepth.
  void applyOverride(const std::string& assignment);

  const nlohmann::json& root() const { return root_; }
  const std::string& fileName() const { return fileName_; }
  // The override that set `pointer` (or created it), else file:line:column.
  SourceLocation locate(const std::string& pointer) const;
  // Where the text writes `pointer` (its key for a member), as a byte offset; SIZE_MAX
  // when the value has no place in the text (set by an override).
  size_t offsetOf(const std::string& pointer) const;
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

 private:
  struct Position {
    size_t key = 0;    // member: where its key starts; array item: where it starts
    size_t value = 0;  // where the value starts
  };
  struct Override {
    std::string pointer;
    std::string assignment;
  };

  std::optional<std::string> indexPositions();  // returns the first duplicate key's pointer
  void indexLines();
  // 1-based line and column (in code points) of a byte offset: a binary search over the
  // line starts, and code points counted from the nearest checkpoint, so one-line texts
  // (as exporters write them) locate as fast as pretty-printed ones.
  void lineColumn(size_t offset, int& line, int& column) const;
  size_t codePointsBefore(size_t offset) const;
  [[noreturn]] void failParse(const nlohmann::json::exception& e);

  std::string text_;
  std::string fileName_;
  std::string syntaxPrefix_;
  nlohmann::json root_;
  // By JSON pointer; hashed: a one-line 200 000-instance scene has 1.8 million of them.
  std::unordered_map<std::string, Position> positions_;
  std::vector<size_t> lineStarts_;
  std::vector<size_t> codePointCheckpoints_;  // code points before byte k * kCheckpointBytes
  std::vector<Override> overrides_;
};

// A value in a JsonSource with its JSON pointer. Readers fail with InputError at
// the value's location, naming what was expected.
class JsonNode {
 public:
  JsonNode(const JsonSource& source, const nlohmann::json& value, std::string path)
      : source_(&source), value_(&value), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  SourceLocation where() const { return source_->locate(path_); }
  [[noreturn]] void fail(const std::string& what) const { source_->fail(path_, what); }

  void expectArray(const std::string& what) const;
  bool has(const std::string& key) const { return value_->is_object() && value_->contains(key); }
  // An object's keys in the order the text writes them (keys set only by an override last).
  std::vector<std::string> keys() const;
  // The first key (in text order) not in `allowed`, if any. With `dollarComments`, keys
  // starting with '$' ("$comment") are allowed too.
  std::optional<std::string> unknownKey(const std::vector<std::string>& allowed,
                                        bool dollarComments = false) const;
  JsonNode operator[](const std::string& key) const;  // a present member
  JsonNode operator[](size_t index) const;
  JsonNode require(const std::string& key) const;  // fails when the member is missing
  size_t size() const { return value_->size(); }

  float number() const;  // finite, in float range
  int integer() const;   // integral
  bool boolean() const;
  std::string string() const;
  std::string name() const;  // a non-empty string
  std::string choice(const std::vector<std::string>& choices) const;
  Vec2 vec2() const;
  Vec3 vec3() const;
  Color color() const;                     // 3 numbers (alpha 1) or 4
  Mat4 matrix() const;                     // 16 numbers, row by row (Imath layout, p' = p * M)
  std::vector<std::string> names() const;  // an array of non-empty strings

  // Optional members: `out` keeps its default when `key` is absent.
  void read(const std::string& key, float& out) const;
  void read(const std::string& key, int& out) const;
  void read(const std::string& key, bool& out) const;
  void read(const std::string& key, std::string& out) const;
  void read(const std::string& key, Vec2& out) const;
  void read(const std::string& key, Vec3& out) const;
  void read(const std::string& key, Color& out) const;

 private:
  std::vector<float> numbers(size_t count, const char* what) const;
  std::string shown() const;  // the value, shortened, for messages

  const JsonSource* source_;
  const nlohmann::json* value_;
  std::string path_;
};

}  // namespace pf
