// The built `passforge diff` binary: documented exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diff/diff_test_support.h"

namespace pf {
namespace {

using difftest::at;

struct ProcessResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class DiffCli : public ::testing::Test {
 protected:
  void SetUp() override {
    image = difftest::makeRender(24, 16);
    difftest::write(dir.file("ref.exr"), image);
  }

  ProcessResult passforge(const std::string& args) {
    const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
    const int status =
        std::system((std::string(PASSFORGE_EXE) + " " + args + " >" + out + " 2>" + err).c_str());
    ProcessResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  ProcessResult diffAgainst(const RenderImage& img, const std::string& extra = "") {
    difftest::write(dir.file("new.exr"), img);
    return passforge("diff " + dir.file("ref.exr") + " " + dir.file("new.exr") + " " + extra);
  }

  difftest::TempDir dir;
  RenderImage image;
};

TEST_F(DiffCli, IdenticalFilesExit0) {
  const ProcessResult r = diffAgainst(image);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("result: pass (exit 0)"), std::string::npos) << r.out;
}

TEST_F(DiffCli, WarningsExit1OnlyWithWarn) {
  RenderImage noisy = image;
  at(noisy, "uv", 3, 4, 0) += 1e-5f;  // below uv's fail level, above its warn level
  EXPECT_EQ(diffAgainst(noisy).code, 0);
  const ProcessResult r = diffAgainst(noisy, "--warn");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("WARN uv: 1 pixel"), std::string::npos) << r.out;
}

TEST_F(DiffCli, FailureExit2NamesLayerAndMetric) {
  RenderImage changed = image;
  at(changed, "instance_id", 7, 2, 0) = 42.f;
  const ProcessResult r = diffAgainst(changed, "-q");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");  // --quiet
  const ProcessResult loud = diffAgainst(changed);
  EXPECT_NE(loud.out.find("FAIL instance_id: 1 pixel (0.2604%) over the fail level (exact); max "
                          "error "),
            std::string::npos)
      << loud.out;
  EXPECT_NE(loud.out.find("at (7, 2) channel id"), std::string::npos) << loud.out;
  EXPECT_NE(loud.out.find("new 42"), std::string::npos) << loud.out;
}

TEST_F(DiffCli, LayoutMismatchExit3) {
  RenderImage fewer = image;
  fewer.layers.pop_back();
  const ProcessResult r = diffAgainst(fewer);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.out.find("missing in new: instance_id"), std::string::npos) << r.out;
}

TEST_F(DiffCli, UnreadableInputExit4) {
  const std::string bytes = slurp(dir.file("ref.exr"));
  {
    std::ofstream out(dir.file("cut.exr"), std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  const ProcessResult r = passforge("diff " + dir.file("ref.exr") + " " + dir.file("cut.exr"));
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("passforge diff: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut.exr"), std::string::npos) << r.err;
}

TEST_F(DiffCli, BadConfigAndUsageExit5WithTheReason) {
  {
    std::ofstream cfg(dir.file("bad.json"));
    cfg << R"({"layers": {"N": {"mode": "degrees"}}})";
  }
  const ProcessResult r = passforge("diff " + dir.file("ref.exr") + " " + dir.file("ref.exr") +
                                    " --config " + dir.file("bad.json"));
  EXPECT_EQ(r.code, 5);  // not 2: nothing was compared, so nothing failed
  EXPECT_NE(r.err.find("bad.json:1:19: at /layers/N/mode: unknown mode 'degrees'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(passforge("diff " + dir.file("ref.exr")).code, 5);  // NEW missing
  EXPECT_EQ(passforge("diff --bogus " + dir.file("ref.exr") + " " + dir.file("ref.exr")).code, 5);
  EXPECT_EQ(passforge("--limit image_memory=4 diff " + dir.file("ref.exr")).code, 5);
  EXPECT_EQ(passforge("--limit nope=4 diff " + dir.file("ref.exr") + " " + dir.file("ref.exr")).code,
            5);
  // Other commands keep 2 for usage errors.
  EXPECT_EQ(passforge("sheet --bogus").code, 2);
}

// Lossy storage changes beauty and the passes independently, so they cannot sum exactly:
// a DWA render diffed against itself used to fail its recombination check (max 0.048 against
// 1e-4). The check now allows what the compression may leave, and says so; a pass really
// missing from the sum still fails.
TEST_F(DiffCli, LossyRendersPassTheirRecombinationWithinWhatTheCompressionLeaves) {
  for (const char* compression : {"dwaa", "dwab", "b44"}) {
    const std::string exr = dir.file(std::string("lossy-") + compression + ".exr");
    ProcessResult r = passforge(std::string("render ") + PASSFORGE_SOURCE_DIR +
                                "/examples/shader-gallery.json --resolution 128x96 --samples 4 "
                                "--preview none -q --set outputs.compression=" + compression +
                                " -o " + exr);
    ASSERT_EQ(r.code, 0) << r.err;
    r = passforge("diff " + exr + " " + exr + " --verbose");
    EXPECT_EQ(r.code, 0) << compression << "\n" << r.out << r.err;
    if (std::string(compression) != "b44") {  // B44 leaves the float passes exact
      EXPECT_NE(r.out.find(std::string("stored with lossy ") + compression + " compression"),
                std::string::npos)
          << r.out;
    }
  }
  // Beauty no longer the sum (one pass a quarter brighter everywhere, as if a pass were
  // missing from it): still a failure under DWA.
  RenderImage broken = image;
  for (float& v : difftest::findLayer(broken, "diffuse")->pixels) v *= 1.25f;
  difftest::write(dir.file("broken.exr"), broken, false, "dwaa");
  const ProcessResult r =
      passforge("diff " + dir.file("broken.exr") + " " + dir.file("broken.exr") + " --verbose");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("FAIL recombination (reference)"), std::string::npos) << r.out;
}

TEST_F(DiffCli, HelpDocumentsTheExitCodes) {
  const ProcessResult r = passforge("diff --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Exit codes: 0 pass, 1 warnings only (with --warn), 2 failure"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("3 size or layout\nmismatch, 4 unreadable input"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("5 usage\nerror or bad --config"), std::string::npos) << r.out;
}

TEST_F(DiffCli, UpdateAcceptsTheNewRender) {
  RenderImage changed = image;
  at(changed, "depth", 1, 1, 0) = 100.f;
  EXPECT_EQ(diffAgainst(changed).code, 2);
  EXPECT_EQ(diffAgainst(changed, "--update").code, 0);
  EXPECT_EQ(slurp(dir.file("ref.exr")), slurp(dir.file("new.exr")));
  EXPECT_EQ(diffAgainst(changed).code, 0);
}

TEST_F(DiffCli, UpdateRefusesToCreateAReferenceFromAnUnreadableFile) {
  std::ofstream(dir.file("garbage.exr"), std::ios::binary) << "not an EXR at all";
  const std::string whole = slurp(dir.file("ref.exr"));
  std::ofstream(dir.file("truncated.exr"), std::ios::binary) << whole.substr(0, whole.size() / 2);
  for (const char* bad : {"garbage.exr", "truncated.exr"}) {
    const ProcessResult r =
        passforge("diff " + dir.file("missing-ref.exr") + " " + dir.file(bad) + " --update");
    EXPECT_EQ(r.code, 4) << bad << ": " << r.out << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("created reference"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("missing-ref.exr"))) << bad;
  }
  EXPECT_EQ(passforge("diff " + dir.file("missing-ref.exr") + " " + dir.file("ref.exr") +
                      " --update")
                .code,
            0);
  EXPECT_EQ(slurp(dir.file("missing-ref.exr")), whole);
}

// issue #15: a header declaring a 655841x418 data window over a file of a few KB made diff
// and sheet run for minutes and map 15 GB. Both now refuse it at once, naming the file and
// the window, and write nothing.
TEST_F(DiffCli, HugeDeclaredWindowIsRefusedAtOnceByDiffAndSheet) {
  difftest::write(dir.file("base.exr"), difftest::makeRender(16, 418));
  std::string bytes = slurp(dir.file("base.exr"));
  const std::string key("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const int32_t maxX = 655840;
  std::memcpy(&bytes[at + key.size() + 4 + 8], &maxX, 4);
  const std::string hostile = dir.file("hostile.exr");
  std::ofstream(hostile, std::ios::binary) << bytes;

  const auto start = std::chrono::steady_clock::now();
  ProcessResult r = passforge("diff " + hostile + " " + hostile);
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find(hostile), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("655841x418"), std::string::npos) << r.err;
  r = passforge("sheet " + hostile + " -o " + dir.file("sheet.png"));
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("655841x418"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("sheet.png")));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

}  // namespace
}  // namespace pf
