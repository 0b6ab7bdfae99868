// A reader of one JSON object that remembers which keys were read, then reports the first
// key nobody read in one wording for every input format (pbrt-v4's ParameterDictionary and
// ReportUnused are the model): a reader lists its keys once, by reading them.
//
//   JsonObjectReader r(node, "options");
//   r.read("shadows", o.shadows);                 // optional: keeps the default when absent
//   r.read("samples", o.samples, 1, 65536);       // optional int within a range
//   JsonNode file = r.require("file");            // required: "missing required key"
//   r.declareKnown({"comment"});                  // known, deliberately not read
//   r.reportUnread();  // file:line:column: at /options/smaples: unknown key "smaples" in
//                      // options (did you mean "samples"?)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json_source.h"

namespace pf {

class JsonObjectReader {
 public:
  // `what` names the object in messages ("options", "a light", "the farm job"). Fails
  // unless `node` is an object: "expected <what> (a JSON object), got ...".
  JsonObjectReader(JsonNode node, std::string what);

  const JsonNode& node() const { return node_; }
  const std::string& what() const { return what_; }
  SourceLocation where() const { return node_.where(); }
  [[noreturn]] void fail(const std::string& message) const { node_.fail(message); }

  // Whether `key` is present. The key becomes known (a did-you-mean candidate), not read.
  bool has(const std::string& key);
  // The member, marked read; nullopt when absent (the key is known all the same).
  std::optional<JsonNode> find(const std::string& key);
  // The member, marked read; fails "missing required key" at the object when absent, or
  // as an unknown key at an unread key that is a near miss of it ("tpye" for "type").
  JsonNode require(const std::string& key);

  // Optional members: `out` keeps its value when `key` is absent; the value is read by
  // JsonNode's typed readers (their messages and locations).
  void read(const std::string& key, bool& out);
  void read(const std::string& key, int& out);
  void read(const std::string& key, float& out);
  void read(const std::string& key, double& out);  // any finite number
  void read(const std::string& key, std::string& out);
  void read(const std::string& key, Vec2& out);
  void read(const std::string& key, Vec3& out);
  void read(const std::string& key, Color& out);
  void read(const std::string& key, std::vector<std::string>& out);  // non-empty strings
  // Within [min, max]: "<key> must be at least <min>, got <v>" or
  // "<key> = <v> is too large (at most <max>)".
  void read(const std::string& key, int& out, int min, int max);
  // Within [min, max]: "<key> must be between <min> and <max>, got <v>".
  void read(const std::string& key, float& out, float min, float max);
  // One of `choices` (did-you-mean on a near miss).
  void readChoice(const std::string& key, std::string& out,
                  const std::vector<std::string>& choices);

  // A member object as its own reader (which reports its own unread keys); nullopt when
  // absent.
  std::optional<JsonObjectReader> object(const std::string& key, const std::string& what);
  // The items of a member array ("expected <what> (a JSON array)"); empty when absent.
  std::vector<JsonNode> items(const std::string& key, const std::string& what);

  // Keys a caller knows but reads elsewhere or skips on purpose: never reported.
  void declareKnown(const std::vector<std::string>& keys);
  // Keys starting with '$' ("$comment") are comments: never reported.
  void allowCommentKeys() { commentKeys_ = true; }

  // The present keys nobody read or declared, in the text's order.
  std::vector<std::string> unreadKeys() const;
  // Fails at the first unread key (see failUnknownKey); does nothing when all were read.
  void reportUnread() const;
  // Fails at `key`: `unknown key "<key>" in <what> (did you mean "<k>"?)`, the candidates
  // being the known keys plus `moreCandidates`; without a close one, the sentence ends
  // `(valid keys: a, b, ...)`.
  [[noreturn]] void failUnknownKey(const std::string& key,
                                   const std::vector<std::string>& moreCandidates = {}) const;
  // The keys asked about (read, looked for or declared), in the order the reader met them.
  const std::vector<std::string>& knownKeys() const { return known_; }

 private:
  size_t know(const std::string& key);  // its index in known_
  bool isRead(const std::string& key) const;

  JsonNode node_;
  std::string what_;
  // A few keys each, and a reader per item of scenes with 10^5 items: plain vectors.
  std::vector<std::string> known_;  // in the order the reader met them
  std::vector<bool> read_;          // per known_ key: read or declared
  bool commentKeys_ = false;
};

}  // namespace pf
