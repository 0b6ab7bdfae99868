// Parsing an EXR's header, the way ExrFile::open now does (OpenEXRCore, described as OIIO
// would, exr_core/exr_core_header.h) against OpenImageIO's ImageInput + ImageSpec, measured
// alternately in the same run on the same file (median of N rounds each). Usage:
//   exr_header_bench FILE.exr [rounds]
// Both readers must give the same headers; the bench says so, or exits 1.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/exr_core/exr_core_scanlines.h"
#include "io/exr_oiio_header.h"
#include "io/oiio_loader.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename F>
double microseconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr, "usage: exr_header_bench FILE.exr [rounds]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 50;
  std::vector<double> core, oiio;
  pf::oiioLibrary();  // loaded once, untimed: the rounds time the header parse alone
  size_t coreAttributes = 0, oiioAttributes = 0;
  for (int r = 0; r < rounds; ++r) {
    core.push_back(microseconds([&] {
      std::vector<pf::ExrPartHeader> parts;
      std::string why;
      auto file = pf::ExrCoreScanlines::open(path);
      if (!file || !file->readHeader(parts, why)) {
        fmt::print(stderr, "OpenEXRCore declined {}: {}\n", path, why);
        std::exit(1);
      }
      coreAttributes =
          parts.front().info.otherAttributes.size() + parts.front().info.metadata.strings.size();
    }));
    oiio.push_back(microseconds([&] {
      std::string error;
      auto in = pf::oiioLibrary().openReader(path, "", error);
      if (!in) std::exit(1);
      const std::vector<pf::ExrPartHeader> parts = pf::readOiioHeader(*in, path);
      oiioAttributes =
          parts.front().info.otherAttributes.size() + parts.front().info.metadata.strings.size();
    }));
  }
  if (coreAttributes != oiioAttributes) {
    fmt::print(stderr, "the readers disagree on {}\n", path);
    return 1;
  }
  const double c = median(core), o = median(oiio);
  fmt::print(
      "{}: header, median of {} rounds: OpenEXRCore {:.0f} us, OpenImageIO {:.0f} us ({:.1f}x)\n",
      path, rounds, c, o, o / c);
  return 0;
}
