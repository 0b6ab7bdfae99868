// AtomicOutput: links written through, non-regular destinations refused, temporary files
// gone after commit and discard.
#include "core/atomic_output.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int entries(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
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

TEST(AtomicOutput, CommitRenamesTheHiddenTemporaryOverTheDestination) {
  const test::TempDir tmp("pf-atomic-output-commit-");
  const fs::path& dir = tmp.path();
  write(dir / "out.txt", "old");
  AtomicOutput output((dir / "out.txt").string(), ".exr");
  EXPECT_EQ(fs::path(output.tempPath()).parent_path(), dir);
  EXPECT_EQ(fs::path(output.tempPath()).filename().string().rfind(".out.txt.tmp-", 0), 0u);
  EXPECT_EQ(fs::path(output.tempPath()).extension(), ".exr");
  write(output.tempPath(), "new");
  EXPECT_EQ(read(dir / "out.txt"), "old");
  output.commit();
  EXPECT_EQ(read(dir / "out.txt"), "new");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicOutput, StaleTemporariesOfDeadProcessesOfThisMachineAreRemoved) {
  const test::TempDir tmp("pf-atomic-output-stale-");
  const fs::path& dir = tmp.path();
  write(dir / "out.exr", "old");
  // This machine's tag, as AtomicOutput writes it: .out.exr.tmp-HOST-PID-RANDOM.
  std::string tag;
  {
    AtomicOutput probe((dir / "out.exr").string());
    const std::string name = fs::path(probe.tempPath()).filename().string();
    const std::string rest = name.substr(std::string(".out.exr.tmp-").size());
    tag = rest.substr(0, rest.find('-'));
  }
  const pid_t dead = fork();  // a PID that surely exited
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale =
      dir / (".out.exr.tmp-" + tag + "-" + std::to_string(dead) + "-0badf00d.exr");
  const fs::path live = dir / (".out.exr.tmp-" + tag + "-" + std::to_string(getppid()) + "-1.exr");
  const fs::path otherHost = dir / (".out.exr.tmp-farmnode07-" + std::to_string(dead) + "-2.exr");
  const fs::path otherFile = dir / (".beauty.exr.tmp-" + tag + "-" + std::to_string(dead) + "-3");
  for (const fs::path& p : {stale, live, otherHost, otherFile}) write(p, "half");

  AtomicOutput output((dir / "out.exr").string());
  EXPECT_FALSE(fs::exists(stale));     // a killed run of this machine left it
  EXPECT_TRUE(fs::exists(live));       // its writer may still be running
  EXPECT_TRUE(fs::exists(otherHost));  // shared storage: that PID is another machine's
  EXPECT_TRUE(fs::exists(otherFile));  // not this destination's
  EXPECT_EQ(read(dir / "out.exr"), "old");
}

TEST(AtomicOutput, OneSweepOfAFolderRemovesTheStaleTemporariesOfEveryFile) {
  const test::TempDir tmp("pf-atomic-output-sweep-");
  const fs::path& dir = tmp.path();
  std::string tag;
  {
    AtomicOutput probe((dir / "a.png").string());
    const std::string name = fs::path(probe.tempPath()).filename().string();
    const std::string rest = name.substr(std::string(".a.png.tmp-").size());
    tag = rest.substr(0, rest.find('-'));
  }
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string deadPid = std::to_string(dead);
  const fs::path staleA = dir / (".00-x-ref.png.tmp-" + tag + "-" + deadPid + "-1");
  const fs::path staleB = dir / (".01-y.tmp-z-new.png.tmp-" + tag + "-" + deadPid + "-2.png");
  const fs::path live = dir / (".02-x.png.tmp-" + tag + "-" + std::to_string(getppid()) + "-3");
  const fs::path otherHost = dir / (".03-x.png.tmp-farmnode07-" + deadPid + "-4");
  const fs::path plain = dir / "04-x.png";
  for (const fs::path& p : {staleA, staleB, live, otherHost, plain}) write(p, "x");
  removeStaleTempFilesIn(dir.string());
  EXPECT_FALSE(fs::exists(staleA));
  EXPECT_FALSE(fs::exists(staleB));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(otherHost));
  EXPECT_TRUE(fs::exists(plain));
  // Written after the sweep, a file skips the listing of its folder.
  AtomicOutput output((dir / "a.png").string(), "", StaleTemporaries::AlreadyRemoved);
  write(output.tempPath(), "new");
  output.commit();
  EXPECT_EQ(read(dir / "a.png"), "new");
}

TEST(AtomicOutput, AnUncommittedOutputLeavesNothingAndTheOldFileAsItWas) {
  const test::TempDir tmp("pf-atomic-output-discard-");
  const fs::path& dir = tmp.path();
  write(dir / "out.txt", "old");
  {
    AtomicOutput output((dir / "out.txt").string());
    write(output.tempPath(), "half");
  }
  EXPECT_EQ(read(dir / "out.txt"), "old");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicOutput, WritesThroughSymbolicLinksToTheirTarget) {
  const test::TempDir tmp("pf-atomic-output-links-");
  const fs::path& dir = tmp.path();
  fs::create_directories(dir / "v");
  write(dir / "v" / "003.exr", "v3");
  fs::create_symlink("v/003.exr", dir / "latest.exr");          // relative to the link's folder
  fs::create_symlink(dir / "latest.exr", dir / "current.exr");  // a chain, absolute
  EXPECT_EQ(resolveOutputPath((dir / "current.exr").string()), (dir / "v/003.exr").string());
  AtomicOutput output((dir / "current.exr").string());
  EXPECT_EQ(fs::path(output.tempPath()).parent_path(), dir / "v");
  write(output.tempPath(), "v4");
  output.commit();
  EXPECT_TRUE(fs::is_symlink(dir / "latest.exr"));
  EXPECT_TRUE(fs::is_symlink(dir / "current.exr"));
  EXPECT_EQ(read(dir / "v" / "003.exr"), "v4");
  // A dangling link names the file to create.
  fs::create_symlink("v/004.exr", dir / "next.exr");
  EXPECT_EQ(resolveOutputPath((dir / "next.exr").string()), (dir / "v/004.exr").string());
  // A loop is an input error, not a hang.
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  EXPECT_NE(inputErrorOf([&] {
              checkOutputPath((dir / "a").string());
            }).find("more than 40 symbolic links"),
            std::string::npos);
}

TEST(AtomicOutput, RefusesFifosDevicesAndDirectoriesBeforeAnythingIsWritten) {
  const test::TempDir tmp("pf-atomic-output-refuse-");
  const fs::path& dir = tmp.path();
  ASSERT_EQ(mkfifo((dir / "pipe.exr").c_str(), 0600), 0);
  fs::create_directories(dir / "folder.exr");
  fs::create_symlink(dir / "pipe.exr", dir / "link.exr");
  EXPECT_EQ(inputErrorOf([&] { AtomicOutput((dir / "pipe.exr").string()); }),
            "output '" + (dir / "pipe.exr").string() +
                "' is a FIFO (named pipe), not a regular file: an output is written to a "
                "temporary file renamed over the destination, so only a regular file can be "
                "replaced (remove it or choose another name)");
  EXPECT_NE(
      inputErrorOf([&] { checkOutputPath((dir / "folder.exr").string()); }).find("is a directory"),
      std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              checkOutputPath((dir / "link.exr").string());
            }).find("(through the link to '" + (dir / "pipe.exr").string() + "') is a FIFO"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] { checkOutputPath("/dev/null"); }).find("a character device"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(dir / "pipe.exr"));
  EXPECT_EQ(entries(dir), 3);
  EXPECT_NO_THROW(checkOutputPath((dir / "new.exr").string()));
}

}  // namespace
}  // namespace pf
