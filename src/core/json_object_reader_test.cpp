// The object reader: typed reads mark keys; the first unread key is reported once, located,
// with did-you-mean against the keys the reader knows.
#include "core/json_object_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace pf {
namespace {

template <typename F>
std::string messageOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

JsonNode rootOf(const JsonSource& source) {
  return JsonNode(source, source.root(), "");
}

TEST(JsonObjectReader, ReadsTypedValuesAndKeepsDefaultsForAbsentKeys) {
  const JsonSource source(
      R"({"b": true, "i": 3, "f": 0.5, "d": 1e300, "s": "x", "v": [1, 2, 3], "c": [1, 0, 0],
          "n": ["a", "b"], "e": "two"})",
      "t.json");
  JsonObjectReader r(rootOf(source), "the test");
  bool b = false;
  int i = 0, absent = 7;
  float f = 0.f;
  double d = 0;
  std::string s, e = "one";
  Vec3 v;
  Color c;
  std::vector<std::string> n;
  r.read("b", b);
  r.read("i", i, 1, 10);
  r.read("missing", absent);
  r.read("f", f, 0.f, 1.f);
  r.read("d", d);
  r.read("s", s);
  r.read("v", v);
  r.read("c", c);
  r.read("n", n);
  r.readChoice("e", e, {"one", "two"});
  EXPECT_TRUE(b);
  EXPECT_EQ(i, 3);
  EXPECT_EQ(absent, 7);
  EXPECT_EQ(f, 0.5f);
  EXPECT_EQ(d, 1e300);
  EXPECT_EQ(s, "x");
  EXPECT_EQ(v, Vec3(1, 2, 3));
  EXPECT_TRUE(c.r == 1 && c.g == 0 && c.b == 0 && c.a == 1);
  EXPECT_EQ(n, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(e, "two");
  EXPECT_TRUE(r.unreadKeys().empty());
  r.reportUnread();  // nothing left
}

TEST(JsonObjectReader, ReportsTheFirstUnreadKeyInTextOrderWithDidYouMeanAndLocation) {
  const JsonSource source("{\n  \"width\": 2,\n  \"zzz\": 1,\n  \"smaples\": 4\n}", "o.json");
  JsonObjectReader r(rootOf(source), "options");
  int width = 0, samples = 1;
  r.read("width", width);
  r.read("samples", samples);
  EXPECT_EQ(r.unreadKeys(), (std::vector<std::string>{"zzz", "smaples"}));
  r.declareKnown({"zzz"});
  EXPECT_EQ(messageOf([&] { r.reportUnread(); }),
            "o.json:4:3: at /smaples: unknown key \"smaples\" in options (did you mean "
            "\"samples\"?)");
}

TEST(JsonObjectReader, ListsTheKnownKeysWhenNoneIsClose) {
  const JsonSource source(R"({"a": 1, "qqqqqq": 2})", "o.json");
  JsonObjectReader r(rootOf(source), "the thing");
  int a = 0;
  r.read("a", a);
  r.has("bb");  // asked for, absent: still a known key
  EXPECT_EQ(messageOf([&] { r.reportUnread(); }),
            "o.json:1:10: at /qqqqqq: unknown key \"qqqqqq\" in the thing (valid keys: a, bb)");
}

TEST(JsonObjectReader, DeclaredAndCommentKeysAreNotReported) {
  const JsonSource source(R"({"comment": "hi", "$note": 1, "x": 2})", "o.json");
  JsonObjectReader r(rootOf(source), "it");
  r.declareKnown({"comment"});
  r.allowCommentKeys();
  EXPECT_EQ(r.unreadKeys(), std::vector<std::string>{"x"});
  // A declared key is a did-you-mean candidate too; so are the caller's extra candidates.
  EXPECT_NE(messageOf([&] { r.failUnknownKey("x", {"xx"}); }).find("(did you mean \"xx\"?)"),
            std::string::npos);
}

TEST(JsonObjectReader, RequiredKeysAndValueErrorsAreLocated) {
  const JsonSource source(R"({"n": 0, "f": 2.5, "s": 3})", "o.json");
  JsonObjectReader r(rootOf(source), "it");
  EXPECT_EQ(messageOf([&] { r.require("missing"); }),
            "o.json:1:1: missing required key \"missing\"");
  int n = 1;
  EXPECT_EQ(messageOf([&] { r.read("n", n, 1, 4); }),
            "o.json:1:2: at /n: n must be at least 1, got 0");
  EXPECT_EQ(messageOf([&] {
              int big = 0;
              JsonObjectReader(rootOf(source), "it").read("n", big, -5, -1);
            }),
            "o.json:1:2: at /n: n = 0 is too large (at most -1)");
  float f = 0.f;
  EXPECT_EQ(messageOf([&] { r.read("f", f, 0.f, 1.f); }),
            "o.json:1:10: at /f: f must be between 0 and 1, got 2.5");
  std::string s;
  EXPECT_EQ(messageOf([&] { r.read("s", s); }), "o.json:1:20: at /s: expected a string, got 3");
}

TEST(JsonObjectReader, NestedObjectsAndArraysHaveTheirOwnReaders) {
  const JsonSource source(R"({"sub": {"k": 1, "kk": 2}, "list": [{"a": 1}, {"b": 2}], "x": 5})",
                          "o.json");
  JsonObjectReader r(rootOf(source), "the root");
  std::optional<JsonObjectReader> sub = r.object("sub", "the sub");
  ASSERT_TRUE(sub);
  int k = 0;
  sub->read("k", k);
  EXPECT_NE(messageOf([&] {
              sub->reportUnread();
            }).find("at /sub/kk: unknown key \"kk\" in the sub (did you mean \"k\"?)"),
            std::string::npos);
  std::vector<JsonNode> items = r.items("list", "a list");
  ASSERT_EQ(items.size(), 2u);
  JsonObjectReader second(items[1], "an item");
  EXPECT_NE(messageOf([&] { second.reportUnread(); }).find("at /list/1/b: unknown key \"b\""),
            std::string::npos);
  EXPECT_FALSE(r.object("absent", "nothing"));
  EXPECT_TRUE(r.items("absent2", "nothing").empty());
  EXPECT_EQ(r.unreadKeys(), std::vector<std::string>{"x"});
  EXPECT_EQ(messageOf([&] { r.items("x", "a list of things"); }),
            "o.json:1:58: at /x: expected a list of things (a JSON array), got 5");
  EXPECT_EQ(messageOf([&] { JsonObjectReader(r.node()["x"], "an entry"); }),
            "o.json:1:58: at /x: expected an entry (a JSON object), got 5");
}

}  // namespace
}  // namespace pf
