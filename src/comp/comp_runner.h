// `passforge comp`: applies a recipe to a multilayer EXR strip by strip (bounded memory,
// multi-threaded) and writes an EXR or a display image.
#pragma once

#include <string>
#include <vector>

#include "core/progress.h"

namespace pf {

struct CompOptions {
  std::string input;
  std::string output;
  std::string recipeFile;          // "" = the input's passforge/recipe, else the built-in default
  // A recipe's JSON text instead of recipeFile (the Python module's dicts), named recipeName
  // in messages; its relative plate files resolve against the working directory.
  std::string recipeText, recipeName = "<recipe>";
  std::vector<std::string> gains;  // "PASS=STOPS" or "PASS=R,G,B", applied to layers as read
  std::string display, view;       // display outputs; "" = the config's defaults
  std::string colorConfig;         // OCIO config; "" = $OCIO, else the bundled one
  int bits = 0;                    // display outputs: 8 or 16; 0 = 8 (16 for TIFF)
  int threads = 0;                 // 0 = every core
  int stripRows = 0;               // 0 = chosen from the width, channel count and compression
  bool force = false;              // allow the output to replace one of the inputs
  bool progress = false;           // rows written, on stderr (core/progress.h)
  ProgressCallback onProgress = nullptr;  // also told the rows written
};

struct CompReport {
  int width = 0, height = 0;
  std::vector<std::string> channels;    // of the output
  std::vector<std::string> layersRead;  // "diffuse (R,G,B)", ...
  std::string recipeOrigin;
  int strips = 0;
  std::vector<std::string> fastPathNotes;  // reads and writes that left the EXR fast path
};

// InputError (exit 2) for a bad input file, recipe, gain or output name, and for an output
// that is one of the files read (the input or a recipe's plate) unless options.force;
// RuntimeError (exit 1) when writing fails. Either way no output file is left behind.
CompReport runComp(const CompOptions& options);

}  // namespace pf
