// `passforge diff --update`: accepts the new render as the reference.
#include "diff/reference_update.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/error.h"
#include "io/exr_reader.h"

namespace pf {

namespace fs = std::filesystem;

bool referenceNeedsUpdate(const DiffResult& r, bool referenceExists) {
  if (!referenceExists || !r.readable) return true;
  const LayoutReport& l = r.layout;
  if (!l.sizeMatch || !l.missingLayers.empty() || !l.addedLayers.empty() ||
      !l.channelMismatches.empty() || !r.metadata.empty())
    return true;
  for (const LayerResult& layer : r.layers)
    if (layer.status == DiffStatus::Skipped || !layer.identical) return true;
  return false;
}

void checkWholeExr(const std::string& path) {
  const std::unique_ptr<ExrFile> file = ExrFile::open(path);
  if (file->layers().empty()) throw RuntimeError(fmt::format("'{}' has no layers", path));
  constexpr int kRows = 64;  // bounded memory whatever the file's size
  std::vector<float> rows;
  for (const LayerInfo& layer : file->layers())
    for (const ChannelInfo& channel : layer.channels) {
      const int height = file->parts()[size_t(channel.part)].dataWindow.height();
      for (int y = 0; y < height; y += kRows)
        file->readChannels({&channel}, y, std::min(y + kRows, height), rows);
    }
}

void copyOverReference(const std::string& newPath, const std::string& referencePath) {
  const fs::path target(referencePath);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const fs::path temp =
      target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), long(getpid()));
  fs::copy_file(newPath, temp, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw RuntimeError(fmt::format("cannot copy '{}' over the reference '{}': {}", newPath,
                                   referencePath, ec.message()));
  }
}

}  // namespace pf
