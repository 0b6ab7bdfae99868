// The render-memory estimate and its check against the limit or the available memory.
#include "render/render_memory.h"

#include <fmt/core.h>

#include "core/error.h"
#include "core/limits.h"

namespace pf {
namespace {

std::string gibText(uint64_t bytes) {
  return fmt::format("{:.2f} GiB", double(bytes) / double(uint64_t(1) << 30));
}

}  // namespace

RenderMemoryEstimate estimateRenderMemory(const PassLayout& layout, int width, int height) {
  RenderMemoryEstimate e;
  e.pixels = uint64_t(width) * uint64_t(height);
  for (const PassDef& p : layout.passes()) e.channels += static_cast<int>(p.channels.size());
  e.bytes = e.pixels * uint64_t(e.channels) * sizeof(float);
  return e;
}

void checkRenderMemory(const RenderMemoryEstimate& estimate, int width, int height) {
  const uint64_t limit = limitAmount(Limit::RenderMemory);
  const uint64_t budget = limit > 0 ? limit : availableMemoryBytes();
  if (budget == 0 || estimate.bytes <= budget) return;  // 0: nothing known to compare with
  throw InputError(fmt::format(
      "the render needs about {} for its passes ({}x{} pixels x {} channels x 4 bytes), more "
      "than {} ({}); render fewer pixels (--resolution, --region, --tile) or fewer passes, or "
      "{}",
      gibText(estimate.bytes), width, height, estimate.channels,
      limit > 0 ? "the render_memory limit of " + gibText(limit)
                : "the " + gibText(budget) + " this process can get",
      limit > 0 ? "set by --limit or PASSFORGE_LIMIT_RENDER_MEMORY"
                : "MemAvailable, and RLIMIT_AS when set",
      limitHint(Limit::RenderMemory)));
}

}  // namespace pf
