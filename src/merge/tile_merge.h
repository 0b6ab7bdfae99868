// Tiles of one frame (render --tile I/N) checked to belong together and to cover the frame
// exactly once, then assembled into the frame a single process would have written.
#pragma once

#include <string>
#include <vector>

#include "core/box2i.h"
#include "io/exr_writer.h"
#include "io/image_types.h"

namespace pf {

// Band I of N of a frame `height` rows high: rows [I*H/N, (I+1)*H/N), full width. Throws
// InputError for I outside 0..N-1 or more bands than rows.
Box2i tileBand(int index, int count, int width, int height);

// "I/N" as typed after --tile: both whole numbers, 0 <= I < N. Throws InputError.
void parseTileSpec(const std::string& text, int& index, int& count);

// The metadata every tile of a frame must share (name -> what it means in messages).
const std::vector<std::pair<std::string, std::string>>& tileIdentityKeys();

// Reads `tiles` (each a render --tile EXR), checks them, and returns the whole frame with
// the tiles' metadata (passforge/tile removed, passforge/nonFinite and
// passforge/renderSeconds summed). Throws InputError naming the file and its region for a
// foreign, overlapping or missing tile (exit 2), RuntimeError for unreadable files.
// `writeOptions` receives the tiles' EXR layout (writeOptionsOf).
RenderImage mergeTiles(const std::vector<std::string>& tiles, ExrWriteOptions& writeOptions);

}  // namespace pf
