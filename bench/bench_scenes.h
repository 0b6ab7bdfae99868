// Scenes shared by the benchmarks, built as plain SceneDesc from ../shared.
#pragma once

#include <string>

#include "scene/scene_desc.h"

namespace pf::bench {

// The Cornell box (original MTL colors) with the Stanford bunny on the floor,
// scaled up 4x; camera looking into the box. No lights: add them per bench.
SceneDesc cornellBunny(const std::string& sharedDir, int width, int height, int samples);

// The process's CPU time so far (user + system, all threads). On a shared machine the
// CPU seconds of a render move less than its wall time when other tenants take cores.
double processCpuSeconds();

}  // namespace pf::bench
