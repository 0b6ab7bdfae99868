// Cross-check against OpenImageIO's idiff on single-layer RGB files: the same max error
// (value, pixel, channel), mean and RMS error, pixel counts over the fail and warn levels,
// and the same pass / warn / fail for equivalent thresholds.
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <regex>

#include "diff/diff_engine.h"
#include "diff/diff_test_support.h"

namespace pf {
namespace {

using difftest::hash01;

constexpr int kWidth = 64, kHeight = 48;

void writeRgb(const std::string& path, const std::vector<float>& rgb) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(kWidth, kHeight, 3, OIIO::TypeFloat);
  spec.attribute("compression", "zip");
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, rgb.data()));
  ASSERT_TRUE(out->close());
}

struct IdiffResult {
  int exitCode = -1;
  double maxError = 0, meanError = 0, rmsError = 0;
  int maxX = -1, maxY = -1;
  std::string maxChannel;
  long warnPixels = -1, failPixels = -1;
  std::string output;
};

IdiffResult runIdiff(const std::string& args) {
  IdiffResult r;
  FILE* pipe = popen((std::string(PASSFORGE_IDIFF) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::smatch m;
  if (std::regex_search(r.output, m, std::regex(R"(Mean error = (\S+))")))
    r.meanError = std::stod(m[1]);
  if (std::regex_search(r.output, m, std::regex(R"(RMS error = (\S+))")))
    r.rmsError = std::stod(m[1]);
  if (std::regex_search(r.output, m,
                        std::regex(R"(Max error  = (\S+)(?: @ \((\d+), (\d+), (\w+)\))?)"))) {
    r.maxError = std::stod(m[1]);
    if (m[2].matched) {
      r.maxX = std::stoi(m[2]);
      r.maxY = std::stoi(m[3]);
      r.maxChannel = m[4];
    }
  }
  // The warn count is printed first, then the fail count.
  std::vector<long> counts;
  const std::regex over(R"((\d+) pixels \([^)]*\) over )");
  for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), over);
       it != std::sregex_iterator(); ++it)
    counts.push_back(std::stol((*it)[1]));
  if (counts.size() >= 2) {
    r.warnPixels = counts[0];
    r.failPixels = counts[1];
  } else if (r.output.find("Max error") == std::string::npos) {
    r.warnPixels = r.failPixels = 0;  // identical images: idiff prints no statistics
  }
  return r;
}

struct Levels {
  double fail, failRelative, failPercent, hardFail;
  double warn, warnRelative, warnPercent;
};

struct Images {
  const char* name;
  float scale;  // value range of the reference
  float noise;  // amplitude of the noise added everywhere
  float outlierFraction, outlierSize;
};

std::vector<float> reference(const Images& c) {
  std::vector<float> v(size_t(kWidth) * kHeight * 3);
  for (size_t i = 0; i < v.size(); ++i)
    v[i] = c.scale * hash01(11, uint32_t(i / 3), uint32_t(i % 3));
  return v;
}

std::vector<float> perturbed(const Images& c, std::vector<float> v) {
  for (size_t i = 0; i < v.size(); ++i) {
    const uint32_t p = uint32_t(i / 3), ch = uint32_t(i % 3);
    v[i] += c.noise * (hash01(12, p, ch) - 0.5f);
    if (hash01(13, p, 0) < c.outlierFraction && ch == p % 3)
      v[i] += c.outlierSize * (0.5f + hash01(14, p, ch));
  }
  return v;
}

TEST(IdiffCrossCheck, SameMaxErrorAndVerdictAsIdiff) {
  difftest::TempDir dir;
  const Images images[] = {
      {"identical", 1.f, 0.f, 0.f, 0.f},
      {"noise", 1.f, 0.008f, 0.f, 0.f},
      {"outliers", 1.f, 0.002f, 0.03f, 0.2f},
      {"hdr", 20.f, 0.05f, 0.01f, 2.f},
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Levels levels[] = {
      {1e-6, 0, 0, inf, 1e-6, 0, 0},  // idiff's defaults
      {0.005, 0, 0, inf, 0.001, 0, 0},
      {0.01, 0, 5, inf, 0.001, 0, 50},
      {0.01, 0, 5, inf, 0.001, 0, 1},  // fails allowed, too many warnings
      {0.01, 0, 1, inf, 0.001, 0, 100},
      {0.01, 0.05, 0, inf, 0.001, 0.01, 0},  // relative criterion
      {0.01, 0, 100, 0.25, 0.001, 0, 100},   // hard fail
      {0.5, 0, 0, inf, 0.001, 0, 10},        // warn percentage
  };
  int compared = 0;
  int verdicts[3] = {0, 0, 0};  // idiff pass, warn, fail: every verdict is exercised
  for (const Images& c : images) {
    const std::vector<float> ref = reference(c);
    const std::string refPath = dir.file(std::string(c.name) + "-ref.exr");
    const std::string newPath = dir.file(std::string(c.name) + "-new.exr");
    writeRgb(refPath, ref);
    writeRgb(newPath, perturbed(c, ref));
    for (const Levels& l : levels) {
      SCOPED_TRACE(fmt::format("{}: fail {} rel {} pct {} hard {} warn {} rel {} pct {}", c.name,
                               l.fail, l.failRelative, l.failPercent, l.hardFail, l.warn,
                               l.warnRelative, l.warnPercent));
      std::string args = fmt::format(
          "-fail {} -failrelative {} -failpercent {} -warn {} -warnrelative {} -warnpercent {}",
          l.fail, l.failRelative, l.failPercent, l.warn, l.warnRelative, l.warnPercent);
      if (std::isfinite(l.hardFail)) args += fmt::format(" -hardfail {}", l.hardFail);
      const IdiffResult idiff = runIdiff("-v " + args + " " + refPath + " " + newPath);
      ASSERT_GE(idiff.exitCode, 0) << idiff.output;

      DiffThresholds t = defaultDiffThresholds();
      t.recombination.enabled = false;
      t.classes[PassClass::Beauty] = {CompareMode::Tolerance,
                                      {l.fail, l.failRelative, l.failPercent, l.hardFail},
                                      {l.warn, l.warnRelative, l.warnPercent, kUnlimited},
                                      false};
      DiffOptions o;
      o.referencePath = refPath;
      o.newPath = newPath;
      const DiffResult r = runDiff(o, t).result;
      ASSERT_EQ(r.layers.size(), 1u);
      const LayerResult& layer = r.layers[0];
      ASSERT_EQ(layer.name, "beauty");

      // Pass/fail agree always. idiff 2.4 reports warnings only when some pixels are over
      // the fail level (its allowfailures check passes nfail == 0 outright), so the
      // warn-vs-pass verdict is compared only then.
      const int ours = diffExitCode(r, /*warnIsError=*/true);
      EXPECT_EQ(ours == kDiffFail, idiff.exitCode == 2) << idiff.output;
      if (idiff.failPixels > 0) {
        EXPECT_EQ(ours, idiff.exitCode) << idiff.output;
      }
      ++verdicts[idiff.exitCode == 2 ? 2 : idiff.failPixels > 0 ? idiff.exitCode : 0];
      EXPECT_NEAR(layer.worst.x < 0 ? 0.0 : layer.worst.error, idiff.maxError,
                  1e-5 * std::max(1.0, idiff.maxError))
          << idiff.output;
      if (idiff.maxX >= 0) {
        EXPECT_EQ(layer.worst.x, idiff.maxX) << idiff.output;
        EXPECT_EQ(layer.worst.y, idiff.maxY) << idiff.output;
        EXPECT_EQ(layer.worst.channel, idiff.maxChannel) << idiff.output;
      }
      EXPECT_EQ(long(layer.failPixels), idiff.failPixels) << idiff.output;
      EXPECT_EQ(long(layer.warnPixels), idiff.warnPixels) << idiff.output;
      double mean = 0, squares = 0;
      for (const ChannelResult& ch : layer.channels) {
        mean += ch.meanAbs / 3;
        squares += ch.rmse * ch.rmse / 3;
      }
      EXPECT_NEAR(mean, idiff.meanError, 1e-5 * std::max(1e-3, idiff.meanError)) << idiff.output;
      EXPECT_NEAR(std::sqrt(squares), idiff.rmsError, 1e-5 * std::max(1e-3, idiff.rmsError))
          << idiff.output;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4 * 8);
  EXPECT_GT(verdicts[0], 0);
  EXPECT_GT(verdicts[1], 0);
  EXPECT_GT(verdicts[2], 0);
}

}  // namespace
}  // namespace pf
