// The --threads / threads= rule shared by the command line and the Python module.
#include "core/thread_count.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pf {
namespace {

TEST(ThreadCount, ZeroToTheLimitPassAndTheErrorNamesTheArgumentAndTheRange) {
  EXPECT_EQ(checkedThreadCount(0, "--threads"), 0);
  EXPECT_EQ(checkedThreadCount(kMaxThreads, "--threads"), kMaxThreads);
  try {
    checkedThreadCount(100000, "threads");
    FAIL() << "100000 threads accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "threads must be from 0 (every core) to 1024, not 100000");
  }
  EXPECT_THROW(checkedThreadCount(-1, "threads"), InputError);
  EXPECT_THROW(checkedThreadCount(1LL << 40, "threads"), InputError);
}

}  // namespace
}  // namespace pf
