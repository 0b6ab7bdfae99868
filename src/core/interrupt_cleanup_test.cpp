// The SIGINT/SIGTERM cleanup, in forked children: registered files removed, exit 130/143.
#include "core/interrupt_cleanup.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "core/error.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PASSFORGE_BINARY_DIR) / "test-out" / "interrupt" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& p) {
  std::ofstream(p) << "partial";
}

// Runs `body` in a child process; returns its wait status.
int statusOfChild(const std::function<void()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    _exit(0);  // not reached when the signal ends the child
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(InterruptCleanup, SigtermRemovesRegisteredFilesAndExits143) {
  const fs::path dir = freshDir("sigterm");
  const fs::path temp = dir / ".out.exr.tmp-1-0.exr", kept = dir / "out.exr";
  touch(kept);
  const int status = statusOfChild([&] {
    installInterruptCleanup();
    registerTempFile(temp.string());
    touch(temp);
    raise(SIGTERM);
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(fs::exists(kept));  // only registered files go
}

TEST(InterruptCleanup, SigintExits130) {
  const fs::path dir = freshDir("sigint");
  const fs::path temp = dir / ".a.tmp", unregistered = dir / ".b.tmp";
  const int status = statusOfChild([&] {
    installInterruptCleanup();
    registerTempFile(temp.string());
    unregisterTempFile(registerTempFile(unregistered.string()));  // renamed into place
    touch(temp);
    touch(unregistered);
    raise(SIGINT);
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(fs::exists(unregistered));
}

TEST(InterruptCleanup, ASignalToAWorkerThreadIsHandledTheSameWay) {
  const fs::path temp = freshDir("worker") / ".w.tmp";
  const int status = statusOfChild([&] {
    installInterruptCleanup();
    registerTempFile(temp.string());
    touch(temp);
    std::thread worker([] { pthread_kill(pthread_self(), SIGTERM); });
    worker.join();
    pause();  // the forwarded signal ends the process here at the latest
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_FALSE(fs::exists(temp));
}

TEST(InterruptCleanup, ASignalIgnoredAtStartStaysIgnored) {
  const fs::path temp = freshDir("ignored") / ".i.tmp";
  const int status = statusOfChild([&] {
    signal(SIGINT, SIG_IGN);  // as a background job of a script starts
    installInterruptCleanup();
    registerTempFile(temp.string());
    touch(temp);
    raise(SIGINT);
    _exit(7);
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_TRUE(fs::exists(temp));
}

TEST(InterruptCleanup, RemoveCountsWhatItRemovedAndSlotsAreReused) {
  const fs::path dir = freshDir("slots");
  std::vector<int> slots;
  for (int i = 0; i < kMaxTempFiles; ++i) {
    slots.push_back(registerTempFile((dir / std::to_string(i)).string()));
    if (i < 3) touch(dir / std::to_string(i));
  }
  EXPECT_THROW(registerTempFile((dir / "one-too-many").string()), RuntimeError);
  EXPECT_EQ(removeRegisteredTempFiles(), 3);
  EXPECT_FALSE(fs::exists(dir / "0"));
  for (int slot : slots) unregisterTempFile(slot);
  EXPECT_EQ(removeRegisteredTempFiles(), 0);
  unregisterTempFile(registerTempFile((dir / "again").string()));
  EXPECT_THROW(registerTempFile(std::string(5000, 'x')), RuntimeError);
}

}  // namespace
}  // namespace pf
