// Every operation against hand-computed pixels, on in-memory layers of two pixels.
#include "comp/comp_program.h"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "comp/recipe_parse.h"
#include "core/error.h"

namespace pf {
namespace {

struct MemLayer {
  std::vector<std::string> channels;
  std::vector<float> pixels;  // 2 pixels, interleaved
};

using MemFile = std::map<std::string, MemLayer>;

class MemCatalog : public LayerCatalog {
 public:
  std::map<std::string, MemFile> files;
  const std::vector<std::string>* findLayer(const std::string& file,
                                            const std::string& layer) const override {
    auto f = files.find(file);
    if (f == files.end()) return nullptr;
    auto l = f->second.find(layer);
    return l == f->second.end() ? nullptr : &l->second.channels;
  }
  std::vector<std::string> describeLayers(const std::string& file) const override {
    std::vector<std::string> out;
    for (const auto& [name, layer] : files.at(file)) out.push_back(name);
    return out;
  }
  std::string displayName(const std::string& file) const override {
    return file.empty() ? "in.exr" : file;
  }
};

constexpr size_t kPixels = 2;

MemCatalog sampleCatalog() {
  MemCatalog c;
  MemFile& f = c.files[""];
  f["beauty"] = {{"R", "G", "B", "A"}, {1.5f, 2.5f, 3.5f, 1.f, 0.75f, 0.5f, 0.25f, 0.5f}};
  f["diffuse"] = {{"R", "G", "B"}, {1.f, 2.f, 3.f, 0.5f, 0.25f, 0.f}};
  f["specular"] = {{"R", "G", "B"}, {0.5f, 0.5f, 0.5f, 0.25f, 0.25f, 0.25f}};
  f["diffuse_key"] = {{"R", "G", "B"}, {0.75f, 1.5f, 2.f, 0.25f, 0.f, 0.f}};
  f["diffuse_fill"] = {{"R", "G", "B"}, {0.25f, 0.5f, 1.f, 0.25f, 0.25f, 0.f}};
  f["occlusion"] = {{"R", "G", "B", "A"}, {0.5f, 0.5f, 0.5f, 1.f, 0.f, 0.25f, 1.f, 1.f}};
  f["depth"] = {{"Z"}, {2.f, 0.f}};
  c.files["plate.exr"]["beauty"] = {{"R", "G", "B"}, {0.1f, 0.2f, 0.4f, 1.f, 1.f, 1.f}};
  return c;
}

// Runs a compiled program over the catalog's in-memory pixels.
std::vector<float> run(const CompProgram& program, const MemCatalog& catalog) {
  std::vector<std::vector<float>> strips(program.files.size());
  std::vector<float*> pointers;
  for (size_t f = 0; f < program.files.size(); ++f) {
    const std::vector<ChannelRef>& refs = program.fileChannels[f];
    strips[f].resize(kPixels * refs.size());
    for (size_t k = 0; k < refs.size(); ++k) {
      const MemLayer& layer = catalog.files.at(program.files[f]).at(refs[k].layer);
      size_t c = std::find(layer.channels.begin(), layer.channels.end(), refs[k].channel) -
                 layer.channels.begin();
      for (size_t p = 0; p < kPixels; ++p)
        strips[f][p * refs.size() + k] = layer.pixels[p * layer.channels.size() + c];
    }
    pointers.push_back(strips[f].data());
  }
  StripEvaluator evaluator(program);
  const float* out = evaluator.run(pointers, kPixels);
  return std::vector<float>(out, out + kPixels * program.outputChannels().size());
}

struct Comp {
  std::vector<std::string> channels;
  std::vector<float> pixels;
};

Comp comp(const std::string& operations, const std::vector<std::string>& gains = {}) {
  MemCatalog catalog = sampleCatalog();
  Recipe recipe = parseRecipe("{\"operations\": [" + operations + "]}", "r.json");
  std::vector<PassGain> parsed;
  for (const std::string& g : gains) parsed.push_back(parsePassGain(g));
  CompProgram program = compileRecipe(recipe, catalog, parsed);
  return {program.outputChannels(), run(program, catalog)};
}

std::string compError(const std::string& operations, const std::vector<std::string>& gains = {}) {
  try {
    comp(operations, gains);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

using V = std::vector<float>;
using S = std::vector<std::string>;

TEST(CompOps, PlusSumsLeftToRight) {
  Comp c = comp(R"({"op": "plus", "inputs": ["diffuse", "specular", 0.25], "out": "x"})");
  EXPECT_EQ(c.channels, (S{"R", "G", "B"}));
  EXPECT_EQ(c.pixels, (V{1.75f, 2.75f, 3.75f, 1.f, 0.75f, 0.5f}));
}

TEST(CompOps, MultiplyWithPerChannelConstant) {
  Comp c = comp(R"({"op": "multiply", "inputs": ["diffuse", [2, 0.5, 4]], "out": "x"})");
  EXPECT_EQ(c.pixels, (V{2.f, 1.f, 12.f, 1.f, 0.125f, 0.f}));
}

TEST(CompOps, SubtractBroadcastsAOneChannelImage) {
  Comp c = comp(R"({"op": "subtract", "a": "diffuse", "b": "depth", "out": "x"})");
  EXPECT_EQ(c.pixels, (V{-1.f, 0.f, 1.f, 0.5f, 0.25f, 0.f}));
}

TEST(CompOps, DivideGivesZeroWhereTheDivisorIsZero) {
  // pixel 2: 0.5/0.25, 0.25/0.25, 0/0.25; divisor specular; then diffuse / depth (0 at pixel 2)
  Comp c = comp(R"({"op": "divide", "a": "diffuse", "b": "specular", "out": "x"})");
  EXPECT_EQ(c.pixels, (V{2.f, 4.f, 6.f, 2.f, 1.f, 0.f}));
  Comp z = comp(R"({"op": "divide", "a": "diffuse", "b": "depth", "out": "x"})");
  EXPECT_EQ(z.pixels, (V{0.5f, 1.f, 1.5f, 0.f, 0.f, 0.f}));  // 0.5/0, 0.25/0 and 0/0 -> 0
}

TEST(CompOps, MultiplyAdd) {
  Comp c = comp(R"({"op": "multiply_add", "a": "diffuse", "b": 2, "c": "specular", "out": "x"})");
  EXPECT_EQ(c.pixels, (V{2.5f, 4.5f, 6.5f, 1.25f, 0.75f, 0.25f}));
}

TEST(CompOps, ExposureScalesColorButNotAlpha) {
  Comp c = comp(R"({"op": "exposure", "in": "beauty", "stops": -1, "out": "x"})");
  EXPECT_EQ(c.channels, (S{"R", "G", "B", "A"}));
  EXPECT_EQ(c.pixels, (V{0.75f, 1.25f, 1.75f, 1.f, 0.375f, 0.25f, 0.125f, 0.5f}));
}

TEST(CompOps, GainTintsPerChannel) {
  Comp c = comp(R"({"op": "gain", "in": "diffuse", "gain": [1, 0.5, 2], "out": "x"})");
  EXPECT_EQ(c.pixels, (V{1.f, 1.f, 6.f, 0.5f, 0.125f, 0.f}));
  EXPECT_NE(compError(R"({"op": "gain", "in": "diffuse", "gain": [1, 2], "out": "x"})")
                .find("2 gain values for 3 color channels"),
            std::string::npos);
}

TEST(CompOps, RemixWeightsLightGroups) {
  Comp c = comp(R"({"op": "remix", "terms": [{"in": "diffuse_key", "stops": 1},
                                             {"in": "diffuse_fill", "gain": [0, 1, 2]}],
                    "out": "diffuse"})");
  // key * 2 + fill * (0, 1, 2)
  EXPECT_EQ(c.pixels, (V{1.5f, 3.5f, 6.f, 0.5f, 0.25f, 0.f}));
}

TEST(CompOps, AoMultiplyOnAChosenTerm) {
  // diffuse * (1 - 0.5 + 0.5 * occlusion.RGB)
  Comp c = comp(R"({"op": "ao", "in": "diffuse", "strength": 0.5, "out": "x"})");
  EXPECT_EQ(c.pixels, (V{0.75f, 1.5f, 2.25f, 0.25f, 0.15625f, 0.f}));
  // A one-channel occlusion broadcasts; the term's alpha is left alone.
  Comp a = comp(R"({"op": "ao", "in": "beauty", "occlusion": "depth", "out": "x"})");
  EXPECT_EQ(a.pixels, (V{3.f, 5.f, 7.f, 1.f, 0.f, 0.f, 0.f, 0.5f}));
}

TEST(CompOps, OverOntoAPlateWithoutAlpha) {
  // beauty over plate: fg + plate * (1 - fg.A); the plate has no alpha, so it counts as 1.
  Comp c = comp(R"({"op": "over", "in": "beauty",
                    "plate": {"name": "beauty", "file": "plate.exr"}, "out": "x"})");
  EXPECT_EQ(c.pixels, (V{1.5f, 2.5f, 3.5f, 1.f, 1.25f, 1.f, 0.75f, 1.f}));
}

TEST(CompOps, OverOntoAnRgbaPlateAndAConstant) {
  Comp c = comp(R"({"op": "over", "in": "beauty", "plate": "occlusion", "out": "x"})");
  EXPECT_EQ(c.pixels, (V{1.5f, 2.5f, 3.5f, 1.f, 0.75f, 0.625f, 0.75f, 1.f}));
  Comp k = comp(R"({"op": "over", "in": "beauty", "plate": [0, 0, 1], "out": "x"})");
  EXPECT_EQ(k.pixels, (V{1.5f, 2.5f, 3.5f, 1.f, 0.75f, 0.5f, 0.75f, 1.f}));
  EXPECT_NE(compError(R"({"op": "over", "in": "diffuse", "plate": "specular", "out": "x"})")
                .find("has no A channel"),
            std::string::npos);
}

TEST(CompOps, CopyAlphaFromBeauty) {
  Comp c = comp(R"({"op": "copy_alpha", "in": "diffuse", "out": "x"})");
  EXPECT_EQ(c.channels, (S{"R", "G", "B", "A"}));
  EXPECT_EQ(c.pixels, (V{1.f, 2.f, 3.f, 1.f, 0.5f, 0.25f, 0.f, 0.5f}));
}

TEST(CompOps, ShuffleWithConstants) {
  Comp c = comp(R"({"op": "shuffle", "in": "diffuse",
                    "channels": ["B", "R", 0.5, {"name": "beauty", "channel": "A"}], "out": "x"})");
  EXPECT_EQ(c.channels, (S{"R", "G", "B", "A"}));
  EXPECT_EQ(c.pixels, (V{3.f, 1.f, 0.5f, 1.f, 0.f, 0.5f, 0.5f, 0.5f}));
  Comp z = comp(R"({"op": "shuffle", "channels": [{"name": "depth", "channel": "Z"}, 1],
                    "names": ["Z", "W"], "out": "x"})");
  EXPECT_EQ(z.channels, (S{"Z", "W"}));
  EXPECT_EQ(z.pixels, (V{2.f, 1.f, 0.f, 1.f}));
}

TEST(CompOps, ChannelSelectionAndChainedResults) {
  Comp c = comp(
      R"({"op": "plus", "inputs": ["diffuse", {"name": "occlusion", "channels": ["R", "G", "B"]}], "out": "x"},
                   {"op": "exposure", "in": "x", "stops": 1},
                   {"op": "subtract", "a": "x", "b": "diffuse", "out": "y"})");
  // 2 * (diffuse + occ.RGB) - diffuse
  EXPECT_EQ(c.pixels, (V{2.f, 3.f, 4.f, 0.5f, 0.75f, 2.f}));
}

TEST(CompOps, GainOnOnePassChangesExactlyThatTerm) {
  Comp base = comp(R"({"op": "plus", "inputs": ["diffuse", "specular"], "out": "x"})");
  Comp lifted =
      comp(R"({"op": "plus", "inputs": ["diffuse", "specular"], "out": "x"})", {"specular=1"});
  for (size_t i = 0; i < base.pixels.size(); ++i) {
    float specular = sampleCatalog().files[""]["specular"].pixels[i];
    EXPECT_EQ(lifted.pixels[i], base.pixels[i] + specular);
  }
  Comp unchanged = comp(R"({"op": "plus", "inputs": ["diffuse", "specular"], "out": "x"})",
                        {"specular=0", "diffuse=1,1,1"});
  EXPECT_EQ(unchanged.pixels, base.pixels);
  Comp tinted =
      comp(R"({"op": "plus", "inputs": ["diffuse", "specular"], "out": "x"})", {"diffuse=0,1,0.5"});
  EXPECT_EQ(tinted.pixels, (V{0.5f, 2.5f, 2.f, 0.25f, 0.5f, 0.25f}));
}

TEST(CompOps, LightGroupGainsRegradeTheGroupsShareOfThePassesRead) {
  const std::string sum = R"({"op": "plus", "inputs": ["diffuse", "specular"], "out": "x"})";
  const Comp base = comp(sum);
  MemFile f = sampleCatalog().files[""];
  // key one stop up: diffuse + (2 - 1) x diffuse_key, specular has no key group.
  const Comp lifted = comp(sum, {"key=1"});
  for (size_t i = 0; i < base.pixels.size(); ++i)
    EXPECT_EQ(lifted.pixels[i], f["diffuse"].pixels[i] + f["diffuse_key"].pixels[i] * 1.f +
                                    f["specular"].pixels[i])
        << i;
  // The layer name works the same; gain 1 (0 stops, or 1,1,1) is the pass bit for bit.
  EXPECT_EQ(comp(sum, {"diffuse_key=1"}).pixels, lifted.pixels);
  EXPECT_EQ(comp(sum, {"key=0", "fill=1,1,1"}).pixels, base.pixels);
  // Groups combine, and combine with a gain on the pass itself (applied as it is read).
  const Comp tinted = comp(sum, {"key=0,1,1", "fill=1,1,0.5"});
  for (size_t p = 0; p < kPixels; ++p)
    for (size_t c = 0; c < 3; ++c) {
      const size_t i = p * 3 + c;
      const float key = c == 0 ? -1.f : 0.f, fill = c == 2 ? -0.5f : 0.f;
      const float diffuse = f["diffuse"].pixels[i] + f["diffuse_key"].pixels[i] * key +
                            f["diffuse_fill"].pixels[i] * fill;
      EXPECT_FLOAT_EQ(tinted.pixels[i], diffuse + f["specular"].pixels[i]) << i;
    }
  EXPECT_NE(compError(sum, {"rim=1"}).find("no layer it reads has a light group of that name"),
            std::string::npos);
}

TEST(CompOps, ReadsOnlyTheChannelsUsed) {
  MemCatalog catalog = sampleCatalog();
  Recipe recipe = parseRecipe(
      R"({"operations": [{"op": "copy_alpha", "in": "diffuse", "from": "beauty", "out": "x"}]})",
      "r.json");
  CompProgram program = compileRecipe(recipe, catalog);
  ASSERT_EQ(program.fileChannels[0].size(), 4u);
  EXPECT_EQ(program.fileChannels[0][3].layer, "beauty");
  EXPECT_EQ(program.fileChannels[0][3].channel, "A");
}

TEST(CompErrors, UnknownLayerNamesItAndListsTheFile) {
  std::string e = compError(R"({"op": "plus", "inputs": ["difuse", "specular"], "out": "x"})");
  EXPECT_NE(e.find("/operations/0/inputs/0: no layer or result named \"difuse\" in in.exr"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("the file has: beauty, depth, diffuse"), std::string::npos) << e;
}

TEST(CompErrors, ChannelCountMismatch) {
  std::string e = compError(R"({"op": "plus", "inputs": ["diffuse", "beauty"], "out": "x"})");
  EXPECT_NE(e.find("channel-count mismatch"), std::string::npos) << e;
  EXPECT_NE(e.find("/operations/0/inputs/0"), std::string::npos) << e;  // the one that does not fit
  EXPECT_NE(e.find("layer \"beauty\" (4 channels: R,G,B,A)"), std::string::npos) << e;
}

TEST(CompErrors, CompileErrorsNameTheLineAndColumn) {
  // The recipe text: the operation on line 2, its first input at column 29.
  MemCatalog catalog = sampleCatalog();
  Recipe recipe = parseRecipe(
      "{\"operations\": [\n"
      "  {\"op\": \"plus\", \"inputs\": [\"diffuse\", \"beauty\"], \"out\": \"x\"}]}",
      "r.json");
  try {
    compileRecipe(recipe, catalog);
    ADD_FAILURE() << "a channel-count mismatch compiled";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "r.json");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 29);
    EXPECT_EQ(e.where().jsonPath, "/operations/0/inputs/0");
  }
}

TEST(CompErrors, UnknownChannelAndOutput) {
  EXPECT_NE(
      compError(R"({"op": "plus", "inputs": [{"name": "depth", "channels": ["X"]}], "out": "x"})")
          .find("layer \"depth\" has no channel \"X\" (it has Z)"),
      std::string::npos);
  MemCatalog catalog = sampleCatalog();
  Recipe recipe = parseRecipe(
      R"({"operations": [{"op": "plus", "inputs": ["diffuse"], "out": "x"}], "output": "y"})",
      "r.json");
  EXPECT_THROW(compileRecipe(recipe, catalog), InputError);
}

// Issue #31: a result's buffer is given to a later result once its last reader ran, so a
// long chain needs a few buffers, not one per operation (20 000 operations took 5.7 GB).
TEST(CompLiveness, AChainOfOperationsReusesTwoBuffers) {
  std::string ops = R"({"op": "plus", "inputs": ["diffuse"], "out": "r0"})";
  for (int i = 1; i < 2000; ++i)
    ops += fmt::format(R"(, {{"op": "plus", "inputs": ["r{}", 0.001], "out": "r{}"}})", i - 1, i);
  MemCatalog catalog = sampleCatalog();
  const CompProgram program = compileRecipe(parseRecipe("{\"operations\": [" + ops + "]}", "r.json"), catalog);
  const ResultSlots slots = assignResultSlots(program);
  ASSERT_EQ(slots.slotOf.size(), 2000u);
  EXPECT_EQ(slots.slotChannels.size(), 2u);
  const std::vector<float> pixels = run(program, catalog);
  ASSERT_EQ(pixels.size(), 6u);
  EXPECT_NEAR(pixels[0], 1.f + 1999 * 0.001f, 1e-3f);
  EXPECT_NEAR(pixels[5], 0.f + 1999 * 0.001f, 1e-3f);
}

TEST(CompLiveness, AResultReadLaterKeepsItsBufferAndNoStepWritesWhatItReads) {
  // "keep" is read by the last step: the buffers of a, b, c may be reused, not keep's.
  Comp c = comp(R"({"op": "gain", "in": "diffuse", "gain": 2, "out": "keep"},
                   {"op": "plus", "inputs": ["specular", 1], "out": "a"},
                   {"op": "plus", "inputs": ["a", "a"], "out": "b"},
                   {"op": "multiply", "inputs": ["b", 0.5], "out": "c"},
                   {"op": "subtract", "a": "keep", "b": "c", "out": "x"})");
  // keep = 2 x diffuse; c = specular + 1
  EXPECT_EQ(c.pixels, (V{0.5f, 2.5f, 4.5f, -0.25f, -0.75f, -1.25f}));
  MemCatalog catalog = sampleCatalog();
  const CompProgram program = compileRecipe(
      parseRecipe(R"({"operations": [{"op": "gain", "in": "diffuse", "gain": 2, "out": "keep"},
                   {"op": "plus", "inputs": ["specular", 1], "out": "a"},
                   {"op": "plus", "inputs": ["a", "a"], "out": "b"},
                   {"op": "multiply", "inputs": ["b", 0.5], "out": "c"},
                   {"op": "subtract", "a": "keep", "b": "c", "out": "x"}]})",
                  "r.json"),
      catalog);
  const ResultSlots slots = assignResultSlots(program);
  for (const CompiledStep& step : program.steps)
    for (const CompiledValue& v : step.inputs)
      if (v.kind == CompiledValue::Kind::Result) {
        EXPECT_NE(slots.slotOf[size_t(v.index)], slots.slotOf[size_t(step.result)]);
      }
  EXPECT_EQ(slots.slotChannels.size(), 3u);  // keep, and two for the chain a -> b -> c -> x
}

TEST(CompErrors, MappedLayerMissing) {
  MemCatalog catalog = sampleCatalog();
  Recipe recipe = parseRecipe(R"({"layers": {"diffuse": "ViewLayer.DiffCol"},
      "operations": [{"op": "plus", "inputs": ["diffuse"], "out": "x"}]})",
                              "r.json");
  try {
    compileRecipe(recipe, catalog);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("maps to layer \"ViewLayer.DiffCol\""), std::string::npos);
  }
}

TEST(CompErrors, GainOnALayerTheRecipeDoesNotRead) {
  std::string e = compError(R"({"op": "plus", "inputs": ["diffuse"], "out": "x"})", {"specular=1"});
  EXPECT_NE(e.find("the recipe reads no layer named \"specular\", and no layer it reads has a "
                   "light group of that name (it reads: diffuse)"),
            std::string::npos)
      << e;
  EXPECT_THROW(parsePassGain("diffuse"), InputError);
  EXPECT_THROW(parsePassGain("diffuse=1,2"), InputError);
  EXPECT_THROW(parsePassGain("diffuse=x"), InputError);
  EXPECT_FLOAT_EQ(parsePassGain("diffuse=-2").factors[0], 0.25f);
}

}  // namespace
}  // namespace pf
