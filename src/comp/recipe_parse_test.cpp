// Tests of recipe parsing: every operation, and the errors of bad recipes.
#include "comp/recipe_parse.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "comp/comp_operation.h"
#include "core/error.h"
#include "passes/default_recipe.h"

namespace pf {
namespace {

std::string errorOf(const std::string& json) {
  try {
    parseRecipe(json, "r.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RecipeParse, OperationsPastTheLimitAreRefusedWhereTheFirstOneIsBeforeParsingThem) {
  std::string ops;
  for (int i = 0; i < 6; ++i)
    ops += std::string(i ? ",\n" : "") + R"({"op": "gain", "in": "diffuse", "gain": 2})";
  setenv("PASSFORGE_LIMIT_RECIPE_OPERATIONS", "5", 1);
  const std::string e = errorOf("{\"operations\": [" + ops + "]}");
  const std::string wrongOp = errorOf("{\"operations\": [" + ops + R"(, {"op": "nope"}]})");
  setenv("PASSFORGE_LIMIT_RECIPE_OPERATIONS", "6", 1);
  const std::string fits = errorOf("{\"operations\": [" + ops + "]}");
  unsetenv("PASSFORGE_LIMIT_RECIPE_OPERATIONS");
  EXPECT_EQ(e,
            "r.json:6:1: at /operations/5: the recipe has 6 operations, more than the "
            "recipe_operations limit of 5; raise it with --limit recipe_operations=<operations> "
            "(or PASSFORGE_LIMIT_RECIPE_OPERATIONS)");
  // Counted before any operation is read: a bad one past the limit is not reached.
  EXPECT_NE(wrongOp.find("the recipe has 7 operations"), std::string::npos) << wrongOp;
  EXPECT_EQ(fits, "no error");
}

TEST(RecipeParse, DefaultRecipeSumsPassesInTheGivenOrderThenCopiesAlpha) {
  Recipe r = parseRecipe(defaultRecipeJson({"ambient", "diffuse", "emission"}), "default");
  ASSERT_EQ(r.operations.size(), 2u);
  EXPECT_STREQ(r.operations[0].type->name, "plus");
  ASSERT_EQ(r.operations[0].inputs.size(), 3u);
  EXPECT_EQ(r.operations[0].inputs[0].name, "ambient");
  EXPECT_EQ(r.operations[0].inputs[1].name, "diffuse");
  EXPECT_EQ(r.operations[0].inputs[2].name, "emission");
  EXPECT_STREQ(r.operations[1].type->name, "copy_alpha");
  EXPECT_EQ(r.operations[1].inputs[1].name, "beauty");
  EXPECT_EQ(r.output, "comp");
}

TEST(RecipeParse, DefaultRecipeWithoutLightingPassesIsBeautyAsItIs) {
  Recipe r = parseRecipe(defaultRecipeJson({}), "default");
  ASSERT_EQ(r.operations.size(), 1u);
  EXPECT_STREQ(r.operations[0].type->name, "plus");
  ASSERT_EQ(r.operations[0].inputs.size(), 1u);
  EXPECT_EQ(r.operations[0].inputs[0].name, "beauty");
  EXPECT_EQ(r.output, "comp");
}

TEST(RecipeParse, OperandForms) {
  Recipe r = parseRecipe(R"({"operations": [
      {"op": "multiply_add", "a": "diffuse", "b": [1, 0.5, 0.25], "c": 0.1, "out": "x"},
      {"op": "plus", "inputs": [{"name": "occlusion", "channels": ["R"]}, "x"], "out": "y"}]})",
                         "r.json");
  const Operation& mad = r.operations[0];
  EXPECT_EQ(mad.inputs[0].name, "diffuse");
  EXPECT_TRUE(mad.inputs[1].isConstant());
  EXPECT_EQ(mad.inputs[1].constant, (std::vector<float>{1.f, 0.5f, 0.25f}));
  EXPECT_EQ(mad.inputs[2].constant, std::vector<float>{0.1f});
  EXPECT_EQ(r.operations[1].inputs[0].channels, std::vector<std::string>{"R"});
  EXPECT_EQ(r.output, "y");  // defaults to the last result
}

TEST(RecipeParse, OutDefaultsToTheInputSoOperationsCanWorkInPlace) {
  Recipe r =
      parseRecipe(R"({"operations": [{"op": "exposure", "in": "diffuse", "stops": 1}]})", "r.json");
  EXPECT_EQ(r.operations[0].out, "diffuse");  // its stops: CompOps.ExposureScalesColorButNotAlpha
}

TEST(RecipeParse, DefaultsForAoAndCopyAlpha) {
  Recipe r = parseRecipe(R"({"operations": [{"op": "ao", "in": "indirect", "out": "i"},
                                            {"op": "copy_alpha", "in": "i", "out": "c"}]})",
                         "r.json");
  // Their strength's default, 1, is checked on pixels: CompOps.AoMultiplyOnAChosenTerm.
  EXPECT_EQ(r.operations[0].inputs[1].name, "occlusion");
  EXPECT_EQ(r.operations[1].inputs[1].name, "beauty");
}

TEST(RecipeParse, ShuffleChannelForms) {
  Recipe r = parseRecipe(R"({"operations": [{"op": "shuffle", "in": "diffuse",
      "channels": ["B", 0.5, {"name": "depth", "channel": "Z"}], "names": ["R", "G", "Z"],
      "out": "s"}]})",
                         "r.json");
  // One one-channel operand per entry; "names" is checked on the result
  // (CompOps.ShuffleWithConstants).
  const Operation& op = r.operations[0];
  ASSERT_EQ(op.inputs.size(), 3u);
  EXPECT_EQ(op.inputs[0].name, "diffuse");
  EXPECT_EQ(op.inputs[0].channels, std::vector<std::string>{"B"});
  EXPECT_EQ(op.inputs[0].jsonPath, "/operations/0/channels/0");
  EXPECT_EQ(op.inputs[1].constant, std::vector<float>{0.5f});
  EXPECT_EQ(op.inputs[2].name, "depth");
  EXPECT_EQ(op.inputs[2].channels, std::vector<std::string>{"Z"});
}

TEST(RecipeParse, RemixTermsAndLayerMap) {
  Recipe r = parseRecipe(R"({"layers": {"diffuse_key": "ViewLayer.Key"}, "operations": [
      {"op": "remix", "terms": [{"in": "diffuse_key", "stops": -1},
                                {"in": "diffuse_fill", "gain": [1, 0.5, 0.5]}, "diffuse_rim"],
       "out": "diffuse"}]})",
                         "r.json");
  EXPECT_EQ(r.layerNames.at("diffuse_key"), "ViewLayer.Key");
  // One operand per term; the stops and gains are checked on pixels
  // (CompOps.RemixWeightsLightGroups).
  const Operation& op = r.operations[0];
  ASSERT_EQ(op.inputs.size(), 3u);
  EXPECT_EQ(op.inputs[0].name, "diffuse_key");
  EXPECT_EQ(op.inputs[0].jsonPath, "/operations/0/terms/0/in");
  EXPECT_EQ(op.inputs[2].name, "diffuse_rim");
}

TEST(RecipeParse, PlateFileResolvesAgainstTheRecipeDirectory) {
  Recipe r = parseRecipe(R"({"operations": [{"op": "over", "in": "beauty",
      "plate": {"name": "beauty", "file": "plates/sky.exr"}, "out": "c"}]})",
                         "/x/r.json", "/x/recipes");
  EXPECT_EQ(r.operations[0].inputs[1].file, "/x/recipes/plates/sky.exr");
}

TEST(RecipeParse, ErrorsNameTheJsonPath) {
  EXPECT_NE(errorOf(R"({"operations": [{"op": "blend", "a": "x"}]})")
                .find("r.json:1:18: at /operations/0/op: unknown operation \"blend\""),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"operations": [{"op": "plsu", "inputs": ["x"]}]})")
                .find("unknown operation \"plsu\" (did you mean \"plus\"?) (known: plus, "),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"operations": [{"op": "plus", "inputs": ["a", true]}]})")
                .find("/operations/0/inputs/1"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"operations": [{"op": "exposure", "in": "a"}]})").find("missing \"stops\""),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"operations": []})").find("/operations: expected a non-empty array"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"passforge_recipe": 2, "operations": [{"op": "plus", "inputs": ["a"]}]})")
                .find("unsupported recipe version 2"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"operations": [{"op": "plus", "inputs": [1, 2]}]})").find("missing \"out\""),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"operations": [{"op": "shuffle", "channels": ["R"], "out": "s"}]})")
                .find("needs the operation's \"in\""),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"operations": [{"op": "gain", "in": "a", "gain": 1e39}]})").find("out of range"),
      std::string::npos);
}

// One sentence for an unknown key at every level (core/json_object_reader.h), at the key,
// before any value of that object is read; an operation's keys are those of its row.
TEST(RecipeParse, UnknownKeysAreNamedAtTheirPlaceInOneSentence) {
  EXPECT_EQ(errorOf(R"({"operatons": []})"),
            "r.json:1:2: at /operatons: unknown key \"operatons\" in the recipe (did you mean "
            "\"operations\"?)");
  EXPECT_EQ(errorOf(R"({"operations": [{"op": "plus", "inputs": ["a"], "outt": "x"}]})"),
            "r.json:1:49: at /operations/0/outt: unknown key \"outt\" in the \"plus\" operation "
            "(did you mean \"out\"?)");
  // Named before the missing "stops" the typo causes.
  EXPECT_EQ(errorOf(R"({"operations": [{"op": "exposure", "in": "a", "stop": 1}]})"),
            "r.json:1:47: at /operations/0/stop: unknown key \"stop\" in the \"exposure\" "
            "operation (did you mean \"stops\"?)");
  EXPECT_EQ(
      errorOf(R"({"operations": [{"op": "shuffle", "channels": [1], "zzz": 1, "out": "x"}]})"),
      "r.json:1:52: at /operations/0/zzz: unknown key \"zzz\" in the \"shuffle\" operation "
      "(valid keys: op, out, channels, in, names)");
  // A key of another operation is not one of this one's.
  EXPECT_NE(errorOf(R"({"operations": [{"op": "plus", "inputs": ["a"], "stops": 1}]})")
                .find("at /operations/0/stops: unknown key \"stops\" in the \"plus\" operation"),
            std::string::npos);
  EXPECT_EQ(errorOf(R"({"operations": [{"op": "plus", "inputs": [{"nme": "a"}]}]})"),
            "r.json:1:44: at /operations/0/inputs/0/nme: unknown key \"nme\" in an operand (did "
            "you mean \"name\"?)");
  EXPECT_EQ(errorOf(R"({"operations": [{"op": "remix", "terms": [{"in": "a", "stps": 1}]}]})"),
            "r.json:1:55: at /operations/0/terms/0/stps: unknown key \"stps\" in a remix term "
            "(did you mean \"stops\"?)");
  EXPECT_EQ(
      errorOf(
          R"({"operations": [{"op": "shuffle", "channels": [{"name": "a", "chanel": "R"}], "out": "x"}]})"),
      "r.json:1:62: at /operations/0/channels/0/chanel: unknown key \"chanel\" in a shuffle "
      "channel (did you mean \"channel\"?)");
}

TEST(RecipeParse, SyntaxErrorsGiveLineAndColumn) {
  std::string e = errorOf("{\n  \"operations\": [\n    {\"op\": \"plus\",, }\n  ]\n}");
  EXPECT_NE(e.find("r.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
}

TEST(RecipeParse, SemanticErrorsGiveTheLineAndColumnOfTheValue) {
  std::string e =
      errorOf("{\"operations\": [\n  {\"op\": \"gain\", \"in\": \"a\",\n   \"gain\": \"x\"}]}");
  EXPECT_EQ(e, "r.json:3:4: at /operations/0/gain: expected a number or an array of numbers") << e;
  EXPECT_EQ(errorOf("{}"), "r.json:1:1: at /: missing \"operations\"");
}

TEST(RecipeParse, MissingFileIsAnInputError) {
  EXPECT_THROW(loadRecipeFile("/nonexistent/recipe.json"), InputError);
}

}  // namespace
}  // namespace pf

namespace pf {
namespace {

// Every recipe shown in docs/compositing.md parses (tests run from the repo root).
TEST(RecipeParse, EveryRecipeInTheDocsParses) {
  std::ifstream in("docs/compositing.md");
  ASSERT_TRUE(in) << "run from the repository root";
  std::string line, block;
  bool inJson = false;
  int parsed = 0;
  while (std::getline(in, line)) {
    if (!inJson && line == "```json") {
      inJson = true;
      block.clear();
    } else if (inJson && line == "```") {
      inJson = false;
      EXPECT_NO_THROW(parseRecipe(block, "docs/compositing.md")) << block;
      ++parsed;
    } else if (inJson) {
      block += line + "\n";
    }
  }
  EXPECT_GE(parsed, 5);
}

}  // namespace
}  // namespace pf
