// Tests of the diff thresholds: defaults, overrides and bad files.
#include "diff/thresholds.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace pf {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The message of the InputError that `f` throws, or "" when it throws none.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DiffThresholds, DefaultsPerClassAndLayer) {
  const DiffThresholds t = defaultDiffThresholds();
  const LayerThreshold diffuse = t.forLayer("diffuse", PassClass::Lighting);
  EXPECT_EQ(diffuse.mode, CompareMode::Tolerance);
  EXPECT_EQ(diffuse.fail.abs, 0.01);
  EXPECT_EQ(diffuse.fail.relative, 0.02);
  EXPECT_EQ(diffuse.fail.percent, 0.1);
  EXPECT_TRUE(std::isinf(diffuse.fail.hard));

  EXPECT_EQ(t.forLayer("instance_id", PassClass::Data).mode, CompareMode::Exact);
  EXPECT_EQ(t.forLayer("material_id", PassClass::Data).fail, Tolerance{});
  const LayerThreshold depth = t.forLayer("depth", PassClass::Data);
  EXPECT_EQ(depth.mode, CompareMode::Tolerance);
  EXPECT_EQ(depth.fail.relative, 1e-4);
  const LayerThreshold n = t.forLayer("N", PassClass::Data);
  EXPECT_EQ(n.mode, CompareMode::Angular);
  EXPECT_EQ(n.fail.abs, 0.5);
  // A data layer without its own entry gets the data class values.
  EXPECT_EQ(t.forLayer("motion", PassClass::Data).fail.abs, 1e-6);
  EXPECT_TRUE(t.recombination.enabled);
  EXPECT_FALSE(t.allowAddedLayers);
}

TEST(DiffThresholds, ShippedConfigEqualsTheBuiltInDefaults) {
  const std::string path = std::string(PASSFORGE_SOURCE_DIR) + "/config/diff-thresholds.json";
  const std::string text = readFile(path);
  ASSERT_FALSE(text.empty()) << path;
  // Applied over nothing, the file must rebuild the defaults exactly.
  EXPECT_EQ(applyDiffConfig(text, path, DiffThresholds{}), defaultDiffThresholds());
  // And applied over the defaults it changes nothing.
  EXPECT_EQ(loadDiffThresholds(path), defaultDiffThresholds());
}

TEST(DiffThresholds, LayerEntriesOverrideOnlyTheFieldsTheyName) {
  const DiffThresholds t = applyDiffConfig(R"({
      "classes": { "lighting": { "failPercent": 1 } },
      "layers": { "depth": { "failRelative": 0.01 },
                  "specular": { "fail": 0.5, "hardFail": 2 },
                  "diffuse_*": { "mode": "exact" },
                  "diffuse_key": { "skip": true } } })",
                                           "t.json", defaultDiffThresholds());
  const LayerThreshold spec = t.forLayer("specular", PassClass::Lighting);
  EXPECT_EQ(spec.fail.abs, 0.5);
  EXPECT_EQ(spec.fail.hard, 2.0);
  EXPECT_EQ(spec.fail.relative, 0.02);  // from the class
  EXPECT_EQ(spec.fail.percent, 1.0);    // the class as changed by this config
  const LayerThreshold depth = t.forLayer("depth", PassClass::Data);
  EXPECT_EQ(depth.fail.relative, 0.01);
  EXPECT_EQ(depth.fail.abs, 1e-5);  // the built-in depth entry's other fields stay
  EXPECT_EQ(t.forLayer("diffuse_fill", PassClass::LightGroup).mode, CompareMode::Exact);
  // The exact name wins over the glob.
  const LayerThreshold key = t.forLayer("diffuse_key", PassClass::LightGroup);
  EXPECT_TRUE(key.skip);
  EXPECT_EQ(key.mode, CompareMode::Tolerance);
}

TEST(DiffThresholds, LaterGlobWins) {
  const DiffThresholds t =
      applyDiffConfig(R"({"layers": {"spec*": {"fail": 1}, "specular*": {"fail": 2}}})", "t.json",
                      defaultDiffThresholds());
  EXPECT_EQ(t.forLayer("specular_rim", PassClass::LightGroup).fail.abs, 2.0);
  EXPECT_EQ(t.forLayer("spec", PassClass::Lighting).fail.abs, 1.0);
}

TEST(DiffThresholds, ErrorsNameTheFileAndJsonPath) {
  auto apply = [](const std::string& text) {
    return errorOf([&] { applyDiffConfig(text, "cfg.json", defaultDiffThresholds()); });
  };
  EXPECT_EQ(apply(R"({"classes": {"lighting": {"fial": 1}}})"),
            "cfg.json:1:27: at /classes/lighting/fial: unknown key \"fial\" in classes.lighting "
            "(did you mean \"fail\"?)");
  EXPECT_EQ(apply(R"({"layout": {"allowAddedLayer": true}})"),
            "cfg.json:1:13: at /layout/allowAddedLayer: unknown key \"allowAddedLayer\" in layout "
            "(did you mean \"allowAddedLayers\"?)");
  EXPECT_EQ(apply(R"({"recombinaton": {}})"),
            "cfg.json:1:2: at /recombinaton: unknown key \"recombinaton\" in the thresholds (did "
            "you mean \"recombination\"?)");
  // Without a close key, the sentence lists the keys.
  EXPECT_EQ(apply(R"({"metadata": {"zzz": 1}})"),
            "cfg.json:1:15: at /metadata/zzz: unknown key \"zzz\" in metadata (valid keys: "
            "ignore, failOn)");
  EXPECT_EQ(apply(R"({"layers": {"depth": {"fail": -1}}})"),
            "cfg.json:1:23: at /layers/depth/fail: expected a number >= 0, got -1");
  EXPECT_EQ(apply(R"({"layers": {"N": {"mode": "angle"}}})"),
            "cfg.json:1:19: at /layers/N/mode: unknown mode 'angle' (expected one of exact, "
            "tolerance, angular)");
  EXPECT_EQ(apply(R"({"classes": {"lightning": {}}})")
                .rfind("cfg.json:1:14: at /classes/lightning: "
                       "unknown pass class 'lightning'",
                       0),
            0u);
  EXPECT_EQ(apply(R"({"layers": {"uv": {"failPercent": 150}}})"),
            "cfg.json:1:20: at /layers/uv/failPercent: a percentage must be at most 100, got 150");
  EXPECT_EQ(apply(R"({"metadata": {"ignore": ["a", 3]}})"),
            "cfg.json:1:31: at /metadata/ignore/1: expected a string, got number");
  EXPECT_EQ(apply(R"({"recombination": {"enabled": "yes"}})"),
            "cfg.json:1:20: at /recombination/enabled: expected true or false, got string");
  EXPECT_EQ(apply(R"([1, 2])"), "cfg.json:1:1: at /: expected an object, got array");
  // hardFail takes null (unlimited), fail does not.
  EXPECT_EQ(apply(R"({"layers": {"uv": {"hardFail": null}}})"), "");
  EXPECT_EQ(apply(R"({"layers": {"uv": {"fail": null}}})"),
            "cfg.json:1:20: at /layers/uv/fail: expected a number, got null");
}

TEST(DiffThresholds, SyntaxErrorsGiveLineAndColumn) {
  const std::string message =
      errorOf([] { applyDiffConfig("{\n  \"layers\": {\n    \"N\" 3\n}", "bad.json", {}); });
  EXPECT_EQ(message.rfind("bad.json:3:9: invalid JSON: syntax error", 0), 0u) << message;
}

TEST(DiffThresholds, ErrorsGiveTheLineAndColumnOfTheKey) {
  const std::string message = errorOf(
      [] { applyDiffConfig("{\n  \"layers\": {\n    \"N\": {\"skip\": 1}}}", "l.json", {}); });
  EXPECT_EQ(message, "l.json:3:11: at /layers/N/skip: expected true or false, got number");
}

TEST(DiffThresholds, CommentsAndDollarKeysAreAllowed) {
  const DiffThresholds t = applyDiffConfig(
      "// regression thresholds\n{\"$comment\": \"x\", \"layout\": {\"allowAddedLayers\": true}}",
      "t.json", defaultDiffThresholds());
  EXPECT_TRUE(t.allowAddedLayers);
}

TEST(DiffThresholds, MissingConfigFileIsAnInputError) {
  EXPECT_EQ(errorOf([] { loadDiffThresholds("/nonexistent/thresholds.json"); }),
            "/nonexistent/thresholds.json: cannot read the thresholds file: No such file or "
            "directory");
}

}  // namespace
}  // namespace pf
