// Render statistics: phases, rays by kind, memory, formatted for the console.
#include "render/render_stats.h"

#include <fmt/core.h>
#include <sys/resource.h>

namespace pf {

uint64_t RenderStats::totalRays() const {
  uint64_t n = 0;
  for (uint64_t r : rays) n += r;
  return n;
}

double RenderStats::renderSeconds() const {
  for (const PhaseTime& p : phases)
    if (p.name == "render") return p.seconds;
  return 0.0;
}

double RenderStats::mraysPerSecond() const {
  double s = renderSeconds();
  return s > 0 ? static_cast<double>(totalRays()) / s / 1e6 : 0.0;
}

std::string RenderStats::format() const {
  std::string out = fmt::format("render {}x{}, {} samples/pixel, {} threads, {} tiles\n", width,
                                height, samples, threads, tiles);
  out +=
      fmt::format("scene: {} triangles, {} instances, {} lights\n", triangles, instances, lights);
  out += "time:";
  for (const PhaseTime& p : phases) out += fmt::format("  {} {:.3f}s", p.name, p.seconds);
  out += "\nrays:";
  for (size_t k = 0; k < rays.size(); ++k)
    if (rays[k]) out += fmt::format("  {} {}", toString(static_cast<RayKind>(k)), rays[k]);
  out += fmt::format("\n      total {} ({:.2f} Mrays/s)\n", totalRays(), mraysPerSecond());
  if (nonFiniteSamples)
    out += fmt::format("warning: {} NaN/Inf sample values were replaced by 0\n", nonFiniteSamples);
  out += fmt::format("peak memory: {:.1f} MiB\n",
                     static_cast<double>(peakResidentBytes()) / (1024.0 * 1024.0));
  return out;
}

size_t peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace pf
