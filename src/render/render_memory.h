// A render's memory, estimated before anything is allocated for its pixels: the film holds
// every written pass as 32-bit float for the whole data window until the EXR is written.
// A 16384x16384 render of the default passes needs ~42 GiB; without this check it
// allocated lazily, climbed for a minute and ended in bad_alloc or the OOM killer.
#pragma once

#include <cstdint>
#include <string>

#include "passes/pass_layout.h"

namespace pf {

struct RenderMemoryEstimate {
  uint64_t pixels = 0;
  int channels = 0;  // over every written pass
  uint64_t bytes = 0;
};

RenderMemoryEstimate estimateRenderMemory(const PassLayout& layout, int width, int height);

// Throws InputError when `estimate` is over the render_memory limit (core/limits.h), or, when
// that is 0 (the default), over what this process can still allocate. The message gives the
// sizes, the limit and how to raise it.
void checkRenderMemory(const RenderMemoryEstimate& estimate, int width, int height);

}  // namespace pf
