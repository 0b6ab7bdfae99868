// The sampler's cost in ns per 2D point: the textbook form (core/sampler_reference.h, the
// sampler as it was), the fast per-call form (sample2D) and the pattern object a shader's loop
// uses (SamplePattern2D), on the same keys and indices in the same run. The three must agree
// bit for bit; the bench exits 1 if they do not.
//
// usage: sampler_bench [POINTS_PER_KEY (16)] [KEYS (2000000)]
#include <fmt/core.h>

#include <cstdlib>
#include <ctime>
#include <string>

#include "core/sampler.h"
#include "core/sampler_reference.h"

namespace {

// This thread's CPU time, not wall time: on a shared machine the wall clock counts the
// time other processes hold the core.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double nsPerPoint = 0.0;
  double checksum = 0.0;  // keeps the work from being optimized away; equal across forms
};

template <typename Form>
Timing timeForm(uint32_t perKey, uint32_t keys, Form form) {
  Timing best{1e30, 0.0};
  for (int repeat = 0; repeat < 3; ++repeat) {
    double sum = 0.0;
    const double start = threadSeconds();
    for (uint32_t k = 0; k < keys; ++k) {
      const pf::SampleKey key =
          pf::SampleKey::forPixel(static_cast<int>(k % 1280u), static_cast<int>(k / 1280u))
              .with(pf::SamplePurpose::Occlusion);
      sum += form(key, perKey);
    }
    const double ns = 1e9 * (threadSeconds() - start);
    const double perPoint = ns / (static_cast<double>(keys) * perKey);
    if (perPoint < best.nsPerPoint) best = Timing{perPoint, sum};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t perKey = argc > 1 ? static_cast<uint32_t>(std::atoi(argv[1])) : 16u;
  const uint32_t keys = argc > 2 ? static_cast<uint32_t>(std::atoi(argv[2])) : 2000000u;
  if (perKey == 0 || keys == 0) {
    fmt::print(stderr, "usage: sampler_bench [POINTS_PER_KEY > 0] [KEYS > 0]\n");
    return 2;
  }
  const Timing textbook = timeForm(perKey, keys, [](pf::SampleKey key, uint32_t n) {
    double s = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
      const pf::Vec2 p = pf::reference::sample2D(key.value, i);
      s += p.x + p.y;
    }
    return s;
  });
  const Timing perCall = timeForm(perKey, keys, [](pf::SampleKey key, uint32_t n) {
    double s = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
      const pf::Vec2 p = pf::sample2D(key, i);
      s += p.x + p.y;
    }
    return s;
  });
  const Timing pattern = timeForm(perKey, keys, [](pf::SampleKey key, uint32_t n) {
    const pf::SamplePattern2D points(key);
    double s = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
      const pf::Vec2 p = points.point(i);
      s += p.x + p.y;
    }
    return s;
  });
  fmt::print("2D sampler, {} points per key, {} keys, single thread, thread CPU time, best of 3\n",
             perKey, keys);
  fmt::print("{:<44} {:>10}\n", "form", "ns/point");
  fmt::print("{:<44} {:>10.2f}\n", "textbook (the sampler before, bit loop)", textbook.nsPerPoint);
  fmt::print("{:<44} {:>10.2f}\n", "sample2D (fast, key hashed per call)", perCall.nsPerPoint);
  fmt::print("{:<44} {:>10.2f}\n", "SamplePattern2D (key hashed once per key)", pattern.nsPerPoint);
  fmt::print("speed-up textbook / pattern: x{:.2f}\n", textbook.nsPerPoint / pattern.nsPerPoint);
  if (textbook.checksum != perCall.checksum || textbook.checksum != pattern.checksum) {
    fmt::print(stderr, "the forms disagree: checksums {} {} {}\n", textbook.checksum,
               perCall.checksum, pattern.checksum);
    return 1;
  }
  return 0;
}
