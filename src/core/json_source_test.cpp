// The shared JSON reader: line:column per JSON pointer, syntax errors, key order, typed readers.
#include "core/json_source.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace pf {
namespace {

// The InputError `f` throws (a default one when it throws none).
template <typename F>
InputError errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return InputError("no error");
}

JsonNode rootOf(const JsonSource& source) {
  return JsonNode(source, source.root(), "");
}

TEST(JsonSource, KeysWithEscapesAreLocatedAndComparedDecoded) {
  // Keys without a backslash are taken as written, the others decoded: "a\u0062" is "ab".
  const std::string text = "{\"x\": 1,\n \"a\\u0062\": {\"c\\/d\": 2}}";
  JsonSource source(text, "k.json");
  EXPECT_EQ(source.locate("/ab").line, 2);
  EXPECT_EQ(source.locate("/ab").column, 2);
  EXPECT_EQ(source.locate("/ab/c~1d").column, 14);
  try {
    JsonSource duplicate("{\"ab\": 1, \"a\\u0062\": 2}", "d.json");
    ADD_FAILURE() << "a duplicate key written with an escape was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate key \"ab\""), std::string::npos) << e.what();
  }
}

TEST(JsonSource, LocatesMembersAndArrayItemsByPointer) {
  const JsonSource source("{\n  \"a\": {\"b\": [1,\n    2]},\n  \"c~/d\": true\n}", "f.json");
  SourceLocation b1 = source.locate("/a/b/1");
  EXPECT_EQ(b1.file, "f.json");
  EXPECT_EQ(b1.jsonPath, "/a/b/1");
  EXPECT_EQ(b1.line, 3);
  EXPECT_EQ(b1.column, 5);
  SourceLocation escaped = source.locate("/" + escapeJsonPointer("c~/d"));
  EXPECT_EQ(escaped.jsonPath, "/c~0~1d");
  EXPECT_EQ(escaped.line, 4);
  EXPECT_EQ(escaped.column, 3);
  // A member that is not there is placed at its closest written parent.
  SourceLocation missing = source.locate("/a/zzz");
  EXPECT_EQ(missing.line, 2);
  EXPECT_EQ(missing.column, 3);
  EXPECT_EQ(missing.jsonPath, "/a/zzz");
}

TEST(JsonSource, ErrorsReadFileLineColumnThenPointer) {
  const JsonSource source("{\"x\": \"text\"}", "f.json");
  InputError e = errorOf([&] { rootOf(source)["x"].number(); });
  EXPECT_STREQ(e.what(), "f.json:1:2: at /x: expected a number, got \"text\"");
}

TEST(JsonSource, SyntaxErrorsGiveLineColumnAndThePrefix) {
  InputError plain = errorOf([] { JsonSource("{\n  \"a\": 1,\n}", "s.json"); });
  EXPECT_EQ(plain.where().line, 3);
  EXPECT_EQ(plain.where().column, 1);
  EXPECT_EQ(std::string(plain.what()).rfind("s.json:3:1: syntax error while parsing object key", 0),
            0u)
      << plain.what();
  InputError prefixed =
      errorOf([] { JsonSource("{\n  \"a\": 1,\n}", "r.json", "invalid JSON: "); });
  EXPECT_EQ(std::string(prefixed.what()).rfind("r.json:3:1: invalid JSON: syntax error", 0), 0u)
      << prefixed.what();
}

TEST(JsonSource, DuplicateKeysAndHugeNumbersAreInputErrors) {
  InputError duplicate = errorOf([] { JsonSource("{\"a\": 1,\n \"a\": 2}", "d.json"); });
  EXPECT_STREQ(duplicate.what(),
               "d.json:2:2: at /a: duplicate key \"a\" (each key may appear once in an object)");
  InputError huge = errorOf([] { JsonSource("{\"n\": [1, 1e999]}", "n.json"); });
  EXPECT_EQ(huge.where().jsonPath, "/n/1");
  EXPECT_EQ(huge.where().column, 11);
}

TEST(JsonSource, CommentsAreAllowed) {
  const JsonSource source("// note\n{\"a\": /* one */ 1}", "c.json");
  EXPECT_EQ(source.root().at("a"), 1);
  EXPECT_EQ(source.locate("/a").line, 2);
}

TEST(JsonNode, KeysComeInTheFileOrder) {
  const JsonSource source(R"({"zeta": 1, "alpha": 2, "mid": 3})", "k.json");
  EXPECT_EQ(rootOf(source).keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
}

TEST(JsonNode, UnknownKeyIsTheFirstInFileOrder) {
  const JsonSource source(R"({"b": 1, "$comment": "x", "zz": 2, "aa": 3})", "u.json");
  const JsonNode root = rootOf(source);
  EXPECT_EQ(root.unknownKey({"b", "zz", "aa"}, /*dollarComments=*/true), std::nullopt);
  EXPECT_EQ(root.unknownKey({"b", "zz", "aa"}), "$comment");
  EXPECT_EQ(root.unknownKey({"b"}, true), "zz");
}

TEST(JsonNode, TypedReadersReturnValues) {
  const JsonSource source(
      R"({"f": 0.5, "i": 7, "b": true, "s": "x", "v": [1, 2, 3], "c": [0.1, 0.2, 0.3],
          "k": "spot"})",
      "t.json");
  const JsonNode root = rootOf(source);
  EXPECT_FLOAT_EQ(root["f"].number(), 0.5f);
  EXPECT_EQ(root["i"].integer(), 7);
  EXPECT_TRUE(root["b"].boolean());
  EXPECT_EQ(root["s"].string(), "x");
  EXPECT_EQ(root["v"].vec3(), Vec3(1.f, 2.f, 3.f));
  Color c = root["c"].color();
  EXPECT_FLOAT_EQ(c.g, 0.2f);
  EXPECT_FLOAT_EQ(c.a, 1.f);
  EXPECT_EQ(root["k"].choice({"point", "spot"}), "spot");
  int absent = 3;
  root.read("nope", absent);
  EXPECT_EQ(absent, 3);
}

TEST(JsonSource, OverridesAreNamedAsTheLocation) {
  JsonSource source(R"({"options": {"samples": 4}})", "o.json");
  source.applyOverride("options.samples=9");
  EXPECT_EQ(source.root()["options"]["samples"], 9);
  EXPECT_EQ(source.locate("/options/samples").file, "--set options.samples=9");
}

TEST(JsonSource, ANulByteIsRefusedWhereItIsInsteadOfEndingTheText) {
  // nlohmann alone would accept `{}` and ignore the rest.
  const std::string text("{\n  \"a\": 1}\0garbage", 19);
  const InputError e = errorOf([&] { JsonSource(text, "f.json", "invalid JSON: "); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_NE(std::string(e.what()).find("invalid JSON: a NUL byte in the text"), std::string::npos)
      << e.what();
}

TEST(JsonSource, NestingDeeperThanTheLimitFailsAtTheBracketBeforeParsing) {
  // 256 levels parse; the 257th `[` is named with its line and column.
  const std::string ok =
      "{\"a\":\n" + std::string(kMaxJsonDepth - 1, '[') + std::string(kMaxJsonDepth - 1, ']') + "}";
  EXPECT_NO_THROW(JsonSource(ok, "ok.json"));
  const std::string deep =
      "{\"a\":\n" + std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']') + "}";
  InputError e = errorOf([&] { JsonSource(deep, "deep.json", "invalid JSON: "); });
  EXPECT_STREQ(e.what(),
               "deep.json:2:256: invalid JSON: nesting deeper than 256 levels of arrays and "
               "objects");
  // 100 000 levels (the scene that took 35 s and then ran out of memory) fail the same way.
  InputError huge =
      errorOf([] { JsonSource(std::string(100000, '[') + std::string(100000, ']'), "huge.json"); });
  EXPECT_STREQ(huge.what(),
               "huge.json:1:257: nesting deeper than 256 levels of arrays and objects");
}

TEST(JsonSource, BracketsInStringsAndCommentsDoNotNest) {
  const std::string brackets(1000, '[');
  const std::string text = "// " + brackets + "\n{\"s\": \"" + brackets + "\\\"" + brackets +
                           "\", /* " + brackets + " */ \"n\": [[1]]}";
  const JsonSource source(text, "s.json");
  EXPECT_EQ(source.root()["s"].get<std::string>().size(), 2001u);
  EXPECT_EQ(findTooDeepNesting(text, 3), SIZE_MAX);
  EXPECT_EQ(findTooDeepNesting(text, 2), text.rfind("[1]"));
}

TEST(JsonSource, DeepOverrideValueFailsNamingTheOverrideShortened) {
  JsonSource source(R"({"options": {"width": 4}})", "o.json");
  const std::string assignment = "options.width=" + std::string(60000, '[');
  InputError e = errorOf([&] { source.applyOverride(assignment); });
  EXPECT_STREQ(e.what(),
               "--set options.width=[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[...: nesting "
               "deeper than 256 levels of arrays and objects (the key's levels included)");
  // The key's two levels count: 254 more fit, 255 do not.
  EXPECT_NO_THROW(
      source.applyOverride("options.width=" + std::string(254, '[') + std::string(254, ']')));
  EXPECT_THROW(
      source.applyOverride("options.width=" + std::string(255, '[') + std::string(255, ']')),
      InputError);
}

TEST(JsonSource, OverrideStringsMustBeUtf8) {
  JsonSource source(R"({"lights": [{"name": "key"}]})", "o.json");
  InputError e = errorOf([&] { source.applyOverride("lights.0=caf\xE9"); });
  EXPECT_STREQ(e.what(), "--set lights.0=caf\xE9: the value is not valid UTF-8 text");
  source.applyOverride("lights.0=caf\xC3\xA9");
  EXPECT_EQ(source.root()["lights"][0], "caf\xC3\xA9");
}

TEST(JsonExcerpt, IsShortForDeepLargeAndInvalidUtf8Values) {
  nlohmann::json deep = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) deep = nlohmann::json::array({std::move(deep)});
  EXPECT_EQ(jsonExcerpt(deep, 10), "[[[[[[[...");
  nlohmann::json wide = nlohmann::json::array();
  for (int i = 0; i < 1000000; ++i) wide.push_back(i);
  EXPECT_EQ(jsonExcerpt(wide, 12), "[0,1,2,3,...");
  EXPECT_EQ(jsonExcerpt(nlohmann::json{{"a", 1}, {"b", "x"}}), R"({"a":1,"b":"x"})");
  EXPECT_EQ(jsonExcerpt(nlohmann::json("caf\xE9")), "\"caf\xEF\xBF\xBD\"");  // U+FFFD
  EXPECT_EQ(jsonExcerpt(nlohmann::json(std::string(100, 'x')), 8), "\"xxxx...");
}

TEST(JsonSource, LocatesEveryItemOfALongOneLineText) {
  // 200 000 items on one line, with two-byte characters so columns count code points.
  std::string text = "\n[";
  std::vector<size_t> starts;
  for (int i = 0; i < 200000; ++i) {
    if (i) text += ", ";
    starts.push_back(text.size());
    text += i % 3 ? "\"\xC3\xA9\"" : std::to_string(i);  // "é"
  }
  text += "]";
  const JsonSource source(text, "long.json");
  for (int i : {0, 1, 2, 4097, 123456, 199999}) {
    const SourceLocation where = source.locate("/" + std::to_string(i));
    size_t column = 1;  // counted the slow way: code points since the line start
    for (size_t b = 1; b < starts[size_t(i)]; ++b)
      if ((static_cast<unsigned char>(text[b]) & 0xC0) != 0x80) ++column;
    EXPECT_EQ(where.line, 2) << i;
    EXPECT_EQ(size_t(where.column), column) << i;
  }
  // The last item, worked out by hand: column 1, "[", the digits of the 66 667 numbers
  // (362 962), 133 332 "é" items of 3 code points and 199 999 ", ".
  EXPECT_EQ(source.locate("/199999").column, 1 + 1 + 362962 + 3 * 133332 + 2 * 199999);
}

}  // namespace
}  // namespace pf
