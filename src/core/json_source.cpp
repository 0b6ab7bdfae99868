// JsonSource and JsonNode: JSON text with line:column per JSON pointer, and typed readers.
#include "core/json_source.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace pf {

using nlohmann::json;

namespace {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t substitute = diagonal + (std::tolower(a[i - 1]) != std::tolower(b[j - 1]) ? 1 : 0);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

// Bytes between two code-point checkpoints: lineColumn counts at most this many bytes.
constexpr size_t kCheckpointBytes = 64;

bool isUtf8Lead(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
}

// An override as errors name it: long values (a pasted array) are cut.
std::string shownAssignment(const std::string& assignment) {
  constexpr size_t kMax = 60;
  if (assignment.size() <= kMax) return assignment;
  size_t cut = kMax - 3;
  while (cut > 0 && !isUtf8Lead(assignment[cut])) --cut;  // whole code points only
  return assignment.substr(0, cut) + "...";
}

// jsonExcerpt's writer: stops as soon as `out` holds more than `limit` characters, so
// it descends at most `limit` levels and visits at most `limit` values.
void appendExcerpt(const json& value, std::string& out, size_t limit) {
  auto scalar = [&](const json& v) {
    if (v.is_string()) {
      const std::string& s = v.get_ref<const std::string&>();
      const json cut = s.size() > limit ? json(s.substr(0, limit)) : json();
      out += (cut.is_null() ? v : cut).dump(-1, ' ', false, json::error_handler_t::replace);
    } else {
      out += v.dump(-1, ' ', false, json::error_handler_t::replace);
    }
  };
  if (value.is_array()) {
    out += '[';
    bool first = true;
    for (const json& item : value) {
      if (out.size() > limit) return;
      if (!first) out += ',';
      first = false;
      appendExcerpt(item, out, limit);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& item : value.items()) {
      if (out.size() > limit) return;
      if (!first) out += ',';
      first = false;
      scalar(json(item.key()));
      out += ':';
      appendExcerpt(item.value(), out, limit);
    }
    out += '}';
  } else {
    scalar(value);
  }
}

bool isUnder(const std::string& pointer, const std::string& prefix) {
  return pointer.compare(0, prefix.size(), prefix) == 0 &&
         (pointer.size() == prefix.size() || pointer[prefix.size()] == '/');
}

// Only used to find where a number overflowed: DOM parsing reports no position for it.
struct PositionProbe : json::json_sax_t {
  size_t position = 0;
  std::string token;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t at, const std::string& last,
                   const nlohmann::detail::exception&) override {
    position = at;
    token = last;
    return false;
  }
};

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    size_t d = editDistance(word, c);
    if (d < bestDistance && d < std::max(word.size(), c.size())) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best = closestMatch(word, candidates);
  return best.empty() ? "" : " (did you mean \"" + best + "\"?)";
}

std::string escapeJsonPointer(const std::string& segment) {
  std::string out;
  for (char c : segment) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

size_t findTooDeepNesting(std::string_view t, int maxDepth) {
  const size_t n = t.size();
  int depth = 0;
  for (size_t i = 0; i < n; ++i) {
    const char c = t[i];
    if (c == '"') {
      for (++i; i < n && t[i] != '"'; ++i)
        if (t[i] == '\\') ++i;
    } else if (c == '/' && i + 1 < n && t[i + 1] == '/') {
      i = std::min(t.find('\n', i), n);
    } else if (c == '/' && i + 1 < n && t[i + 1] == '*') {
      size_t end = t.find("*/", i + 2);
      i = end == std::string_view::npos ? n : end + 1;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return SIZE_MAX;
}

std::string jsonExcerpt(const json& value, size_t maxChars) {
  const size_t limit = std::max<size_t>(maxChars, 4);
  std::string out;
  appendExcerpt(value, out, limit);
  if (out.size() <= limit) return out;
  size_t cut = limit - 3;
  while (cut > 0 && !isUtf8Lead(out[cut])) --cut;
  return out.substr(0, cut) + "...";
}

// ---------------------------------------------------------------------------------------------

JsonSource::JsonSource(std::string text, std::string fileName, std::string syntaxPrefix)
    : text_(std::move(text)),
      fileName_(std::move(fileName)),
      syntaxPrefix_(std::move(syntaxPrefix)) {
  indexLines();
  // nlohmann stops at a NUL byte and accepts the document before it, so `{}\0garbage`
  // would read as `{}`. JSON has no raw NUL anywhere (not even in strings): refuse it.
  if (size_t nul = text_.find('\0'); nul != std::string::npos) {
    SourceLocation where{fileName_, "", 0, 0};
    lineColumn(nul, where.line, where.column);
    throw InputError(where, fmt::format("{}a NUL byte in the text (is this a binary file?); "
                                        "JSON text cannot contain one",
                                        syntaxPrefix_));
  }
  if (size_t deep = findTooDeepNesting(text_); deep != SIZE_MAX) {
    SourceLocation where{fileName_, "", 0, 0};
    lineColumn(deep, where.line, where.column);
    throw InputError(where, fmt::format("{}nesting deeper than {} levels of arrays and objects",
                                        syntaxPrefix_, kMaxJsonDepth));
  }
  try {
    root_ = json::parse(text_, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    failParse(e);
  }
  if (std::optional<std::string> duplicate = indexPositions()) {
    std::string key = duplicate->substr(duplicate->rfind('/') + 1);
    fail(*duplicate, "duplicate key \"" + key + "\" (each key may appear once in an object)");
  }
}

void JsonSource::failParse(const json::exception& e) {
  SourceLocation where{fileName_, "", 0, 0};
  size_t offset = text_.size();
  std::string what = e.what();
  if (const auto* syntax = dynamic_cast<const json::parse_error*>(&e)) {
    offset = syntax->byte > 0 ? syntax->byte - 1 : 0;
    // Keep nlohmann's explanation, drop its own (byte-based) position prefix.
    size_t at = what.find("parse error");
    at = at == std::string::npos ? at : what.find(": ", at);
    if (at != std::string::npos) what = what.substr(at + 2);
    // An unterminated string or comment "last read" the rest of the file: drop that echo.
    size_t echo = what.find("; last read: '");
    size_t echoEnd = echo == std::string::npos ? echo : what.find("; expected", echo);
    if (echo != std::string::npos && std::min(echoEnd, what.size()) - echo > 60)
      what.erase(echo, echoEnd == std::string::npos ? echoEnd : echoEnd - echo);
  } else {
    // A number too large for a double (1e999): find the token and the value's path.
    PositionProbe probe;
    json::sax_parse(text_, &probe, json::input_format_t::json, true, true);
    offset = probe.position - std::min(probe.token.size(), probe.position);
    what = fmt::format("number {} is out of range (not a finite number)", probe.token);
    indexPositions();  // the text is well-formed up to the number
    for (const auto& [pointer, position] : positions_)
      if (position.value == offset) where.jsonPath = pointer;
  }
  lineColumn(std::min(offset, text_.size()), where.line, where.column);
  throw InputError(where, syntaxPrefix_ + what);
}

// A single scan of the (already valid) text: strings and comments are skipped whole,
// so brackets inside them are not counted. Records where every value and key starts.
std::optional<std::string> JsonSource::indexPositions() {
  struct Frame {
    std::string pointer;
    bool object;
    size_t count = 0;    // array: items seen
    std::string member;  // object: pointer of the current member
    bool expectKey = true;
  };
  std::vector<Frame> stack;
  std::optional<std::string> duplicate;
  const std::string& t = text_;
  const size_t n = t.size();
  positions_.clear();
  positions_.reserve(n / 16);  // about one value per 16 bytes of a scene; saves rehashing

  auto beginValue = [&](size_t at) -> std::string {  // returns the value's pointer
    std::string pointer;
    if (!stack.empty() && stack.back().object) {
      pointer = stack.back().member;
      positions_[pointer].value = at;
      return pointer;
    }
    if (!stack.empty()) pointer = stack.back().pointer + "/" + std::to_string(stack.back().count++);
    positions_[pointer] = {at, at};
    return pointer;
  };

  for (size_t i = t.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0; i < n;) {  // skip a UTF-8 BOM
    const char c = t[i];
    if (c == '/' && i + 1 < n && (t[i + 1] == '/' || t[i + 1] == '*')) {
      bool line = t[i + 1] == '/';
      size_t end = line ? t.find('\n', i) : t.find("*/", i + 2);
      i = end == std::string::npos ? n : end + (line ? 1 : 2);
    } else if (c == '"') {
      size_t start = i++;
      while (i < n && t[i] != '"') i += t[i] == '\\' ? 2 : 1;
      i = std::min(i + 1, n);
      if (!stack.empty() && stack.back().object && stack.back().expectKey) {
        Frame& f = stack.back();
        const std::string_view raw(t.data() + start + 1, i - start >= 2 ? i - start - 2 : 0);
        std::string decoded;
        if (raw.find('\\') == std::string_view::npos) {
          decoded = raw;  // most keys: no escape to decode, no parse of their own
        } else {
          json key = json::parse(t.substr(start, i - start), nullptr, false);
          if (key.is_string()) decoded = key.get<std::string>();
        }
        f.member = f.pointer + "/" + escapeJsonPointer(decoded);
        const auto [slot, fresh] = positions_.try_emplace(f.member, Position{start, start});
        if (!fresh) {
          if (!duplicate) duplicate = f.member;
          slot->second = {start, start};
        }
        f.expectKey = false;
      } else {
        beginValue(start);
      }
    } else if (c == '{' || c == '[') {
      stack.push_back({beginValue(i), c == '{', 0, "", true});
      ++i;
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
      ++i;
    } else if (c == ',') {
      if (!stack.empty() && stack.back().object) stack.back().expectKey = true;
      ++i;
    } else if (c == ':' || std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {  // a number or a literal (or a stray byte after a NUL, where nlohmann stops)
      beginValue(i);
      ++i;  // always advance: a lone '/' used to loop here forever
      while (i < n && std::string_view(",:[]{}/\" \t\r\n").find(t[i]) == std::string_view::npos)
        ++i;
    }
  }
  return duplicate;
}

void JsonSource::indexLines() {
  lineStarts_.assign(1, 0);
  codePointCheckpoints_.assign(1, 0);
  size_t codePoints = 0;
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') lineStarts_.push_back(i + 1);
    if (isUtf8Lead(text_[i])) ++codePoints;
    if ((i + 1) % kCheckpointBytes == 0) codePointCheckpoints_.push_back(codePoints);
  }
}

size_t JsonSource::codePointsBefore(size_t offset) const {
  offset = std::min(offset, text_.size());
  const size_t checkpoint = offset / kCheckpointBytes;
  size_t count = codePointCheckpoints_[checkpoint];
  for (size_t i = checkpoint * kCheckpointBytes; i < offset; ++i)
    if (isUtf8Lead(text_[i])) ++count;
  return count;
}

void JsonSource::lineColumn(size_t offset, int& line, int& column) const {
  auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  size_t index = static_cast<size_t>(next - lineStarts_.begin()) - 1;
  line = static_cast<int>(index) + 1;
  const size_t start = lineStarts_[index];
  column = static_cast<int>(codePointsBefore(offset) - codePointsBefore(start)) + 1;
}

SourceLocation JsonSource::locate(const std::string& pointer) const {
  for (auto o = overrides_.rbegin(); o != overrides_.rend(); ++o)
    if (isUnder(pointer, o->pointer)) return {"--set " + o->assignment, pointer, 0, 0};
  SourceLocation where{fileName_, pointer, 0, 0};
  auto found = positions_.find(pointer);
  if (found == positions_.end()) {
    for (auto o = overrides_.rbegin(); o != overrides_.rend(); ++o)  // created by an override
      if (isUnder(o->pointer, pointer)) return {"--set " + o->assignment, pointer, 0, 0};
    for (std::string p = pointer; found == positions_.end() && !p.empty();) {
      p.resize(p.rfind('/'));
      found = positions_.find(p);
    }
  }
  if (found != positions_.end()) lineColumn(found->second.key, where.line, where.column);
  return where;
}

size_t JsonSource::offsetOf(const std::string& pointer) const {
  auto found = positions_.find(pointer);
  return found == positions_.end() ? SIZE_MAX : found->second.key;
}

void JsonSource::fail(const std::string& pointer, const std::string& what) const {
  throw InputError(locate(pointer), what);
}

void JsonSource::applyOverride(const std::string& fullAssignment) {
  const std::string assignment = shownAssignment(fullAssignment);
  SourceLocation where{"--set " + assignment, "", 0, 0};
  auto bad = [&](const std::string& pointer, const std::string& what) {
    where.jsonPath = pointer;
    throw InputError(where, what);
  };
  size_t eq = fullAssignment.find('=');
  if (eq == std::string::npos || eq == 0) bad("", "expected KEY=VALUE, e.g. options.samples=16");
  const std::string key = fullAssignment.substr(0, eq);
  const std::string valueText = fullAssignment.substr(eq + 1);
  // The key's levels count too: the value sits that deep in the document.
  const int keyDepth = static_cast<int>(std::count(key.begin(), key.end(), '.')) + 1;
  if (keyDepth >= kMaxJsonDepth ||
      findTooDeepNesting(valueText, kMaxJsonDepth - keyDepth) != SIZE_MAX)
    bad("", fmt::format("nesting deeper than {} levels of arrays and objects (the key's "
                        "levels included)",
                        kMaxJsonDepth));
  json value = json::parse(valueText, nullptr, false, true);
  if (value.is_discarded()) {
    value = valueText;
    try {  // JSON files are UTF-8 (nlohmann checks); a string from the command line may not be
      (void)value.dump();
    } catch (const json::type_error&) {
      bad("", "the value is not valid UTF-8 text");
    }
  }

  json* node = &root_;
  std::string pointer, dotted;
  for (size_t begin = 0; begin <= key.size();) {
    size_t end = std::min(key.find('.', begin), key.size());
    const std::string segment = key.substr(begin, end - begin);
    begin = end + 1;
    if (segment.empty()) bad(pointer, "empty segment in the key \"" + key + "\"");
    if (node->is_null()) *node = json::object();  // a level this override creates
    if (node->is_object()) {
      pointer += "/" + escapeJsonPointer(segment);
      node = &(*node)[segment];
    } else if (node->is_array()) {
      size_t index = node->size();
      std::vector<std::string> names;
      if (std::all_of(segment.begin(), segment.end(),
                      [](char c) { return c >= '0' && c <= '9'; })) {
        index = segment.size() > 9 ? SIZE_MAX : std::stoul(segment);
        if (index >= node->size())
          bad(pointer,
              fmt::format("\"{}\" has {} items, no index {}", dotted, node->size(), segment));
      } else {
        for (size_t i = 0; i < node->size() && index == node->size(); ++i) {
          const json& item = (*node)[i];
          if (item.is_object() && item.contains("name") && item["name"].is_string()) {
            names.push_back(item["name"].get<std::string>());
            if (names.back() == segment) index = i;
          }
        }
        if (index == node->size())
          bad(pointer,
              fmt::format("no item named \"{}\" in \"{}\"{} (items are addressed by "
                          "index or by \"name\"; names: {})",
                          segment, dotted, didYouMean(segment, names),
                          names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
      }
      pointer += "/" + std::to_string(index);
      node = &(*node)[index];
    } else {
      bad(pointer, fmt::format("\"{}\" is a {}, it has no member \"{}\"", dotted, node->type_name(),
                               segment));
    }
    dotted += (dotted.empty() ? "" : ".") + segment;
  }
  *node = std::move(value);
  overrides_.push_back({pointer, assignment});
}

// ---------------------------------------------------------------------------------------------

std::string JsonNode::shown() const {
  return jsonExcerpt(*value_, 40);
}

std::vector<std::string> JsonNode::keys() const {
  std::vector<std::pair<size_t, std::string>> placed;
  if (value_->is_object())
    for (const auto& item : value_->items())
      placed.emplace_back(source_->offsetOf(path_ + "/" + escapeJsonPointer(item.key())),
                          item.key());
  std::stable_sort(placed.begin(), placed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (auto& [offset, key] : placed) out.push_back(std::move(key));
  return out;
}

std::optional<std::string> JsonNode::unknownKey(const std::vector<std::string>& allowed,
                                                bool dollarComments) const {
  for (const std::string& key : keys()) {
    if (dollarComments && !key.empty() && key[0] == '$') continue;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) return key;
  }
  return std::nullopt;
}

void JsonNode::expectArray(const std::string& what) const {
  if (!value_->is_array()) fail("expected " + what + " (a JSON array), got " + shown());
}

JsonNode JsonNode::operator[](const std::string& key) const {
  return JsonNode(*source_, value_->at(key), path_ + "/" + escapeJsonPointer(key));
}

JsonNode JsonNode::operator[](size_t index) const {
  return JsonNode(*source_, value_->at(index), path_ + "/" + std::to_string(index));
}

JsonNode JsonNode::require(const std::string& key) const {
  if (!has(key)) fail("missing required key \"" + key + "\"");
  return (*this)[key];
}

float JsonNode::number() const {
  if (!value_->is_number()) fail("expected a number, got " + shown());
  double d = value_->get<double>();
  if (!std::isfinite(d) || std::fabs(d) > std::numeric_limits<float>::max())
    fail("number " + shown() + " is out of range");
  return static_cast<float>(d);
}

int JsonNode::integer() const {
  if (!value_->is_number()) fail("expected an integer, got " + shown());
  double d = value_->get<double>();
  if (d != std::floor(d)) fail("expected an integer, got " + shown());
  if (d < INT_MIN || d > INT_MAX) fail("integer " + shown() + " is out of range");
  return value_->is_number_float() ? static_cast<int>(d) : value_->get<int>();
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + shown());
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("expected a string, got " + shown());
  return value_->get<std::string>();
}

std::string JsonNode::name() const {
  std::string s = string();
  if (s.empty()) fail("a name must not be empty");
  return s;
}

std::string JsonNode::choice(const std::vector<std::string>& choices) const {
  std::string s = string();
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(fmt::format("unknown value \"{}\"{}; expected one of: {}", s, didYouMean(s, choices),
                     fmt::join(choices, ", ")));
  return s;
}

std::vector<float> JsonNode::numbers(size_t count, const char* what) const {
  if (!value_->is_array() || value_->size() != count)
    fail(fmt::format("expected {}, got {}", what, shown()));
  std::vector<float> out;
  for (size_t i = 0; i < count; ++i) out.push_back((*this)[i].number());
  return out;
}

Vec2 JsonNode::vec2() const {
  std::vector<float> v = numbers(2, "2 numbers");
  return Vec2(v[0], v[1]);
}

Vec3 JsonNode::vec3() const {
  std::vector<float> v = numbers(3, "3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

Color JsonNode::color() const {
  const char* what = "a color: 3 numbers [r, g, b] or 4 [r, g, b, a]";
  std::vector<float> v = numbers(value_->is_array() && value_->size() == 4 ? 4 : 3, what);
  return Color(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.f);
}

Mat4 JsonNode::matrix() const {
  std::vector<float> v = numbers(16, "16 numbers (a 4x4 matrix, row by row)");
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = v[static_cast<size_t>(r * 4 + c)];
  return m;
}

std::vector<std::string> JsonNode::names() const {
  expectArray("a list of names");
  std::vector<std::string> out;
  for (size_t i = 0; i < size(); ++i) out.push_back((*this)[i].name());
  return out;
}

void JsonNode::read(const std::string& key, float& out) const {
  if (has(key)) out = (*this)[key].number();
}
void JsonNode::read(const std::string& key, int& out) const {
  if (has(key)) out = (*this)[key].integer();
}
void JsonNode::read(const std::string& key, bool& out) const {
  if (has(key)) out = (*this)[key].boolean();
}
void JsonNode::read(const std::string& key, std::string& out) const {
  if (has(key)) out = (*this)[key].string();
}
void JsonNode::read(const std::string& key, Vec2& out) const {
  if (has(key)) out = (*this)[key].vec2();
}
void JsonNode::read(const std::string& key, Vec3& out) const {
  if (has(key)) out = (*this)[key].vec3();
}
void JsonNode::read(const std::string& key, Color& out) const {
  if (has(key)) out = (*this)[key].color();
}

}  // namespace pf
