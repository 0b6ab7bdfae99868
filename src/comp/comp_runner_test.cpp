// passforge comp on real EXR files: recombination identity, gains, foreign (Blender-style)
// files, display outputs and the bad-input corpus.
#include "comp/comp_runner.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "comp/comp_test_support.h"
#include "core/error.h"
#include "io/exr_reader.h"
#include "io/exr_writer.h"
#include "passes/default_recipe.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using comp_test::TempDir;

std::vector<float> readLayer(const std::string& path, const std::string& layer,
                             std::vector<std::string>* names = nullptr,
                             std::vector<PixelType>* types = nullptr) {
  auto file = ExrFile::open(path);
  const LayerInfo* info = file->findLayer(layer);
  if (!info) throw std::runtime_error("no layer " + layer + " in " + path);
  std::vector<const ChannelInfo*> channels;
  for (const ChannelInfo& c : info->channels) {
    channels.push_back(&c);
    if (names) names->push_back(c.shortName);
    if (types) types->push_back(c.type);
  }
  std::vector<float> out;
  file->readChannels(channels, 0, file->parts()[channels[0]->part].dataWindow.height(), out);
  return out;
}

// No output and no temporary file next to where it would have been.
void expectNothingWritten(const TempDir& dir, const std::string& name) {
  EXPECT_FALSE(fs::exists(dir.file(name)));
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

std::string inputErrorOf(const CompOptions& options) {
  try {
    runComp(options);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

TEST(CompRun, DefaultRecipeReproducesBeautyBitExactly) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(37, 29, PixelType::Float);
  writeExr(dir.file("in.exr"), image, {});
  for (int threads : {1, 2}) {
    CompOptions options;
    options.input = dir.file("in.exr");
    options.output = dir.file("out.exr");
    options.threads = threads;
    options.stripRows = 16;  // several strips, the last one short
    CompReport report = runComp(options);
    EXPECT_EQ(report.recipeOrigin, dir.file("in.exr") + ": passforge/recipe");
    std::vector<std::string> names;
    std::vector<PixelType> types;
    std::vector<float> out = readLayer(dir.file("out.exr"), "beauty", &names, &types);
    EXPECT_EQ(names, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(types, std::vector<PixelType>(4, PixelType::Float));
    EXPECT_EQ(out, comp_test::layer(image, "beauty").pixels) << "threads " << threads;
  }
}

TEST(CompRun, OutputKeepsWindowsAndMetadataAndRecordsWhatWasDone) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(21, 13, PixelType::Float);
  writeExr(dir.file("in.exr"), image, {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  options.gains = {"specular=0"};
  runComp(options);
  auto out = ExrFile::open(dir.file("out.exr"));
  ASSERT_EQ(out->parts().size(), 1u);
  const PartInfo& part = out->parts()[0];
  EXPECT_EQ(part.dataWindow.minX, image.dataWindow.minX);
  EXPECT_EQ(part.dataWindow.minY, image.dataWindow.minY);
  EXPECT_EQ(part.dataWindow.width(), image.dataWindow.width());
  EXPECT_EQ(part.displayWindow.width(), image.displayWindow.width());
  EXPECT_EQ(part.displayWindow.height(), image.displayWindow.height());
  EXPECT_EQ(part.compression, "zip");
  const ImageMetadata& meta = part.metadata;
  EXPECT_EQ(meta.strings.at("software"), "passforge test");
  EXPECT_EQ(meta.ints.at("passforge/nonFinite"), 3);
  EXPECT_EQ(meta.matrices.at("worldToCamera"), image.metadata.matrices.at("worldToCamera"));
  EXPECT_EQ(meta.strings.count("passforge/recipe"), 0u);  // its layers are not in the output
  EXPECT_EQ(meta.strings.at("passforge/comp/recipe"),
            image.metadata.strings.at("passforge/recipe"));
  EXPECT_EQ(meta.strings.at("passforge/comp/input"), dir.file("in.exr"));
  EXPECT_EQ(meta.strings.at("passforge/comp/gains"), "specular=0");
}

TEST(CompRun, BuiltInDefaultWhenTheFileHasNoRecipe) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(16, 16, PixelType::Float);
  image.metadata.strings.erase("passforge/recipe");
  writeExr(dir.file("in.exr"), image, {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  CompReport report = runComp(options);
  EXPECT_EQ(report.recipeOrigin, "built-in default recipe");
  EXPECT_EQ(readLayer(dir.file("out.exr"), "beauty"), comp_test::layer(image, "beauty").pixels);
}

TEST(CompRun, CompOfACompOutputChangesNothing) {
  TempDir dir;
  writeExr(dir.file("in.exr"), comp_test::makePassforgeImage(12, 9, PixelType::Float), {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("once.exr");
  options.gains = {"diffuse=-1"};
  runComp(options);
  options.input = dir.file("once.exr");  // beauty only, no lighting passes, no recipe
  options.output = dir.file("twice.exr");
  options.gains.clear();
  CompReport report = runComp(options);
  EXPECT_EQ(report.recipeOrigin, "built-in default recipe");
  EXPECT_EQ(readLayer(dir.file("twice.exr"), "beauty"), readLayer(dir.file("once.exr"), "beauty"));
}

TEST(CompRun, MultiPartInputReproducesBeauty) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(19, 11, PixelType::Float);
  ExrWriteOptions multipart;
  multipart.multipart = true;
  writeExr(dir.file("in.exr"), image, multipart);
  ASSERT_GT(ExrFile::open(dir.file("in.exr"))->parts().size(), 1u);
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  runComp(options);
  EXPECT_EQ(readLayer(dir.file("out.exr"), "beauty"), comp_test::layer(image, "beauty").pixels);
}

TEST(CompRun, OneStopOnOnePassChangesExactlyThatTerm) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(23, 17, PixelType::Float);
  writeExr(dir.file("in.exr"), image, {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  options.gains = {"diffuse=1"};
  runComp(options);
  std::vector<float> out = readLayer(dir.file("out.exr"), "beauty");
  std::vector<float> expected = comp_test::beautySum(image, "diffuse", 2.f);
  EXPECT_EQ(out, expected);
  EXPECT_NE(out, comp_test::layer(image, "beauty").pixels);

  options.gains = {"diffuse=0", "specular=1,1,1"};
  runComp(options);
  EXPECT_EQ(readLayer(dir.file("out.exr"), "beauty"), comp_test::layer(image, "beauty").pixels);
}

TEST(CompRun, HalfPassesGiveAHalfOutputWithinHalfPrecision) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(15, 9, PixelType::Half);
  writeExr(dir.file("in.exr"), image, {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  runComp(options);
  std::vector<PixelType> types;
  std::vector<float> out = readLayer(dir.file("out.exr"), "beauty", nullptr, &types);
  EXPECT_EQ(types, std::vector<PixelType>(4, PixelType::Half));
  std::vector<float> stored = readLayer(dir.file("in.exr"), "beauty");
  ASSERT_EQ(out.size(), stored.size());
  for (size_t i = 0; i < out.size(); ++i)
    EXPECT_NEAR(out[i], stored[i], 4e-3f * std::max(1.f, std::fabs(stored[i]))) << i;
}

TEST(CompRun, BlenderStyleFileWithALayerMap) {
  TempDir dir;
  const std::string path = dir.file("blender.exr");
  const int w = 12, h = 10;
  comp_test::writeBlenderStyleExr(path, w, h);
  std::ofstream(dir.file("recipe.json")) << R"({
    "layers": {"diffuse": "ViewLayer.DiffDir", "glossy": "ViewLayer.GlossDir",
               "beauty": "ViewLayer.Combined"},
    "operations": [
      {"op": "plus", "inputs": ["diffuse", "glossy"], "out": "rgb"},
      {"op": "copy_alpha", "in": "rgb", "from": "beauty", "out": "comp"}]})";
  CompOptions options;
  options.input = path;
  options.output = dir.file("out.exr");
  options.recipeFile = dir.file("recipe.json");
  options.gains = {"glossy=1"};
  runComp(options);
  std::vector<float> out = readLayer(dir.file("out.exr"), "beauty");
  ASSERT_EQ(out.size(), size_t(w * h * 4));
  for (int p = 0; p < w * h; ++p)
    for (int c = 0; c < 4; ++c) {
      float expected =
          c == 3 ? comp_test::blenderValue(0, p, 3)
                 : comp_test::blenderValue(1, p, c) + 2.f * comp_test::blenderValue(2, p, c);
      EXPECT_EQ(out[p * 4 + c], expected) << p << "," << c;
    }

  // Without a recipe a foreign file cannot be composited; a missing layer lists the file's.
  options.recipeFile.clear();
  options.gains.clear();
  EXPECT_NE(inputErrorOf(options).find("has no passforge metadata"), std::string::npos);
  std::ofstream(dir.file("bad.json")) << R"({"operations": [
      {"op": "plus", "inputs": ["ViewLayer.DiffInd"], "out": "rgb"}]})";
  options.recipeFile = dir.file("bad.json");
  std::string e = inputErrorOf(options);
  EXPECT_NE(e.find("no layer or result named \"ViewLayer.DiffInd\""), std::string::npos) << e;
  EXPECT_NE(e.find("ViewLayer.DiffDir (R,G,B)"), std::string::npos) << e;
}

TEST(CompRun, OverAPlateFromAnotherFileWithAnotherDataWindow) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(8, 6, PixelType::Float);  // data at (2,1)
  writeExr(dir.file("in.exr"), image, {});
  RenderImage plate;
  plate.displayWindow = image.displayWindow;
  plate.dataWindow = image.displayWindow;  // the whole frame, origin (0,0)
  ImageLayer rgb{"beauty", {"R", "G", "B"}, PixelType::Float, PassClass::Beauty, {}};
  for (int y = 0; y < plate.dataWindow.height(); ++y)
    for (int x = 0; x < plate.dataWindow.width(); ++x)
      rgb.pixels.insert(rgb.pixels.end(), {float(x), float(y), 0.5f});
  plate.layers.push_back(rgb);
  writeExr(dir.file("plate.exr"), plate, {});
  std::ofstream(dir.file("over.json")) << R"({"operations": [
      {"op": "over", "in": "beauty", "plate": {"name": "beauty", "file": "plate.exr"},
       "out": "comp"}]})";
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("out.exr");
  options.recipeFile = dir.file("over.json");
  runComp(options);
  std::vector<float> out = readLayer(dir.file("out.exr"), "beauty");
  const std::vector<float>& fg = comp_test::layer(image, "beauty").pixels;
  for (int y = 0; y < image.dataWindow.height(); ++y)
    for (int x = 0; x < image.dataWindow.width(); ++x) {
      size_t p = size_t(y * image.dataWindow.width() + x) * 4;
      float transmit = 1.f - fg[p + 3];
      float plateRgb[3] = {float(x + image.dataWindow.minX), float(y + image.dataWindow.minY),
                           0.5f};
      for (int c = 0; c < 3; ++c) EXPECT_EQ(out[p + c], fg[p + c] + plateRgb[c] * transmit);
      EXPECT_EQ(out[p + 3], fg[p + 3] + transmit);
    }
}

TEST(CompRun, DisplayOutputThroughTheView) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(20, 12, PixelType::Float);
  writeExr(dir.file("in.exr"), image, {});
  for (const char* name : {"out.png", "out.jpg", "out.tif"}) {
    CompOptions options;
    options.input = dir.file("in.exr");
    options.output = dir.file(name);
    runComp(options);
    auto in = OIIO::ImageInput::open(dir.file(name));
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->spec().width, image.dataWindow.width());
    EXPECT_EQ(in->spec().height, image.dataWindow.height());
    EXPECT_EQ(in->spec().nchannels, 3);
    EXPECT_EQ(in->spec().format.size(), std::string(name) == "out.tif" ? 2u : 1u) << name;
    std::vector<float> pixels(size_t(image.dataWindow.width() * image.dataWindow.height() * 3));
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeFloat, pixels.data()));
    float sum = 0.f;
    for (float v : pixels) sum += v;
    EXPECT_GT(sum, 0.f);  // not a black image
  }
  CompOptions sixteen;
  sixteen.input = dir.file("in.exr");
  sixteen.output = dir.file("deep.png");
  sixteen.bits = 16;
  runComp(sixteen);
  EXPECT_EQ(OIIO::ImageInput::open(dir.file("deep.png"))->spec().format.size(), 2u);
}

TEST(CompBadInput, EachIsAClearInputErrorAndWritesNothing) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(32, 40, PixelType::Float);
  writeExr(dir.file("good.exr"), image, {});
  std::ofstream(dir.file("text.exr")) << "this is not an EXR file\n";
  {
    std::ifstream good(dir.file("good.exr"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(good)), std::istreambuf_iterator<char>());
    std::ofstream(dir.file("truncated.exr"), std::ios::binary)
        << bytes.substr(0, bytes.size() * 2 / 3);
  }
  std::ofstream(dir.file("unknown_layer.json"))
      << R"({"operations": [{"op": "plus", "inputs": ["diffuse", "sss"], "out": "x"}]})";
  std::ofstream(dir.file("unknown_op.json"))
      << R"({"operations": [{"op": "screen", "a": "diffuse", "b": "specular", "out": "x"}]})";
  std::ofstream(dir.file("mismatch.json"))
      << R"({"operations": [{"op": "multiply", "inputs": ["diffuse", "occlusion"], "out": "x"}]})";
  std::ofstream(dir.file("syntax.json")) << R"({"operations": [)";

  struct Case {
    std::string input, recipe, output;
    std::vector<std::string> gains;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"missing.exr", "", "out.exr", {}, "no such file"},
      {"text.exr", "", "out.exr", {}, "text.exr"},
      {"truncated.exr", "", "out.exr", {}, "truncated.exr"},
      {"good.exr",
       "unknown_layer.json",
       "out.exr",
       {},
       "/operations/0/inputs/1: no layer or result named \"sss\""},
      {"good.exr", "unknown_op.json", "out.exr", {}, "unknown operation \"screen\""},
      {"good.exr", "mismatch.json", "out.exr", {}, "channel-count mismatch"},
      {"good.exr", "syntax.json", "out.exr", {}, "invalid JSON"},
      {"good.exr", "missing.json", "out.exr", {}, "cannot read the recipe file"},
      {"good.exr", "", "out.bmp", {}, "unsupported output extension"},
      {"good.exr", "", "out.exr", {"diffuse"}, "expected PASS=STOPS"},
      {"good.exr", "", "out.exr", {"sss=1"}, "reads no layer named \"sss\""},
      {"good.exr", "", "out.exr", {"diffuse=1,2"}, "2 values"},
  };
  for (const Case& c : cases) {
    CompOptions options;
    options.input = dir.file(c.input);
    options.recipeFile = c.recipe.empty() ? "" : dir.file(c.recipe);
    options.output = dir.file(c.output);
    options.gains = c.gains;
    options.stripRows = 8;
    std::string e = inputErrorOf(options);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.input << " " << c.recipe << ": " << e;
    expectNothingWritten(dir, c.output);
  }
}

TEST(CompBadInput, AFailedWriteLeavesNothing) {
  TempDir dir;
  writeExr(dir.file("in.exr"), comp_test::makePassforgeImage(8, 8, PixelType::Float), {});
  CompOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("no_such_dir/out.exr");
  EXPECT_THROW(runComp(options), RuntimeError);
  EXPECT_FALSE(fs::exists(dir.file("no_such_dir")));
}

}  // namespace
}  // namespace pf
