// runDiff / runDiffCommand on EXR files written by pf::writeExr and by OIIO.
#include "diff/diff_engine.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/math.h"
#include "diff/diff_command_run.h"
#include "diff/diff_test_support.h"
#include "diff/thumbnail.h"
#include "io/exr_reader.h"
#include "io/id_palette.h"

namespace pf {
namespace {

using difftest::at;
using difftest::makeRender;
using difftest::TempDir;
using difftest::write;

const LayerResult* layer(const DiffResult& r, const std::string& name) {
  for (const LayerResult& l : r.layers)
    if (l.name == name) return &l;
  return nullptr;
}

DiffOutputs diff(const std::string& a, const std::string& b,
                 const DiffThresholds& t = defaultDiffThresholds(), bool images = false) {
  DiffOptions o;
  o.referencePath = a;
  o.newPath = b;
  o.thumbnails = images;
  o.differenceImage = images;
  o.stripRows = 5;  // several strips, one partial, even on small test images
  return runDiff(o, t);
}

struct CommandRun {
  int code;
  std::string out, err;
};

CommandRun command(DiffCommandOptions o) {
  std::ostringstream out, err;
  int code = runDiffCommand(o, out, err);
  return {code, out.str(), err.str()};
}

DiffCommandOptions options(const std::string& a, const std::string& b) {
  DiffCommandOptions o;
  o.reference = a;
  o.actual = b;
  return o;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class DiffEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    image = makeRender(32, 24, 4, 3, 48, 40);
    write(dir.file("ref.exr"), image);
  }
  std::string ref() const { return dir.file("ref.exr"); }
  std::string writeNew(const RenderImage& img, bool multipart = false) {
    write(dir.file("new.exr"), img, multipart);
    return dir.file("new.exr");
  }
  TempDir dir;
  RenderImage image;
};

TEST_F(DiffEngine, IdenticalFilesPass) {
  const DiffResult r = diff(ref(), writeNew(image)).result;
  ASSERT_TRUE(r.readable) << r.error;
  EXPECT_EQ(diffExitCode(r, true), kDiffPass);
  ASSERT_EQ(r.layers.size(), 9u);
  for (const LayerResult& l : r.layers) {
    EXPECT_EQ(l.status, DiffStatus::Pass) << l.name;
    EXPECT_TRUE(l.identical) << l.name;
    EXPECT_EQ(l.pixels, 32u * 24u) << l.name;
  }
  EXPECT_TRUE(r.metadata.empty());
  ASSERT_EQ(r.recombination.size(), 2u);
  for (const RecombinationResult& rc : r.recombination) {
    EXPECT_TRUE(rc.checked) << rc.note;
    EXPECT_EQ(rc.lightingLayers, (std::vector<std::string>{"diffuse", "specular"}));
    EXPECT_EQ(rc.residual.status, DiffStatus::Pass);
    EXPECT_EQ(rc.residual.worst.x, -1);  // the sum is exact
  }
  EXPECT_EQ(r.reference.dataWindow.minX, 4);
  EXPECT_EQ(r.reference.displayWindow.width(), 48);
}

TEST_F(DiffEngine, OnePixelChangeFailsNamingLayerPixelAndValue) {
  RenderImage changed = image;
  const float before = at(changed, "depth", 20, 9, 0);
  at(changed, "depth", 20, 9, 0) = 7.25f;
  CommandRun run = command(options(ref(), writeNew(changed)));
  EXPECT_EQ(run.code, kDiffFail);
  const std::string expected = fmt::format(
      "FAIL depth: 1 pixel (0.1302%) over the fail level (abs 1e-05 and relative 0.0001); max "
      "error {:.7g} at (20, 9) channel Z: reference {:.7g}, new 7.25",
      std::abs(7.25f - before), before);
  EXPECT_NE(run.out.find(expected), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("result: fail (exit 2)"), std::string::npos) << run.out;

  const DiffResult r = diff(ref(), dir.file("new.exr")).result;
  for (const LayerResult& l : r.layers)
    EXPECT_EQ(l.status, l.name == "depth" ? DiffStatus::Fail : DiffStatus::Pass) << l.name;
  const LayerResult* depth = layer(r, "depth");
  EXPECT_EQ(depth->failPixels, 1u);
  EXPECT_EQ(depth->worst.x, 20);  // display-window coordinates
  EXPECT_EQ(depth->worst.y, 9);
  EXPECT_EQ(depth->worst.actual, std::vector<float>{7.25f});
  EXPECT_EQ(depth->worst.reference, std::vector<float>{before});
}

TEST_F(DiffEngine, LightingChangeAlsoBreaksTheNewFilesRecombination) {
  RenderImage changed = image;
  at(changed, "diffuse", 10, 5, 2) += 0.5f;  // beauty left as it was
  const DiffResult r = diff(ref(), writeNew(changed)).result;
  EXPECT_EQ(layer(r, "diffuse")->status, DiffStatus::Fail);
  EXPECT_EQ(layer(r, "beauty")->status, DiffStatus::Pass);
  ASSERT_EQ(r.recombination.size(), 2u);
  EXPECT_EQ(r.recombination[0].residual.status, DiffStatus::Pass);  // reference
  const LayerResult& residual = r.recombination[1].residual;
  EXPECT_EQ(residual.status, DiffStatus::Fail);
  EXPECT_EQ(residual.worst.x, 10);
  EXPECT_EQ(residual.worst.y, 5);
  EXPECT_EQ(residual.worst.channel, "B");
  EXPECT_NEAR(residual.worst.error, 0.5, 1e-6);
  ASSERT_FALSE(residual.reasons.empty());
  EXPECT_NE(residual.reasons[0].find("at (10, 5) channel B: beauty "), std::string::npos)
      << residual.reasons[0];

  // The check can be thresholded away.
  DiffThresholds loose = defaultDiffThresholds();
  loose.recombination.fail.abs = 1.0;
  EXPECT_EQ(diff(ref(), dir.file("new.exr"), loose).result.recombination[1].residual.status,
            DiffStatus::Warn);
  loose.recombination.enabled = false;
  EXPECT_TRUE(diff(ref(), dir.file("new.exr"), loose).result.recombination.empty());
}

TEST_F(DiffEngine, InjectedNanFails) {
  RenderImage changed = image;
  at(changed, "N", 6, 20, 1) = std::numeric_limits<float>::quiet_NaN();
  const DiffResult r = diff(ref(), writeNew(changed)).result;
  EXPECT_EQ(diffExitCode(r, false), kDiffFail);
  const LayerResult* n = layer(r, "N");
  EXPECT_EQ(n->status, DiffStatus::Fail);
  EXPECT_EQ(n->channels[1].nanNew, 1u);
  EXPECT_EQ(n->channels[1].nanRef, 0u);
  EXPECT_EQ(n->channels[1].nonFiniteMismatches, 1u);
  EXPECT_EQ(n->worst.x, 6);
  EXPECT_EQ(n->worst.y, 20);
  ASSERT_FALSE(n->reasons.empty());
  EXPECT_NE(n->reasons[0].find("NaN mismatch in channel Y"), std::string::npos) << n->reasons[0];

  // The same NaN in both files is a match, and counted in each.
  write(dir.file("ref-nan.exr"), changed);
  const DiffResult both = diff(dir.file("ref-nan.exr"), dir.file("new.exr")).result;
  EXPECT_EQ(diffExitCode(both, true), kDiffPass);
  EXPECT_EQ(layer(both, "N")->channels[1].nanRef, 1u);
  EXPECT_EQ(layer(both, "N")->channels[1].nanNew, 1u);
}

TEST_F(DiffEngine, MultiPartFileMatchesSinglePart) {
  const DiffResult r = diff(ref(), writeNew(image, /*multipart=*/true)).result;
  EXPECT_EQ(diffExitCode(r, true), kDiffPass) << r.layout.sizeMessage;
  for (const LayerResult& l : r.layers) EXPECT_TRUE(l.identical) << l.name;
  EXPECT_EQ(r.actual.parts, 9);
  // The part layout is listed as a metadata difference, not failed on.
  bool listed = false;
  for (const MetadataDifference& d : r.metadata) listed |= d.key == "parts" && !d.failing;
  EXPECT_TRUE(listed);
}

// Rewrites every part of `from` into `to` in reverse order, through OIIO directly.
void writeReversedParts(const std::string& from, const std::string& to) {
  auto in = OIIO::ImageInput::open(from);
  ASSERT_TRUE(in) << OIIO::geterror();
  std::vector<OIIO::ImageSpec> specs;
  std::vector<std::vector<float>> pixels;
  for (int s = 0; in->seek_subimage(s, 0); ++s) {
    specs.push_back(in->spec());
    pixels.emplace_back(in->spec().image_pixels() * size_t(in->spec().nchannels));
    ASSERT_TRUE(
        in->read_image(s, 0, 0, in->spec().nchannels, OIIO::TypeFloat, pixels.back().data()));
  }
  std::reverse(specs.begin(), specs.end());
  std::reverse(pixels.begin(), pixels.end());
  // OpenEXR refuses a later part's chromaticities when the first part has none (a shared
  // attribute of multi-part files), and the data part that now comes first has none.
  for (OIIO::ImageSpec& spec : specs) spec.erase_attribute("chromaticities");
  auto out = OIIO::ImageOutput::create(to);
  ASSERT_TRUE(out->open(to, int(specs.size()), specs.data()));
  for (size_t s = 0; s < specs.size(); ++s) {
    if (s > 0) {
      ASSERT_TRUE(out->open(to, specs[s], OIIO::ImageOutput::AppendSubimage));
    }
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels[s].data()));
  }
  ASSERT_TRUE(out->close());
}

TEST_F(DiffEngine, ReorderedMultiPartFileStillMatches) {
  write(dir.file("multi.exr"), image, true);
  writeReversedParts(dir.file("multi.exr"), dir.file("reversed.exr"));
  auto reversed = ExrFile::open(dir.file("reversed.exr"));
  ASSERT_EQ(reversed->parts().front().name, "instance_id");  // really reordered

  const DiffResult r = diff(ref(), dir.file("reversed.exr")).result;
  EXPECT_TRUE(r.layout.missingLayers.empty());
  EXPECT_TRUE(r.layout.addedLayers.empty());
  EXPECT_EQ(diffExitCode(r, true), kDiffPass);
  ASSERT_EQ(r.layers.size(), 9u);
  for (const LayerResult& l : r.layers) EXPECT_TRUE(l.identical) << l.name;
  EXPECT_NE(layer(r, "beauty"), nullptr);

  // And a change inside the reordered file is still found in the right layer.
  RenderImage changed = image;
  at(changed, "uv", 30, 20, 1) = 0.f;
  write(dir.file("multi2.exr"), changed, true);
  writeReversedParts(dir.file("multi2.exr"), dir.file("reversed2.exr"));
  const DiffResult r2 = diff(ref(), dir.file("reversed2.exr")).result;
  EXPECT_EQ(layer(r2, "uv")->status, DiffStatus::Fail);
  EXPECT_EQ(layer(r2, "uv")->worst.channel, "V");
  EXPECT_EQ(layer(r2, "uv")->worst.x, 30);
}

TEST_F(DiffEngine, MissingLayerGivesExit3) {
  RenderImage fewer = image;
  fewer.layers.erase(fewer.layers.begin() + 4);  // depth
  CommandRun run = command(options(ref(), writeNew(fewer)));
  EXPECT_EQ(run.code, kDiffLayoutMismatch);
  EXPECT_NE(run.out.find("missing in new: depth"), std::string::npos) << run.out;
  const DiffResult r = diff(ref(), dir.file("new.exr")).result;
  EXPECT_EQ(r.layout.missingLayers, std::vector<std::string>{"depth"});
  EXPECT_EQ(r.layers.size(), 8u);  // the others are still compared
}

TEST_F(DiffEngine, AddedLayerIsALayoutMismatchUnlessAllowed) {
  RenderImage more = image;
  more.layers.push_back(
      difftest::makeLayer("emission", {"R", "G", "B"}, PassClass::Lighting, 32 * 24));
  writeNew(more);
  DiffThresholds t = defaultDiffThresholds();
  EXPECT_EQ(diffExitCode(diff(ref(), dir.file("new.exr"), t).result, false), kDiffLayoutMismatch);
  t.allowAddedLayers = true;
  const DiffResult r = diff(ref(), dir.file("new.exr"), t).result;
  EXPECT_EQ(r.layout.addedLayers, std::vector<std::string>{"emission"});
  EXPECT_EQ(diffExitCode(r, false), kDiffPass);
}

TEST_F(DiffEngine, ChannelMismatchAndSizeMismatchGiveExit3) {
  RenderImage other = image;
  other.layers[7].channels = {"U", "W"};
  const DiffResult r = diff(ref(), writeNew(other)).result;
  ASSERT_EQ(r.layout.channelMismatches.size(), 1u);
  EXPECT_EQ(r.layout.channelMismatches[0].layer, "uv");
  EXPECT_EQ(r.layout.channelMismatches[0].actual, (std::vector<std::string>{"U", "W"}));
  EXPECT_EQ(diffExitCode(r, false), kDiffLayoutMismatch);

  const DiffResult s = diff(ref(), writeNew(makeRender(30, 24, 4, 3, 48, 40))).result;
  EXPECT_FALSE(s.layout.sizeMatch);
  EXPECT_NE(s.layout.sizeMessage.find("data window 30x24"), std::string::npos)
      << s.layout.sizeMessage;
  EXPECT_TRUE(s.layers.empty());
  EXPECT_EQ(diffExitCode(s, false), kDiffLayoutMismatch);
}

// A reference from before the Blender-readable names (a lone `id` channel) matches a
// render that writes the id as `X`, value for value, both ways round.
TEST_F(DiffEngine, OldIdChannelMatchesTheNewXChannel) {
  RenderImage renamed = image;
  ImageLayer* ids = difftest::findLayer(renamed, "instance_id");
  ASSERT_NE(ids, nullptr);
  ASSERT_EQ(ids->channels, std::vector<std::string>{"id"});
  ids->channels = {"X"};
  const DiffResult r = diff(ref(), writeNew(renamed)).result;
  EXPECT_TRUE(r.layout.channelMismatches.empty());
  EXPECT_EQ(diffExitCode(r, true), kDiffPass);
  write(dir.file("x-ref.exr"), renamed);
  EXPECT_EQ(diffExitCode(diff(dir.file("x-ref.exr"), ref()).result, true), kDiffPass);

  at(renamed, "instance_id", 10, 8, 0) = 42.f;  // still compared, not just matched
  const DiffResult changed = diff(ref(), writeNew(renamed)).result;
  EXPECT_EQ(diffExitCode(changed, true), kDiffFail);
}

TEST_F(DiffEngine, ThresholdsPerClass) {
  // Lighting: noise below the fail level passes, but warns (exit 1 only with --warn).
  RenderImage noisy = image;
  for (int y = 3; y < 27; ++y)
    for (int x = 4; x < 36; ++x) at(noisy, "specular", x, y, 0) += 0.004f;
  difftest::recomputeBeauty(noisy);
  DiffResult r = diff(ref(), writeNew(noisy)).result;
  EXPECT_EQ(layer(r, "specular")->status, DiffStatus::Warn);
  EXPECT_EQ(layer(r, "beauty")->status, DiffStatus::Warn);
  EXPECT_EQ(diffExitCode(r, false), kDiffPass);
  EXPECT_EQ(diffExitCode(r, true), kDiffWarn);

  // Lighting: one pixel far off is more than 0.1% of 768 pixels.
  RenderImage firefly = image;
  at(firefly, "specular", 8, 8, 1) += 0.5f;
  difftest::recomputeBeauty(firefly);
  EXPECT_EQ(layer(diff(ref(), writeNew(firefly)).result, "specular")->status, DiffStatus::Fail);
  // ... unless the config allows 1% of the pixels for lighting.
  DiffThresholds allow = defaultDiffThresholds();
  allow.classes[PassClass::Lighting].fail.percent = 1.0;
  EXPECT_EQ(layer(diff(ref(), dir.file("new.exr"), allow).result, "specular")->status,
            DiffStatus::Warn);

  // Depth is relative: 5e-5 relative passes (warns), 5e-4 fails.
  RenderImage depth = image;
  float& z = at(depth, "depth", 12, 12, 0);
  const float z0 = z;
  z = z0 * (1.f + 5e-5f);
  EXPECT_EQ(layer(diff(ref(), writeNew(depth)).result, "depth")->status, DiffStatus::Warn);
  z = z0 * (1.f + 5e-4f);
  EXPECT_EQ(layer(diff(ref(), writeNew(depth)).result, "depth")->status, DiffStatus::Fail);

  // Normals are angular: 0.2 degrees warns, 1 degree fails.
  for (float degrees : {0.2f, 1.f}) {
    RenderImage n = image;
    const float a = degrees * 3.14159265f / 180.f;
    const Vec3 v(at(n, "N", 15, 10, 0), at(n, "N", 15, 10, 1), at(n, "N", 15, 10, 2));
    const Vec3 t = normalize(cross(v, Vec3(1, 0, 0)));  // perpendicular to v
    const Vec3 rotated = v * std::cos(a) + t * std::sin(a);
    for (int c = 0; c < 3; ++c) at(n, "N", 15, 10, size_t(c)) = rotated[c];
    const auto outputs = diff(ref(), writeNew(n));  // `l` points into it: keep it alive
    const LayerResult* l = layer(outputs.result, "N");
    EXPECT_EQ(l->status, degrees < 0.5f ? DiffStatus::Warn : DiffStatus::Fail) << degrees;
    EXPECT_NEAR(l->maxAngle, degrees, 0.01) << degrees;
  }

  // Ids are exact: any change fails, whatever the data class allows.
  RenderImage ids = image;
  at(ids, "instance_id", 5, 5, 0) += 1.f;
  DiffThresholds lenient = defaultDiffThresholds();
  lenient.classes[PassClass::Data].fail = {10, 0, 100, kUnlimited};
  EXPECT_EQ(layer(diff(ref(), writeNew(ids), lenient).result, "instance_id")->status,
            DiffStatus::Fail);

  // A skipped layer is not compared and does not fail.
  DiffThresholds skip = defaultDiffThresholds();
  skip.layers.push_back({"instance_id", LayerOverride{{}, {}, {}, true}});
  const DiffResult skipped = diff(ref(), dir.file("new.exr"), skip).result;
  EXPECT_EQ(layer(skipped, "instance_id")->status, DiffStatus::Skipped);
  EXPECT_EQ(diffExitCode(skipped, true), kDiffPass);
}

TEST_F(DiffEngine, ConfigFileDrivesTheCommand) {
  RenderImage firefly = image;
  at(firefly, "specular", 8, 8, 1) += 0.5f;
  difftest::recomputeBeauty(firefly);
  writeNew(firefly);
  DiffCommandOptions o = options(ref(), dir.file("new.exr"));
  EXPECT_EQ(command(o).code, kDiffFail);
  {
    std::ofstream cfg(dir.file("t.json"));
    cfg << R"({"classes": {"lighting": {"failPercent": 1}, "beauty": {"failPercent": 1}}})";
  }
  o.configPath = dir.file("t.json");
  EXPECT_EQ(command(o).code, kDiffPass);
  o.warnIsError = true;
  EXPECT_EQ(command(o).code, kDiffWarn);
}

TEST_F(DiffEngine, MetadataDifferencesAreListedNotFailed) {
  RenderImage other = image;
  other.metadata.strings["software"] = "passforge 9.9";
  other.metadata.ints["passforge/spp"] = 64;
  const DiffResult r = diff(ref(), writeNew(other)).result;
  ASSERT_EQ(r.metadata.size(), 2u);
  EXPECT_EQ(r.metadata[0].key, "passforge/spp");
  EXPECT_EQ(r.metadata[0].reference, "16");
  EXPECT_EQ(r.metadata[0].actual, "64");
  EXPECT_EQ(r.metadata[1].key, "software");
  EXPECT_EQ(diffExitCode(r, true), kDiffPass);

  DiffThresholds t = defaultDiffThresholds();
  t.metadata.failOn = {"passforge/*"};
  t.metadata.ignore = {"software"};
  const DiffResult f = diff(ref(), dir.file("new.exr"), t).result;
  ASSERT_EQ(f.metadata.size(), 1u);
  EXPECT_TRUE(f.metadata[0].failing);
  EXPECT_EQ(diffExitCode(f, false), kDiffFail);
}

TEST_F(DiffEngine, UpdateCopiesTheNewRenderOverTheReference) {
  RenderImage changed = image;
  at(changed, "diffuse", 9, 9, 0) = 3.f;
  difftest::recomputeBeauty(changed);
  writeNew(changed);
  DiffCommandOptions o = options(ref(), dir.file("new.exr"));
  o.update = true;
  CommandRun run = command(o);
  EXPECT_EQ(run.code, kDiffPass);
  EXPECT_NE(run.out.find("updated reference"), std::string::npos) << run.out;
  EXPECT_EQ(readText(ref()), readText(dir.file("new.exr")));
  o.update = false;
  EXPECT_EQ(command(o).code, kDiffPass);

  // Nothing to do the second time.
  const auto stamp = std::filesystem::last_write_time(ref());
  o.update = true;
  run = command(o);
  EXPECT_NE(run.out.find("is up to date"), std::string::npos) << run.out;
  EXPECT_EQ(std::filesystem::last_write_time(ref()), stamp);

  // A missing reference is created.
  o.reference = dir.file("refs/new-scene.exr");
  EXPECT_EQ(command(o).code, kDiffPass);
  EXPECT_EQ(readText(o.reference), readText(dir.file("new.exr")));
  // No temporary files are left beside the references.
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "refs"))
    EXPECT_EQ(e.path().filename(), "new-scene.exr");
}

TEST_F(DiffEngine, TruncatedInputGivesExit4AndAClearMessage) {
  writeNew(image);
  const std::string truncated = dir.file("truncated.exr");
  {
    const std::string bytes = readText(dir.file("new.exr"));
    std::ofstream out(truncated, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size() * 2 / 3));
  }
  CommandRun run = command(options(ref(), truncated));
  EXPECT_EQ(run.code, kDiffUnreadable);
  EXPECT_NE(run.err.find("passforge diff: error: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(truncated), std::string::npos) << run.err;

  // Missing and non-EXR inputs too.
  EXPECT_EQ(command(options(ref(), dir.file("nope.exr"))).code, kDiffUnreadable);
  {
    std::ofstream text(dir.file("text.exr"));
    text << "not an image\n";
  }
  run = command(options(dir.file("text.exr"), ref()));
  EXPECT_EQ(run.code, kDiffUnreadable);
  EXPECT_NE(run.err.find(dir.file("text.exr")), std::string::npos) << run.err;
}

TEST_F(DiffEngine, JsonReportFollowsTheSchema) {
  RenderImage changed = image;
  at(changed, "P", 7, 8, 2) += 1.f;
  DiffCommandOptions o = options(ref(), writeNew(changed));
  o.jsonPath = dir.file("out/report.json");
  EXPECT_EQ(command(o).code, kDiffFail);
  const nlohmann::json j = nlohmann::json::parse(readText(o.jsonPath));
  EXPECT_EQ(j["schema"], "passforge-diff/1");
  EXPECT_EQ(j["status"], "fail");
  EXPECT_EQ(j["exitCode"], 2);
  EXPECT_EQ(j["layout"]["match"], true);
  EXPECT_EQ(j["reference"]["dataWindow"]["x"], 4);
  ASSERT_EQ(j["layers"].size(), 9u);
  const nlohmann::json* p = nullptr;
  for (const auto& l : j["layers"])
    if (l["name"] == "P") p = &l;
  ASSERT_NE(p, nullptr);
  EXPECT_EQ((*p)["status"], "fail");
  EXPECT_EQ((*p)["class"], "data");
  EXPECT_EQ((*p)["mode"], "tolerance");
  EXPECT_EQ((*p)["failPixels"], 1);
  EXPECT_EQ((*p)["worst"]["x"], 7);
  EXPECT_EQ((*p)["worst"]["y"], 8);
  EXPECT_EQ((*p)["worst"]["channel"], "Z");
  EXPECT_EQ((*p)["threshold"]["fail"]["hard"], "Inf");
  const auto& z = (*p)["channels"][2];
  EXPECT_EQ(z["name"], "Z");
  EXPECT_EQ(z["maxAt"]["x"], 7);
  EXPECT_NEAR(z["maxAbs"].get<double>(), 1.0, 1e-5);
  EXPECT_EQ((*p)["channels"][0]["psnr"], "Inf");  // identical channel
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["identical"], 8);
  EXPECT_EQ(j["recombination"][0]["status"], "pass");

  // Written for unreadable inputs too.
  o.actual = dir.file("missing.exr");
  EXPECT_EQ(command(o).code, kDiffUnreadable);
  const nlohmann::json u = nlohmann::json::parse(readText(o.jsonPath));
  EXPECT_EQ(u["status"], "unreadable");
  EXPECT_NE(u["error"].get<std::string>().find("missing.exr"), std::string::npos);
}

TEST_F(DiffEngine, HtmlReportAndDifferenceImage) {
  RenderImage changed = image;
  at(changed, "diffuse", 11, 13, 0) += 0.25f;
  difftest::recomputeBeauty(changed);
  DiffCommandOptions o = options(ref(), writeNew(changed));
  o.htmlDir = dir.file("html");
  o.diffExrPath = dir.file("diff.exr");
  o.thumbnailSize = 16;
  EXPECT_EQ(command(o).code, kDiffFail);

  const std::string html = readText(dir.file("html/index.html"));
  EXPECT_NE(html.find("<b>diffuse</b>"), std::string::npos);
  EXPECT_NE(html.find("<b>instance_id</b>"), std::string::npos);
  EXPECT_NE(html.find("(11, 13) channel R"), std::string::npos);
  EXPECT_NE(html.find("status fail"), std::string::npos);
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "html" / "thumbs")) {
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
    ++pngs;
  }
  EXPECT_EQ(pngs, 9 * 3);

  // The heat map of diffuse is black except where the pixel changed.
  auto heat = OIIO::ImageInput::open(dir.file("html/thumbs/01-diffuse-diff.png"));
  ASSERT_TRUE(heat);
  const OIIO::ImageSpec spec = heat->spec();
  EXPECT_EQ(spec.width, 16);  // 32x24 in boxes of 2
  EXPECT_EQ(spec.height, 12);
  std::vector<uint8_t> px(size_t(spec.width * spec.height * spec.nchannels));
  ASSERT_TRUE(heat->read_image(0, 0, 0, spec.nchannels, OIIO::TypeUInt8, px.data()));
  int lit = 0;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const uint8_t* p = &px[size_t((y * spec.width + x) * spec.nchannels)];
      if (p[0] || p[1] || p[2]) {
        ++lit;
        EXPECT_EQ(x, (11 - 4) / 2);
        EXPECT_EQ(y, (13 - 3) / 2);
        EXPECT_EQ(p[0], 255);  // over the fail level: red to yellow
      }
    }
  EXPECT_EQ(lit, 1);

  auto d = ExrFile::open(dir.file("diff.exr"));
  const LayerInfo* diffuse = d->findLayer("diffuse");
  ASSERT_NE(diffuse, nullptr);
  std::vector<float> values;
  d->readChannels({&diffuse->channels[0]}, 0, 24, values);
  const size_t changedIndex = size_t(13 - 3) * 32 + size_t(11 - 4);
  EXPECT_NEAR(values[changedIndex], 0.25f, 1e-6);
  EXPECT_EQ(values[changedIndex + 1], 0.f);
  EXPECT_EQ(d->parts()[0].dataWindow.minX, 4);
}

class NoConversion final : public ColorConversion {
 public:
  void apply(float*, size_t) const override {}
  bool isNoOp() const override { return true; }
};

// Id thumbnails use the shared palette (io/id_palette.h), as the contact sheet does.
TEST(DiffThumbnail, IdLayersUseTheIdPalette) {
  const ThumbnailGeometry g = thumbnailGeometry(2, 1, 16);
  LayerThumbnail t = makeLayerThumbnail("instance_id", PassClass::Data, {"id"}, g);
  ASSERT_EQ(t.style, ThumbnailStyle::Id);
  t.reference = {1.f, 1.f, 1.f, 1.f, 0.f, 0.f, 0.f, 1.f};  // id 1, then no id
  const DisplayImage image = renderThumbnail(t, g, true, NoConversion());
  const std::array<float, 3> one = idColor(1.f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(image.values[size_t(k)], std::lround(one[k] * 255.f)) << k;
    EXPECT_EQ(image.values[size_t(image.channels + k)], 0) << k;
  }
  EXPECT_EQ(image.values[0], 87);  // idColor(1) red, the same 87/255 as on the contact sheet
}

TEST(DiffThumbnail, StylesFollowTheLayerClassifier) {
  EXPECT_EQ(thumbnailStyle("beauty", PassClass::Beauty, {"R", "G", "B", "A"}),
            ThumbnailStyle::Display);
  EXPECT_EQ(thumbnailStyle("occlusion", PassClass::Utility, {"R", "G", "B", "A"}),
            ThumbnailStyle::Unit);
  EXPECT_EQ(thumbnailStyle("N", PassClass::Data, {"X", "Y", "Z"}), ThumbnailStyle::Normal);
  EXPECT_EQ(thumbnailStyle("uv", PassClass::Data, {"U", "V"}), ThumbnailStyle::Unit);
  EXPECT_EQ(thumbnailStyle("depth", PassClass::Data, {"Z"}), ThumbnailStyle::Range);
  EXPECT_EQ(thumbnailStyle("material_id", PassClass::Data, {"id"}), ThumbnailStyle::Id);
  EXPECT_EQ(thumbnailStyle("ViewLayer.IndexOB", PassClass::Data, {"X"}), ThumbnailStyle::Id);
}

TEST_F(DiffEngine, ResultsDoNotDependOnStripSize) {
  RenderImage changed = image;
  for (int i = 0; i < 40; ++i)
    at(changed, "occlusion", 4 + (i * 7) % 32, 3 + (i * 5) % 24, 0) += 0.01f * float(i);
  writeNew(changed);
  DiffOptions a;
  a.referencePath = ref();
  a.newPath = dir.file("new.exr");
  a.stripRows = 1;
  DiffOptions b = a;
  b.stripRows = 1000;
  const DiffOutputs oa = runDiff(a, defaultDiffThresholds());
  const DiffOutputs ob = runDiff(b, defaultDiffThresholds());
  const LayerResult* la = layer(oa.result, "occlusion");
  const LayerResult* lb = layer(ob.result, "occlusion");
  EXPECT_EQ(la->status, DiffStatus::Fail);
  EXPECT_EQ(la->failPixels, lb->failPixels);
  EXPECT_EQ(la->worst.x, lb->worst.x);
  EXPECT_EQ(la->channels[0].meanAbs, lb->channels[0].meanAbs);
  EXPECT_EQ(la->channels[0].rmse, lb->channels[0].rmse);
}

}  // namespace
}  // namespace pf
