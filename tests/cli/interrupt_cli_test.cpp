// SIGTERM and SIGINT sent to a running `passforge` (render, comp, diff, bake): exit 143 or
// 130, no hidden temporary file left, and the destination that existed byte-identical.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const fs::path kWork = fs::path(PASSFORGE_BINARY_DIR) / "test-out" / "interrupt-cli";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = kWork / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// passforge with `args`, signals at their defaults (a test runner may ignore SIGINT), its
// stdout and stderr in `log`.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(PASSFORGE_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(PASSFORGE_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

bool hasTempFile(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

// Whether `pid` has its SIGTERM handler in place (SigCgt in /proc/PID/status): before that,
// while the dynamic loader still maps the libraries, a signal would just kill it.
bool catchesSigterm(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("SigCgt:", 0) == 0)
      return (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1)) & 1;
  return false;
}

// Polls `ready` every 2 ms for up to two minutes; false when `pid` ended first.
bool waitUntil(pid_t pid, const std::function<bool()>& ready) {
  const auto deadline = Clock::now() + std::chrono::minutes(2);
  while (Clock::now() < deadline) {
    if (ready()) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

std::vector<std::string> renderArgs(const fs::path& out, const std::string& resolution) {
  return {"render",       "examples/cornell.json",
          "--resolution", resolution,
          "--samples",    "1",
          "--set",        "options.final_gather.enabled=false",
          "--preview",    "none",
          "-o",           out.string()};
}

// A 1024x1024 render with every pass, made once and shared (written atomically, so two
// tests making it at once is fine).
fs::path sharedInput() {
  const fs::path input = kWork / "input-1024.exr";
  if (!fs::exists(input)) {
    fs::create_directories(kWork);
    std::vector<std::string> args = renderArgs(input, "1024x1024");
    args.push_back("-q");
    const pid_t pid = start(args, kWork / "input.log");
    EXPECT_EQ(waitExit(pid), 0) << read(kWork / "input.log");
  }
  return input;
}

struct Interrupted {
  int exitCode;
  std::string log;
};

// Starts passforge, waits for `ready`, sends `signal`, returns how it ended.
Interrupted interrupt(const std::vector<std::string>& args, const fs::path& dir, int signal,
                      const std::function<bool()>& ready) {
  const fs::path log = dir / "log.txt";
  const pid_t pid = start(args, log);
  const bool caught = waitUntil(pid, [&] { return catchesSigterm(pid) && ready(); });
  EXPECT_TRUE(caught) << "passforge ended before the moment to interrupt it: " << read(log);
  kill(pid, signal);
  const int code = waitExit(pid);
  return {caught ? code : -1, read(log)};
}

TEST(InterruptCli, SigtermWhileARenderWritesRemovesItsTempAndKeepsTheOldExr) {
  const fs::path dir = freshDir("render-sigterm");
  const fs::path out = dir / "out.exr";
  write(out, "the previous render");
  const Interrupted r =
      interrupt(renderArgs(out, "1536x1536"), dir, SIGTERM, [&] { return hasTempFile(dir); });
  EXPECT_EQ(r.exitCode, 143) << r.log;
  EXPECT_NE(r.log.find("passforge: terminated (SIGTERM); temporary files removed"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous render");
}

TEST(InterruptCli, SigintWhileARenderWritesExits130) {
  const fs::path dir = freshDir("render-sigint");
  const fs::path out = dir / "out.exr";
  write(out, "the previous render");
  const Interrupted r =
      interrupt(renderArgs(out, "1536x1536"), dir, SIGINT, [&] { return hasTempFile(dir); });
  EXPECT_EQ(r.exitCode, 130) << r.log;
  EXPECT_NE(r.log.find("passforge: interrupted (SIGINT)"), std::string::npos) << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous render");
}

std::vector<fs::path> tempFiles(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      found.push_back(entry.path());
  return found;
}

TEST(InterruptCli, SigkillWhileARenderWritesLeavesOnlyAHiddenTempThatTheNextRunRemoves) {
  const fs::path dir = freshDir("render-sigkill");
  const fs::path out = dir / "out.exr";
  write(out, "the previous render");
  // SIGKILL cannot be handled: what is left is what the rename design guarantees.
  const Interrupted r =
      interrupt(renderArgs(out, "1536x1536"), dir, SIGKILL, [&] { return hasTempFile(dir); });
  EXPECT_EQ(r.exitCode, 1000 + SIGKILL) << r.log;
  EXPECT_EQ(read(out), "the previous render");
  const std::vector<fs::path> left = tempFiles(dir);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left.front().filename().string().rfind(".out.exr.tmp-", 0), 0u) << left.front();

  // The next render of the same file removes it (its process is gone) and writes the EXR.
  std::vector<std::string> again = renderArgs(out, "16x12");
  again.push_back("-q");
  EXPECT_EQ(waitExit(start(again, dir / "again.log")), 0) << read(dir / "again.log");
  EXPECT_TRUE(tempFiles(dir).empty());
  EXPECT_EQ(read(out).substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
}

TEST(InterruptCli, SigtermWhileRenderingLeavesEveryFileAsItWas) {
  const fs::path dir = freshDir("render-rendering");
  const fs::path out = dir / "out.exr";
  write(out, "the previous render");
  const fs::path log = dir / "log.txt";
  // Progress lines go to the log while tiles render (stderr is not a terminal). 1536x1536
  // takes ~1.6 s on the 2-core dev machine; 768x768 could end before its first progress line.
  const Interrupted r = interrupt(renderArgs(out, "1536x1536"), dir, SIGTERM,
                                  [&] { return read(log).find("render: ") != std::string::npos; });
  EXPECT_EQ(r.exitCode, 143) << r.log;
  EXPECT_EQ(r.log.find("wrote"), std::string::npos) << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous render");
}

TEST(InterruptCli, SigtermWhileCompWritesStripsRemovesItsTemp) {
  const fs::path input = sharedInput();
  const fs::path dir = freshDir("comp-sigterm");
  const fs::path out = dir / "comp.exr";
  write(out, "the previous comp");
  const Interrupted r = interrupt(
      {"comp", input.string(), "-o", out.string(), "--threads", "1", "--strip-rows", "16"}, dir,
      SIGTERM, [&] { return hasTempFile(dir); });
  EXPECT_EQ(r.exitCode, 143) << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous comp");
}

TEST(InterruptCli, SigintWhileDiffWritesItsDifferenceExrExits130) {
  const fs::path input = sharedInput();
  const fs::path dir = freshDir("diff-sigint");
  const fs::path out = dir / "difference.exr";
  write(out, "the previous difference");
  const Interrupted r = interrupt({"diff", input.string(), input.string(), "-q", "--diff-exr",
                                   out.string(), "--json", (dir / "report.json").string()},
                                  dir, SIGINT, [&] { return hasTempFile(dir); });
  EXPECT_EQ(r.exitCode, 130) << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous difference");
}

TEST(InterruptCli, SigtermWhileBakingLeavesTheOldTexture) {
  const fs::path dir = freshDir("bake-sigterm");
  const fs::path out = dir / "floor.exr";
  write(out, "the previous bake");
  // Half a second after passforge started (its handler in place), a 1024-texel bake (some
  // 25 s) is well under way.
  std::optional<Clock::time_point> started;
  const Interrupted r = interrupt({"bake", "examples/bake-bent-normals.json", "--instance", "floor",
                                   "--resolution", "1024", "-q", "-o", out.string()},
                                  dir, SIGTERM, [&] {
                                    if (!started) started = Clock::now();
                                    return Clock::now() - *started > std::chrono::milliseconds(500);
                                  });
  EXPECT_EQ(r.exitCode, 143) << r.log;
  EXPECT_FALSE(hasTempFile(dir));
  EXPECT_EQ(read(out), "the previous bake");
}

}  // namespace
