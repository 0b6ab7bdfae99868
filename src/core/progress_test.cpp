// ProgressReporter without a terminal: lines per 10 %, a heartbeat while nothing completes,
// and silence for work done within a second.
#include "core/progress.h"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace pf {
namespace {

// A file the reporter writes to, read back through its own handle (the reporter's thread
// may be writing meanwhile; each of its lines is flushed).
struct Capture {
  std::string path;
  std::FILE* out = nullptr;
  Capture() {
    char name[] = "/tmp/pf-progress-XXXXXX";
    const int fd = mkstemp(name);
    path = name;
    out = fdopen(fd, "w");
  }
  ~Capture() {
    std::fclose(out);
    std::remove(path.c_str());
  }
  std::string text() const {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Progress, QuickWorkPrintsNothing) {
  Capture c;
  {
    ProgressReporter p("quick", 10, true, "rows", c.out);
    for (int i = 0; i < 10; ++i) p.advance();
    p.finish();
  }
  EXPECT_EQ(c.text(), "");
}

TEST(Progress, AHeartbeatShowsASlowStepIsAliveThenDecilesAndTheEnd) {
  Capture c;
  {
    ProgressReporter p("slow", 4, true, "rows", c.out, std::chrono::milliseconds(100));
    // One unit of work that takes 1.5 s (a tile of 65536 samples): nothing completes.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const std::string alive = c.text();
    EXPECT_GE(count(alive, "slow:   0% (0/4 rows, "), 2u) << alive;
    p.advance(2);
    p.advance(2);
    p.finish();
  }
  const std::string all = c.text();
  EXPECT_EQ(count(all, "slow:  50% (2/4 rows"), 1u) << all;
  EXPECT_EQ(count(all, "slow: 100% (4/4 rows"), 1u) << all;
  EXPECT_NE(all.find("ETA 0s)\n"), std::string::npos) << all;
}

TEST(Progress, DisabledPrintsNothingAndStartsNoThread) {
  Capture c;
  {
    ProgressReporter p("off", 1, false, "rows", c.out, std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    p.advance();
    p.finish();
  }
  EXPECT_EQ(c.text(), "");
}

}  // namespace
}  // namespace pf
