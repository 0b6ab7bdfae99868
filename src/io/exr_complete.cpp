// Whether an EXR on disk reads back whole.
#include "io/exr_complete.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/exr_reader.h"

namespace pf {

bool exrReadsBackComplete(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    std::unique_ptr<ExrFile> file = ExrFile::open(path);
    const std::vector<PartInfo>& parts = file->parts();
    for (size_t p = 0; p < parts.size(); ++p) {
      std::vector<const ChannelInfo*> channels;
      for (const LayerInfo& layer : file->layers())
        for (const ChannelInfo& c : layer.channels)
          if (c.part == static_cast<int>(p)) channels.push_back(&c);
      if (channels.empty()) continue;
      const int height = parts[p].dataWindow.height();
      std::vector<float> strip;
      constexpr int kStrip = 64;  // rows per read: bounded memory for any frame size
      for (int y = 0; y < height; y += kStrip)
        file->readChannels(channels, y, std::min(height, y + kStrip), strip);
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace pf
