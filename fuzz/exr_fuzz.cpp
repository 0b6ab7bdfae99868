// Fuzz target: the EXR readers through ExrFile: the header check, OpenImageIO's header and
// pixel readers, and the OpenEXRCore + libdeflate fast path (scanline none/zips/zip parts;
// the fallback to OpenImageIO on any failure). Every channel of every part is read in
// strips of 7 rows, as comp, sheet and diff read them.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/exr_header_check.h"
#include "io/exr_reader.h"

namespace {

void readEverything(const std::string& path) {
  std::unique_ptr<pf::ExrFile> file = pf::ExrFile::open(path);
  std::map<int, std::vector<const pf::ChannelInfo*>> byPart;
  for (const pf::LayerInfo& layer : file->layers())
    for (const pf::ChannelInfo& channel : layer.channels) byPart[channel.part].push_back(&channel);
  std::vector<float> out;
  for (const auto& [part, channels] : byPart) {
    const int height = file->parts()[size_t(part)].dataWindow.height();
    for (int y = 0; y < height; y += 7)
      file->readChannels(channels, y, std::min(height, y + 7), out);
  }
  (void)file->fallbackNotes();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool once = [] {
    // Small budgets keep each run fast; one thread keeps runs reproducible.
    setenv("PASSFORGE_LIMIT_IMAGE_MEMORY", "0.0625", 1);
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", 1);
    return true;
  }();
  (void)once;
  PF_FUZZ_GUARD("exr_fuzz", true,
                (void)pf::checkExrBytes("fuzz.exr", data, size, pf::maxImageMemoryBytes()));
  const std::string path = pf::fuzz::writeScratch("fuzz.exr", data, size);
  PF_FUZZ_GUARD("exr_fuzz", true, readEverything(path));
  return 0;
}
