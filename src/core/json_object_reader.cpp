// JsonObjectReader: typed reads that mark keys, and the one unknown-key sentence.
#include "core/json_object_reader.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace pf {

JsonObjectReader::JsonObjectReader(JsonNode node, std::string what)
    : node_(std::move(node)), what_(std::move(what)) {
  if (!node_.json().is_object())
    node_.fail("expected " + what_ + " (a JSON object), got " + jsonExcerpt(node_.json()));
}

size_t JsonObjectReader::know(const std::string& key) {
  const size_t at =
      static_cast<size_t>(std::find(known_.begin(), known_.end(), key) - known_.begin());
  if (at == known_.size()) {
    known_.push_back(key);
    read_.push_back(false);
  }
  return at;
}

bool JsonObjectReader::isRead(const std::string& key) const {
  if (commentKeys_ && !key.empty() && key[0] == '$') return true;
  const auto at = std::find(known_.begin(), known_.end(), key);
  return at != known_.end() && read_[static_cast<size_t>(at - known_.begin())];
}

bool JsonObjectReader::has(const std::string& key) {
  know(key);
  return node_.has(key);
}

std::optional<JsonNode> JsonObjectReader::find(const std::string& key) {
  const size_t at = know(key);
  if (!node_.has(key)) return std::nullopt;
  read_[at] = true;
  return node_[key];
}

JsonNode JsonObjectReader::require(const std::string& key) {
  const size_t at = know(key);
  if (!node_.has(key)) {
    // A missing key is most often a misspelt one: name the typo, where it is written.
    const std::vector<std::string> unread = unreadKeys();
    for (const std::string& k : unread)
      if (closestMatch(k, {key}) == key &&
          std::find(known_.begin(), known_.end(), k) == known_.end())
        failUnknownKey(k);
  }
  read_[at] = true;
  return node_.require(key);
}

void JsonObjectReader::read(const std::string& key, bool& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->boolean();
}
void JsonObjectReader::read(const std::string& key, int& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->integer();
}
void JsonObjectReader::read(const std::string& key, float& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->number();
}
void JsonObjectReader::read(const std::string& key, double& out) {
  std::optional<JsonNode> n = find(key);
  if (!n) return;
  if (!n->json().is_number()) n->fail("expected a number, got " + jsonExcerpt(n->json()));
  out = n->json().get<double>();
}
void JsonObjectReader::read(const std::string& key, std::string& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->string();
}
void JsonObjectReader::read(const std::string& key, Vec2& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->vec2();
}
void JsonObjectReader::read(const std::string& key, Vec3& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->vec3();
}
void JsonObjectReader::read(const std::string& key, Color& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->color();
}
void JsonObjectReader::read(const std::string& key, std::vector<std::string>& out) {
  if (std::optional<JsonNode> n = find(key)) out = n->names();
}

void JsonObjectReader::read(const std::string& key, int& out, int min, int max) {
  std::optional<JsonNode> n = find(key);
  if (!n) return;
  const int v = n->integer();
  if (v < min) n->fail(fmt::format("{} must be at least {}, got {}", key, min, v));
  if (v > max) n->fail(fmt::format("{} = {} is too large (at most {})", key, v, max));
  out = v;
}

void JsonObjectReader::read(const std::string& key, float& out, float min, float max) {
  std::optional<JsonNode> n = find(key);
  if (!n) return;
  const float v = n->number();
  if (!(v >= min && v <= max))
    n->fail(fmt::format("{} must be between {} and {}, got {}", key, min, max, v));
  out = v;
}

void JsonObjectReader::readChoice(const std::string& key, std::string& out,
                                  const std::vector<std::string>& choices) {
  if (std::optional<JsonNode> n = find(key)) out = n->choice(choices);
}

std::optional<JsonObjectReader> JsonObjectReader::object(const std::string& key,
                                                         const std::string& what) {
  std::optional<JsonNode> n = find(key);
  if (!n) return std::nullopt;
  return JsonObjectReader(*n, what);
}

std::vector<JsonNode> JsonObjectReader::items(const std::string& key, const std::string& what) {
  std::vector<JsonNode> out;
  std::optional<JsonNode> n = find(key);
  if (!n) return out;
  n->expectArray(what);
  for (size_t i = 0; i < n->size(); ++i) out.push_back((*n)[i]);
  return out;
}

void JsonObjectReader::declareKnown(const std::vector<std::string>& keys) {
  for (const std::string& key : keys) read_[know(key)] = true;
}

std::vector<std::string> JsonObjectReader::unreadKeys() const {
  std::vector<std::string> out;
  bool any = false;  // the text order costs a lookup per key: only for objects with a typo
  for (const auto& item : node_.json().items())
    if (!isRead(item.key())) any = true;
  if (!any) return out;
  for (const std::string& key : node_.keys())
    if (!isRead(key)) out.push_back(key);
  return out;
}

void JsonObjectReader::reportUnread() const {
  const std::vector<std::string> unread = unreadKeys();
  if (!unread.empty()) failUnknownKey(unread.front());
}

void JsonObjectReader::failUnknownKey(const std::string& key,
                                      const std::vector<std::string>& moreCandidates) const {
  std::vector<std::string> candidates = known_;
  for (const std::string& k : moreCandidates)
    if (std::find(candidates.begin(), candidates.end(), k) == candidates.end())
      candidates.push_back(k);
  std::string hint = didYouMean(key, candidates);
  if (hint.empty())
    hint = candidates.empty() ? " (it has no keys)"
                              : fmt::format(" (valid keys: {})", fmt::join(candidates, ", "));
  (node_.has(key) ? node_[key] : node_).fail("unknown key \"" + key + "\" in " + what_ + hint);
}

}  // namespace pf
