// Progress of long work: a bar on a terminal (done, elapsed, ETA), plain lines otherwise,
// every 10 % of the work and at least every 10 seconds, so a slow step (one tile of 65536
// samples) still shows that it runs; work done within a second prints no lines. Safe to
// call from any thread.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace pf {

// Told the work done so far and the total after each unit of work, in increasing order
// (calls never overlap); for callers that show progress themselves (the Python module).
using ProgressCallback = std::function<void(size_t done, size_t total)>;

class ProgressReporter {
 public:
  // `unit` names what `total` counts ("pixels", "rows", "strips"). Disabled, it does nothing.
  // `heartbeat`: the longest time between two lines without a terminal.
  ProgressReporter(std::string label, size_t total, bool enabled, std::string unit = "tiles",
                   std::FILE* out = stderr,
                   std::chrono::milliseconds heartbeat = std::chrono::seconds(10));
  ~ProgressReporter();  // stops the heartbeat; prints nothing more
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // Called on every advance, also when disabled; set it before the work starts.
  void setCallback(ProgressCallback callback) { callback_ = std::move(callback); }

  void advance(size_t done = 1);
  void finish();

 private:
  void print(bool final, bool beat);
  void beatLoop();
  void stop();

  std::string label_, unit_;
  size_t total_, done_ = 0;
  bool enabled_, tty_;
  std::FILE* out_;
  ProgressCallback callback_;
  std::chrono::milliseconds heartbeat_;
  int lastDecile_ = -1;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread beat_;
};

}  // namespace pf
