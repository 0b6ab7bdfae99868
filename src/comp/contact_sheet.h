// `passforge sheet`: one labeled thumbnail per layer of an EXR, the first thing to look at.
// Lighting passes go through the OCIO display/view; data and utility passes are remapped
// from their value range, which the label states; id passes get one color per id.
#pragma once

#include <string>
#include <vector>

namespace pf {

struct SheetOptions {
  std::string input;
  std::string output;         // .png, .jpg or .tif
  std::string display, view;  // "" = the config's defaults
  std::string colorConfig;    // OCIO config; "" = $OCIO, else the bundled one
  int tileWidth = 320;        // thumbnails are at most this wide (never enlarged)
  int columns = 0;            // 0 = up to 4
  int bits = 8;
  int threads = 0;  // 0 = every core
  bool progress = false;  // rows read, on stderr (core/progress.h)
};

struct SheetTile {
  std::string layer;
  std::string caption;                      // the second label line, e.g. "data | Z [0.5, 12]"
  int x = 0, y = 0, width = 0, height = 0;  // the thumbnail's place on the sheet
};

struct SheetReport {
  int width = 0, height = 0;  // of the sheet
  int layers = 0;
  bool labeled = true;  // false when no font could be loaded (the sheet has no text)
  std::vector<SheetTile> tiles;
  std::vector<std::string> fastPathNotes;  // reads that left the EXR fast path (--verbose)
};

// InputError (exit 2) for an unreadable input or a bad output name; RuntimeError (exit 1)
// when writing fails. No partial output file either way.
SheetReport runSheet(const SheetOptions& options);

}  // namespace pf
