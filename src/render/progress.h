// Progress of long work: a bar on a terminal (done, elapsed, ETA), plain
// lines every 10% otherwise. Safe to call from any thread.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace pf {

class ProgressReporter {
 public:
  ProgressReporter(std::string label, size_t total, bool enabled, std::FILE* out = stderr);
  void advance(size_t done = 1);
  void finish();

 private:
  void print(bool final);

  std::string label_;
  size_t total_, done_ = 0;
  bool enabled_, tty_;
  std::FILE* out_;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  std::mutex mutex_;
};

}  // namespace pf
