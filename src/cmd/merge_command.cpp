// passforge merge: the tiles of one frame (render --tile I/N) -> the whole frame, bit for bit
// the EXR one process would have written.
#include <fmt/core.h>

#include <filesystem>

#include "cmd/command.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/printable_text.h"
#include "io/exr_writer.h"
#include "merge/tile_merge.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

struct MergeArgs {
  std::vector<std::string> tiles;
  std::string output;
  bool quiet = false;
};

int runMerge(const MergeArgs& args) {
  if (fs::path(args.output).extension() != ".exr")
    throw InputError("-o '" + args.output + "': the merged frame is an EXR (name it .exr)");
  std::error_code ec;
  for (const std::string& t : args.tiles)
    if (fs::equivalent(t, args.output, ec))
      throw InputError("-o '" + args.output + "' is one of the tiles; name another file");
  checkOutputPath(args.output);
  ExrWriteOptions writeOptions;
  RenderImage frame = mergeTiles(args.tiles, writeOptions);
  createOutputFolder(args.output);
  writeExr(args.output, frame, writeOptions);
  if (!args.quiet)
    fmt::print(
        "{}", printableLines(fmt::format(
                  "merged {} tiles into {} ({}x{}, {} layers)\n", args.tiles.size(), args.output,
                  frame.displayWindow.width(), frame.displayWindow.height(), frame.layers.size())));
  return 0;
}

}  // namespace

CommandAction setupMergeCommand(CLI::App& sub) {
  auto args = std::make_shared<MergeArgs>();
  sub.add_option("tiles", args->tiles, "The tiles of one frame (EXRs from render --tile I/N)")
      ->required();
  sub.add_option("-o,--output", args->output, "The merged frame (.exr)")->required();
  sub.add_flag("-q,--quiet", args->quiet, "No summary line");
  sub.footer(
      "Checks that the tiles belong together (the same scene hash, frame, passes and pixel\n"
      "types, samples, OCIO config and passforge version, from each tile's metadata) and\n"
      "cover the frame exactly once, then writes the frame: every pass and the metadata\n"
      "(but the timestamp and render time) bit-identical to the same frame rendered in one\n"
      "process (docs/farm.md).\n\n"
      "Example:\n"
      "  passforge render shot.json --frame 1001 --tile 0/2 -o t0.exr\n"
      "  passforge render shot.json --frame 1001 --tile 1/2 -o t1.exr\n"
      "  passforge merge t0.exr t1.exr -o shot.1001.exr\n"
      "Exit codes: 0 merged, 1 I/O failure, 2 a missing, unreadable or non-EXR tile, tiles\n"
      "that do not belong together or do not cover the frame (the message names the file\n"
      "and its rows), an output that cannot be written as asked.");
  return [args] { return runMerge(*args); };
}

}  // namespace pf
