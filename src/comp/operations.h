// The compositing operations as free functions on strips of interleaved float pixels.
// Every function writes `n` pixels of `nch` dense interleaved channels to `out`.
#pragma once

#include <cstddef>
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

// out = sum_i terms[i] * weights[i] (per channel), accumulated left to right starting from
// terms[0] * weights[0], so weights of 1 give exactly the float sum in that order.
void weightedSum(const std::vector<ChannelView>& terms,
                 const std::vector<std::vector<float>>& weights, float* out, int nch, size_t n);

// out = terms[0] * terms[1] * ... left to right.
void product(const std::vector<ChannelView>& terms, float* out, int nch, size_t n);

void subtract(const ChannelView& a, const ChannelView& b, float* out, int nch, size_t n);

// a / b, and 0 wherever b == 0 (so 0 / 0 is 0, not NaN).
void divide(const ChannelView& a, const ChannelView& b, float* out, int nch, size_t n);

// out = a * b + c.
void multiplyAdd(const ChannelView& a, const ChannelView& b, const ChannelView& c, float* out,
                 int nch, size_t n);

// out = in * (1 - strength + strength * occlusion) on every channel except `alphaChannel`
// (-1 for none), which is copied.
void aoMultiply(const ChannelView& in, const ChannelView& occlusion, float strength,
                int alphaChannel, float* out, int nch, size_t n);

// Premultiplied over: out = fg + plate * (1 - fg[alphaChannel]), every channel. A plate
// without alpha (plateIsOpaque) counts as alpha 1; its view's alpha offset is not read.
void over(const ChannelView& fg, const ChannelView& plate, int alphaChannel, bool plateIsOpaque,
          float* out, int nch, size_t n);

// Each output channel copied from a one-channel view (a constant is a stride-0 view).
void shuffle(const std::vector<ChannelView>& perChannel, float* out, size_t n);

}  // namespace pf
