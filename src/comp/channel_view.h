// What a compositing kernel reads and writes: strips of interleaved float pixels.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace pf {

// Read-only channels of a strip: channel c of pixel p is base[p * stride + offset[c]].
// A constant is a view with stride 0; a one-channel image broadcast to three channels
// has offsets {k, k, k}.
struct ChannelView {
  const float* base = nullptr;
  size_t stride = 0;
  std::vector<int> offset;

  int channels() const { return static_cast<int>(offset.size()); }
  float at(size_t p, int c) const { return base[p * stride + offset[c]]; }
};

// One compiled step's kernel call: reads n pixels of its inputs (in the step's order) and
// writes n pixels of `nch` dense interleaved channels to `out`. Each operation's compile
// function (comp/ops/) binds its kernel with the settings it needs (weights, alpha channel).
using StepKernel =
    std::function<void(const std::vector<ChannelView>& inputs, float* out, int nch, size_t n)>;

}  // namespace pf
