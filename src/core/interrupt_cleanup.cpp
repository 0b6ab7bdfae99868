// The SIGINT/SIGTERM handler and its table of temporary files (async-signal-safe).
#include "core/interrupt_cleanup.h"

#include <fmt/core.h>
#include <limits.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "core/error.h"

namespace pf {
namespace {

enum SlotState : int { kFree = 0, kClaimed = 1, kLive = 2 };

// Static storage: nothing is allocated when a file is registered or when the signal comes.
struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the slots' states");

Slot g_slots[kMaxTempFiles];
std::atomic<bool> g_installed{false};
pthread_t g_mainThread;
bool g_stderrIsTerminal = false;

void writeStderr(const char* text) {
  size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<size_t>(n);
  }
}

extern "C" void onInterrupt(int signal) {
  // Handled on the thread that installed the handler, which creates the output files: while
  // it is here it cannot be creating a file this loop would miss. Other threads only write
  // to files already open. pthread_self and pthread_kill are async-signal-safe (POSIX.1-2017).
  if (!pthread_equal(pthread_self(), g_mainThread)) {
    pthread_kill(g_mainThread, signal);
    return;
  }
  removeRegisteredTempFiles();
  if (g_stderrIsTerminal) writeStderr("\n");
  writeStderr(signal == SIGINT ? "passforge: interrupted (SIGINT); temporary files removed\n"
                               : "passforge: terminated (SIGTERM); temporary files removed\n");
  _exit(128 + signal);
}

}  // namespace

void installInterruptCleanup() {
  bool expected = false;
  if (!g_installed.compare_exchange_strong(expected, true)) return;
  g_mainThread = pthread_self();
  g_stderrIsTerminal = ::isatty(STDERR_FILENO) == 1;
  for (int signal : {SIGINT, SIGTERM}) {
    struct sigaction previous {};
    if (sigaction(signal, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);  // one cleanup at a time
    sigaddset(&action.sa_mask, SIGTERM);
    sigaction(signal, &action, nullptr);
  }
}

int registerTempFile(const std::string& path) {
  if (path.size() >= sizeof(Slot::path))
    throw RuntimeError(fmt::format("cannot write '{}': the path is longer than {} bytes", path,
                                   sizeof(Slot::path) - 1));
  for (int i = 0; i < kMaxTempFiles; ++i) {
    Slot& slot = g_slots[i];
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kClaimed, std::memory_order_acquire))
      continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.state.store(kLive, std::memory_order_release);  // the handler may read it from now
    return i;
  }
  throw RuntimeError(fmt::format("cannot write '{}': more than {} output files open at once", path,
                                 kMaxTempFiles));
}

void unregisterTempFile(int slot) {
  if (slot >= 0 && slot < kMaxTempFiles)
    g_slots[slot].state.store(kFree, std::memory_order_release);
}

int removeRegisteredTempFiles() {
  const int savedErrno = errno;
  int removed = 0;
  for (Slot& slot : g_slots)
    if (slot.state.load(std::memory_order_acquire) == kLive && ::unlink(slot.path) == 0) ++removed;
  errno = savedErrno;
  return removed;
}

}  // namespace pf
