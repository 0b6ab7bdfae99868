// passforge info FILE.exr [--json]: parts, layers, channels and metadata of an EXR.
#include <fmt/core.h>

#include <memory>
#include <string>

#include "cmd/command.h"
#include "core/printable_text.h"
#include "io/exr_describe.h"

namespace pf {

namespace {
struct InfoOptions {
  std::string file;
  bool json = false;
};
}  // namespace

CommandAction setupInfoCommand(CLI::App& sub) {
  auto options = std::make_shared<InfoOptions>();
  sub.add_option("file", options->file, "OpenEXR file (single- or multi-part, any writer)")
      ->required();
  sub.add_flag("--json", options->json,
               "Print one JSON object {\"file\", \"parts\", \"layers\"} instead of text "
               "(schema: docs/exr-layout.md)");
  sub.footer(
      "Lists every part (name, compression, data and display window, tiled or scanline), every\n"
      "layer (channels grouped by the name before the last dot; bare R,G,B,A is 'beauty')\n"
      "with its pass class and per-channel pixel type, and all header attributes (matrices as\n"
      "16 numbers, row by row). Pass classes come from the passforge/passes attribute, else\n"
      "they are guessed from the layer name.\n"
      "Exit codes: 0 success, 2 missing, unreadable or non-EXR file.");

  return [options] {
    nlohmann::json description = describeExrFile(options->file);
    if (options->json)
      // Header strings of older tools may be Latin-1: invalid UTF-8 bytes print as U+FFFD.
      fmt::print("{}\n", description.dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
    else
      fmt::print("{}", printableLines(formatExrDescription(description)));
    return 0;
  };
}

}  // namespace pf
