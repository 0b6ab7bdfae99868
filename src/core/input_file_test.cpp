// Whole-file inputs: regular files read, devices, FIFOs, directories and large files refused.
#include "core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

template <typename F>
std::string inputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(InputFile, ReadsRegularFilesAndRefusesDevicesFifosAndLargeFiles) {
  const test::TempDir tmp("pf-input-file-inputs-");
  const fs::path& dir = tmp.path();
  write(dir / "r.json", "{\"a\": 1}");
  EXPECT_EQ(readInputFile((dir / "r.json").string(), "recipe file", 100), "{\"a\": 1}");
  EXPECT_EQ(inputErrorOf([] { readInputFile("/dev/zero", "recipe file", 100); }),
            "/dev/zero: cannot read the recipe file: it is a character device, not a regular "
            "file");
  ASSERT_EQ(mkfifo((dir / "pipe.json").c_str(), 0600), 0);  // would block a plain open
  EXPECT_NE(inputErrorOf([&] {
              readInputFile((dir / "pipe.json").string(), "scene file", 100);
            }).find("it is a FIFO (named pipe), not a regular file"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              checkInputFile(dir.string(), "scene file", 100);
            }).find("it is a directory"),
            std::string::npos);
  EXPECT_EQ(inputErrorOf([&] { readInputFile((dir / "nope.json").string(), "recipe file", 9); }),
            (dir / "nope.json").string() +
                ": cannot read the recipe file: No such file or "
                "directory");
  // One byte over the limit, as a sparse file: refused from its size, unread.
  const fs::path big = dir / "big.json";
  write(big, "");
  const uintmax_t limit = limitAmount(Limit::TextFile);
  fs::resize_file(big, limit + 1);
  EXPECT_EQ(inputErrorOf([&] { readInputFile(big.string(), "thresholds file", Limit::TextFile); }),
            big.string() +
                ": cannot read the thresholds file: it is 16777217 bytes, more than the "
                "16 MiB limit for thresholds files; raise it with --limit text_file=<MiB> (or "
                "PASSFORGE_LIMIT_TEXT_FILE)");
  fs::resize_file(big, limit);
  EXPECT_EQ(readInputFile(big.string(), "thresholds file", Limit::TextFile).size(), limit);
  // Raised, the same file is read.
  fs::resize_file(big, limit + 1);
  ASSERT_EQ(setenv("PASSFORGE_LIMIT_TEXT_FILE", "17", 1), 0);
  EXPECT_EQ(readInputFile(big.string(), "thresholds file", Limit::TextFile).size(), limit + 1);
  ASSERT_EQ(unsetenv("PASSFORGE_LIMIT_TEXT_FILE"), 0);
}

}  // namespace
}  // namespace pf
