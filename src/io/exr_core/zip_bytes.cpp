// OpenEXR's ZIP predictor and half interleave around deflate (SSE2).
#include "io/exr_core/zip_bytes.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace pf {

void undoZipPredictor(uint8_t* data, size_t size) {
  if (size < 2) return;
  size_t i = 1;
#ifdef __SSE2__
  // 16 bytes at a time: a prefix sum in four shifted adds, plus the previous block's last
  // byte, kept broadcast in a register (a reload from memory would stall on the store).
  __m128i carry = _mm_set1_epi8(char(data[0]));
  const __m128i bias = _mm_set1_epi8(char(0x80));
  for (; i + 16 <= size; i += 16) {
    __m128i v = _mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i)), bias);
    v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
    v = _mm_add_epi8(v, carry);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(data + i), v);
    __m128i last = _mm_unpackhi_epi8(v, v);  // byte 15 -> word 7 -> every byte
    last = _mm_shufflehi_epi16(last, 0xFF);
    carry = _mm_unpackhi_epi64(last, last);
  }
#endif
  for (; i < size; ++i) data[i] = uint8_t(data[i - 1] + data[i] - 128);
}

void interleaveZipHalves(const uint8_t* split, size_t size, uint8_t* out) {
  const uint8_t* even = split;
  const uint8_t* odd = split + (size + 1) / 2;
  size_t i = 0, o = 0;
#ifdef __SSE2__
  for (; o + 32 <= size; i += 16, o += 32) {
    const __m128i e = _mm_loadu_si128(reinterpret_cast<const __m128i*>(even + i));
    const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(odd + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + o), _mm_unpacklo_epi8(e, d));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + o + 16), _mm_unpackhi_epi8(e, d));
  }
#endif
  for (; o + 1 < size; ++i, o += 2) {
    out[o] = even[i];
    out[o + 1] = odd[i];
  }
  if (o < size) out[o] = even[i];
}

void splitZipHalves(const uint8_t* bytes, size_t size, uint8_t* split) {
  uint8_t* even = split;
  uint8_t* odd = split + (size + 1) / 2;
  for (size_t i = 0; 2 * i < size; ++i) {
    even[i] = bytes[2 * i];
    if (2 * i + 1 < size) odd[i] = bytes[2 * i + 1];
  }
}

void applyZipPredictor(uint8_t* data, size_t size) {
  for (size_t i = size; i-- > 1;) data[i] = uint8_t(data[i] - data[i - 1] + 128);
}

}  // namespace pf
