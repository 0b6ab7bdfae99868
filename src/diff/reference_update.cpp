// `passforge diff --update`: accepts the new render as the reference.
#include "diff/reference_update.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/atomic_output.h"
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
  AtomicOutput output(referencePath, ".exr");
  fs::copy_file(newPath, output.tempPath(), fs::copy_options::overwrite_existing, ec);
  if (ec) {
    output.discard();
    throw RuntimeError(fmt::format("cannot copy '{}' over the reference '{}': {}", newPath,
                                   referencePath, ec.message()));
  }
  output.commit();
}

}  // namespace pf
