// The byte transform OpenEXR's ZIP/ZIPS compression wraps around deflate (OpenEXR file
// layout, "ZIP compression"): the writer splits a chunk's bytes into its even and odd
// bytes, one half after the other, then stores each byte as the difference to the
// previous one plus 128. These undo it (with SSE2 where the compiler targets it) and do it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace pf {

// In place: data[i] = data[i - 1] + data[i] - 128 for i >= 1.
void undoZipPredictor(uint8_t* data, size_t size);

// out[2i] = split[i], out[2i + 1] = split[(size + 1) / 2 + i].
void interleaveZipHalves(const uint8_t* split, size_t size, uint8_t* out);

// The writer's side: split[i] = bytes[2i], split[(size + 1) / 2 + i] = bytes[2i + 1].
void splitZipHalves(const uint8_t* bytes, size_t size, uint8_t* split);

// In place: data[i] = data[i] - data[i - 1] + 128 for i >= 1 (using the original values).
void applyZipPredictor(uint8_t* data, size_t size);

}  // namespace pf
