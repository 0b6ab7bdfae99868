// The compositing kernels: free functions on strips of interleaved floats.
#include "comp/operations.h"

namespace pf {

void weightedSum(const std::vector<ChannelView>& terms,
                 const std::vector<std::vector<float>>& weights, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float* o = out + p * nch;
    for (int c = 0; c < nch; ++c) o[c] = terms[0].at(p, c) * weights[0][c];
  }
  for (size_t t = 1; t < terms.size(); ++t) {
    const ChannelView& v = terms[t];
    const std::vector<float>& w = weights[t];
    for (size_t p = 0; p < n; ++p) {
      float* o = out + p * nch;
      for (int c = 0; c < nch; ++c) o[c] += v.at(p, c) * w[c];
    }
  }
}

void product(const std::vector<ChannelView>& terms, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float* o = out + p * nch;
    for (int c = 0; c < nch; ++c) o[c] = terms[0].at(p, c);
  }
  for (size_t t = 1; t < terms.size(); ++t) {
    const ChannelView& v = terms[t];
    for (size_t p = 0; p < n; ++p) {
      float* o = out + p * nch;
      for (int c = 0; c < nch; ++c) o[c] *= v.at(p, c);
    }
  }
}

void subtract(const ChannelView& a, const ChannelView& b, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) out[p * nch + c] = a.at(p, c) - b.at(p, c);
}

void divide(const ChannelView& a, const ChannelView& b, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) {
      float d = b.at(p, c);
      out[p * nch + c] = d == 0.f ? 0.f : a.at(p, c) / d;
    }
}

void multiplyAdd(const ChannelView& a, const ChannelView& b, const ChannelView& c, float* out,
                 int nch, size_t n) {
  for (size_t p = 0; p < n; ++p)
    for (int k = 0; k < nch; ++k) out[p * nch + k] = a.at(p, k) * b.at(p, k) + c.at(p, k);
}

void aoMultiply(const ChannelView& in, const ChannelView& occlusion, float strength,
                int alphaChannel, float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < nch; ++c) {
      float v = in.at(p, c);
      out[p * nch + c] =
          c == alphaChannel ? v : v * (1.f - strength + strength * occlusion.at(p, c));
    }
}

void over(const ChannelView& fg, const ChannelView& plate, int alphaChannel, bool plateIsOpaque,
          float* out, int nch, size_t n) {
  for (size_t p = 0; p < n; ++p) {
    float transmit = 1.f - fg.at(p, alphaChannel);
    for (int c = 0; c < nch; ++c) {
      float under = plateIsOpaque && c == alphaChannel ? 1.f : plate.at(p, c);
      out[p * nch + c] = fg.at(p, c) + under * transmit;
    }
  }
}

void shuffle(const std::vector<ChannelView>& perChannel, float* out, size_t n) {
  const size_t nch = perChannel.size();
  for (size_t c = 0; c < nch; ++c) {
    const ChannelView& v = perChannel[c];
    for (size_t p = 0; p < n; ++p) out[p * nch + c] = v.at(p, 0);
  }
}

}  // namespace pf
