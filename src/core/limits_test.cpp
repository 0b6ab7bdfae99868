// Raisable limits: defaults, the variable, --limit, and messages that name both.
#include "core/limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"

namespace pf {
namespace {

using ::testing::HasSubstr;

std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class Limits : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const LimitDef& def : limitTable()) unsetenv(limitVariable(def.id).c_str());
  }
};

TEST_F(Limits, DefaultsAreTheStatedOnes) {
  EXPECT_EQ(limitAmount(Limit::SceneFile), uint64_t(256) << 20);
  EXPECT_EQ(limitAmount(Limit::TextFile), uint64_t(16) << 20);
  EXPECT_EQ(limitAmount(Limit::ObjFile), uint64_t(4) << 30);
  EXPECT_EQ(limitAmount(Limit::Pixels), uint64_t(1) << 28);
  EXPECT_EQ(limitAmount(Limit::ImageMemory), uint64_t(16) << 30);
  EXPECT_EQ(limitAmount(Limit::RenderMemory), 0u);  // what is available
  EXPECT_EQ(limitVariable(Limit::ImageMemory), "PASSFORGE_LIMIT_IMAGE_MEMORY");
}

TEST_F(Limits, TheOptionSetsTheVariableAfterCheckingIt) {
  applyLimitOption("image_memory=0.5");
  EXPECT_EQ(limitAmount(Limit::ImageMemory), uint64_t(1) << 29);
  applyLimitOption("pixels=1073741824");
  EXPECT_EQ(limitAmount(Limit::Pixels), uint64_t(1) << 30);
  applyLimitOption("render_memory=0");
  EXPECT_EQ(limitAmount(Limit::RenderMemory), 0u);

  EXPECT_THAT(inputErrorOf([] { applyLimitOption("ram=4"); }),
              AllOf(HasSubstr("unknown limit 'ram'"), HasSubstr("image_memory"),
                    HasSubstr("render_memory")));
  EXPECT_THAT(inputErrorOf([] { applyLimitOption("image_memory"); }),
              HasSubstr("expected NAME=VALUE"));
  for (const char* bad :
       {"image_memory=lots", "image_memory=-1", "image_memory=0", "image_memory=1e400",
        "image_memory=2GiB", "image_memory=", "scene_file=nan"})
    EXPECT_THAT(inputErrorOf([&] { applyLimitOption(bad); }), HasSubstr("is not a number of"))
        << bad;
  EXPECT_EQ(limitAmount(Limit::ImageMemory), uint64_t(1) << 29);  // refused values change nothing
}

TEST_F(Limits, OnlyPlainDecimalsAtLeastTheStatedMinimumAreLimits) {
  // 1e-30 GiB rounded to 0 bytes, which meant "no limit"; 0x10 was 16 through strtod.
  for (const char* bad :
       {"render_memory=1e-30", "render_memory=0.0000000001", "render_memory=0x10",
        "image_memory=inf", "image_memory= 4", "image_memory=+4", "image_memory=4.",
        "image_memory=.5", "image_memory=1e3", "pixels=0.5", "text_file=0.0001"})
    EXPECT_THAT(inputErrorOf([&] { applyLimitOption(bad); }),
                HasSubstr("expected a decimal number"))
        << bad;
  EXPECT_THAT(inputErrorOf([] { applyLimitOption("render_memory=1e-30"); }),
              HasSubstr("'1e-30' is not a number of GiB for the render_memory limit: expected a "
                        "decimal number (0: what is available) or one from 9.53674e-07 (1 KiB)"));
  applyLimitOption("image_memory=0.000001");  // ~1 KiB: the smallest that still limits
  EXPECT_EQ(limitAmount(Limit::ImageMemory), uint64_t(1073));
  applyLimitOption("text_file=0.001");
  EXPECT_EQ(limitAmount(Limit::TextFile), uint64_t(1048));
}

TEST_F(Limits, ABadVariableIsAnInputErrorNamingIt) {
  ASSERT_EQ(setenv("PASSFORGE_LIMIT_SCENE_FILE", "big", 1), 0);
  EXPECT_THAT(inputErrorOf([] { limitValue(Limit::SceneFile); }),
              AllOf(HasSubstr("PASSFORGE_LIMIT_SCENE_FILE"), HasSubstr("'big'"), HasSubstr("MiB")));
}

TEST_F(Limits, HintsNameTheOptionAndTheVariable) {
  EXPECT_EQ(limitHint(Limit::RenderMemory),
            "raise it with --limit render_memory=<GiB> (or PASSFORGE_LIMIT_RENDER_MEMORY)");
}

TEST_F(Limits, AvailableMemoryIsKnownAndShrinksUnderAnAddressSpaceLimit) {
  const uint64_t free = availableMemoryBytes();
  EXPECT_GT(free, uint64_t(64) << 20);  // /proc/meminfo is there on Linux
  // In a child (the limit cannot be lifted again): 100 MiB more than it uses now.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::ifstream status("/proc/self/status");
    std::string line;
    uint64_t vmKb = 0;
    while (std::getline(status, line))
      if (line.rfind("VmSize:", 0) == 0) vmKb = std::stoull(line.substr(7));
    rlimit as{vmKb * 1024 + (uint64_t(100) << 20), RLIM_INFINITY};
    if (setrlimit(RLIMIT_AS, &as) != 0) _exit(3);
    const uint64_t left = availableMemoryBytes();
    _exit(left <= (uint64_t(100) << 20) && left > (uint64_t(50) << 20) ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace pf
