// What a render did and what it cost: phases, rays by kind, memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/render_scene.h"

namespace pf {

struct PhaseTime {
  std::string name;
  double seconds = 0.0;
};

struct RenderStats {
  std::vector<PhaseTime> phases;
  RayCounts rays{};
  uint64_t nonFiniteSamples = 0;
  size_t triangles = 0, instances = 0, lights = 0, tiles = 0;
  int width = 0, height = 0, samples = 0, threads = 0;

  uint64_t totalRays() const;
  double renderSeconds() const;   // the "render" phase
  double mraysPerSecond() const;  // all rays over the render phase
  std::string format() const;     // the table printed after a render
};

// Peak resident memory of this process, in bytes.
size_t peakResidentBytes();

}  // namespace pf
