// Reads multilayer EXRs: parts and channels from the header (OpenEXRCore's, described as
// OpenImageIO would, exr_core/exr_core_header.h; OIIO's own when Core cannot parse it),
// layers grouped by the last dot, and strips of chosen channels as float (scanline
// zip/none parts through the faster ExrCoreScanlines, the rest through an OIIO ImageInput
// opened on first need). Layout rules: docs/exr-layout.md.
#include "io/exr_reader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "core/error.h"
#include "io/exr_core/exr_core_scanlines.h"
#include "io/exr_core/fast_path.h"
#include "io/exr_header_check.h"
#include "io/exr_oiio_header.h"
#include "io/exr_window_read.h"
#include "io/exr_yc_file.h"
#include "io/layer_class.h"
#include "io/oiio_loader.h"
#include "passes/pass_manifest.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBeautyLayerName = "beauty";

struct PassEntry {
  size_t order = 0;
  PassClass passClass = PassClass::Lighting;
  std::vector<std::string> channels;
};

// The writer's `passforge/passes` attribute, from the first part that has one. A malformed
// one is ignored as a whole (passes/pass_manifest.h): the classes are then guessed.
std::map<std::string, PassEntry> readPassesAttribute(const std::vector<PartInfo>& parts) {
  std::map<std::string, PassEntry> entries;
  for (const PartInfo& part : parts) {
    auto it = part.metadata.strings.find(kPassManifestAttribute);
    if (it == part.metadata.strings.end()) continue;
    try {
      for (PassManifestEntry& e : readPassManifest(it->second).entries)
        entries.emplace(e.name, PassEntry{entries.size(), e.passClass, std::move(e.channels)});
    } catch (const InputError&) {
      entries.clear();
    }
    return entries;
  }
  return entries;
}

size_t indexIn(const std::vector<std::string>& names, const std::string& name) {
  return size_t(std::find(names.begin(), names.end(), name) - names.begin());
}

std::unique_ptr<oiio::ImageReader> openInput(const std::string& path) {
  std::string error;
  std::unique_ptr<oiio::ImageReader> in = oiioLibrary().openReader(path, "openexr", error);
  if (!in) throw RuntimeError(fmt::format("cannot open EXR '{}': {}", path, error));
  return in;
}

class ExrFileImpl final : public ExrFile {
 public:
  // `in` is the ImageInput that parsed the header, or null when OpenEXRCore did.
  ExrFileImpl(std::string path, std::unique_ptr<ExrCoreScanlines> core,
              std::vector<ExrPartHeader> headers, std::unique_ptr<oiio::ImageReader> in)
      : path_(std::move(path)), core_(std::move(core)), headers_(std::move(headers)) {
    for (size_t p = 0; p < headers_.size(); ++p) {
      if (headers_[p].deep)
        throw RuntimeError(
            fmt::format("EXR '{}': part {} is deep, which passforge does not read", path_, p));
      parts_.push_back(headers_[p].info);
    }
    buildLayers();
    if (in) {
      ++inputsOpened_;
      idleInputs_.push_back(std::move(in));
    }
  }

  const std::string& path() const override { return path_; }
  const std::vector<PartInfo>& parts() const override { return parts_; }
  const std::vector<LayerInfo>& layers() const override { return layers_; }
  const LayerInfo* findLayer(const std::string& name) const override {
    for (const LayerInfo& layer : layers_)
      if (layer.name == name && layer.view == defaultView_) return &layer;
    for (const LayerInfo& layer : layers_)
      if (layer.name == name && layer.view.empty()) return &layer;
    return nullptr;
  }
  const LayerInfo* findLayer(const std::string& name, const std::string& view) const override {
    if (view.empty()) return findLayer(name);
    for (const LayerInfo& layer : layers_)
      if (layer.name == name && layer.view == view) return &layer;
    return nullptr;
  }
  const std::vector<std::string>& views() const override { return views_; }

  void readChannels(const std::vector<const ChannelInfo*>& channels, int y0, int y1,
                    std::vector<float>& out) const override;

  std::string storageLayout(int part) const override {
    return core_ ? core_->storageLayout(part) : "";
  }
  bool storedChunks(int part, int y0, int y1, std::vector<uint64_t>& sizes,
                    std::vector<uint8_t>* bytes) const override {
    std::string why;  // a chunk that cannot be read is decoded, and reported, by readChannels
    return core_ && core_->storedChunks(part, y0, y1, sizes, bytes, why);
  }

  std::vector<std::string> fallbackNotes() const override {
    std::lock_guard<std::mutex> lock(notesMutex_);
    return std::vector<std::string>(notes_.begin(), notes_.end());
  }
  void noteFallback(const std::string& note) const {
    std::lock_guard<std::mutex> lock(notesMutex_);
    notes_.insert(note);
  }

  int imageInputsOpened() const override {
    std::lock_guard<std::mutex> lock(inputsMutex_);
    return inputsOpened_;
  }

 private:
  void buildLayers();
  // Reads rows [y0, y1) of channels [chBegin, chEnd) of one part into `buffer`.
  void readPartRows(oiio::ImageReader& in, int part, int chBegin, int chEnd, int y0, int y1,
                    std::vector<float>& buffer) const;

  // One ImageInput per concurrent readChannels call: OIIO serializes calls on one input.
  std::unique_ptr<oiio::ImageReader> takeInput() const;
  void returnInput(std::unique_ptr<oiio::ImageReader> in) const;

  std::string path_;
  std::unique_ptr<ExrCoreScanlines> core_;  // null when OpenEXRCore cannot read the header
  std::vector<ExrPartHeader> headers_;      // channels (in OIIO's order) and tiling per part
  std::vector<PartInfo> parts_;
  std::vector<LayerInfo> layers_;
  std::vector<std::string> views_;
  std::string defaultView_;
  mutable std::mutex inputsMutex_;
  mutable std::vector<std::unique_ptr<oiio::ImageReader>> idleInputs_;
  mutable int inputsOpened_ = 0;
  mutable std::mutex notesMutex_;
  mutable std::set<std::string> notes_;  // sorted and once each, whichever thread saw it first
};

// The `multiView` attribute of a part (a string array), or null.
const std::vector<std::string>* multiViewOf(const PartInfo& part) {
  auto it = part.otherAttributes.find("multiView");
  if (it == part.otherAttributes.end() || !it->second.exact || it->second.exact->strings.empty())
    return nullptr;
  return &it->second.exact->strings;
}

// `name` without its dot-separated component equal to `view` ("rgba.left" -> "rgba").
std::string withoutView(const std::string& name, const std::string& view) {
  if (view.empty()) return name;
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t dot = name.find('.', start);
    parts.push_back(name.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  std::string out;
  for (const std::string& p : parts)
    if (p != view) out += (out.empty() ? "" : ".") + p;
  return out.empty() ? name : out;
}

void ExrFileImpl::buildLayers() {
  // Views: the `multiView` list (its first entry is the default view), then any part `view`.
  for (const PartInfo& part : parts_)
    if (const std::vector<std::string>* mv = multiViewOf(part)) {
      views_ = *mv;
      break;
    }
  for (const PartInfo& part : parts_)
    if (!part.view.empty() && std::find(views_.begin(), views_.end(), part.view) == views_.end())
      views_.push_back(part.view);
  defaultView_ = views_.empty() ? "" : views_.front();

  std::map<std::pair<std::string, std::string>, size_t> byKey;  // (view, name) -> layer
  std::map<std::string, size_t> firstPartOfView;
  for (size_t p = 0; p < headers_.size(); ++p) {
    const ExrPartHeader& layout = headers_[p];
    const PartInfo& part = parts_[p];
    const std::vector<std::string>* multiView = multiViewOf(part);
    for (int c = 0; c < int(layout.channelNames.size()); ++c) {
      const std::string& fullName = layout.channelNames[c];
      const size_t dot = fullName.rfind('.');
      std::string view = part.view;
      std::string name = fullName;  // the channel name without its view component
      if (dot != std::string::npos) {
        // The view is the second-to-last component (ImfMultiView.h).
        const size_t before = fullName.rfind('.', dot - 1);
        const size_t from = before == std::string::npos || dot == 0 ? 0 : before + 1;
        const std::string penultimate = fullName.substr(from, dot - from);
        const bool named = multiView ? std::find(multiView->begin(), multiView->end(),
                                                 penultimate) != multiView->end()
                                     : !view.empty() && penultimate == view;
        if (named) {
          view = penultimate;
          name = fullName.substr(0, from) + fullName.substr(dot + 1);
        } else if (multiView) {
          // OpenEXR counts "diffuse.R" in no view; Nuke writes the default view's layers so.
          view = multiView->front();
        }
      } else if (multiView) {
        view = multiView->front();  // bare channels belong to the default view
      }
      firstPartOfView.emplace(view, p);
      const size_t nameDot = name.rfind('.');
      const bool bare = nameDot == std::string::npos;
      std::string layerName;
      if (!bare)
        layerName = name.substr(0, nameDot);
      else if (firstPartOfView[view] == p)
        layerName = kBeautyLayerName;
      else
        layerName = part.name.empty() ? fmt::format("part{}", p) : withoutView(part.name, view);

      auto [it, added] = byKey.emplace(std::pair{view, layerName}, layers_.size());
      if (added) {
        LayerInfo layer;
        layer.name = layerName;
        layer.view = view;
        layer.passClass =
            bare && layerName == kBeautyLayerName ? PassClass::Beauty : guessPassClass(layerName);
        layers_.push_back(std::move(layer));
      }
      ChannelInfo channel;
      channel.fullName = fullName;
      channel.shortName = bare ? name : name.substr(nameDot + 1);
      channel.type = layout.channelTypes[c];
      channel.part = int(p);
      channel.indexInPart = c;
      LayerInfo& layer = layers_[it->second];
      layer.dataWindow = unite(layer.dataWindow, part.dataWindow);
      layer.channels.push_back(std::move(channel));
    }
  }

  // A multi-view file lists its layers view by view, each view's beauty first (the channel
  // list is sorted by name: "right.R" comes after "diffuse.right.R").
  if (!views_.empty()) {
    auto rank = [&](const LayerInfo& l) {
      const size_t view = size_t(std::find(views_.begin(), views_.end(), l.view) - views_.begin());
      return 2 * view + (l.name == kBeautyLayerName && l.passClass == PassClass::Beauty ? 0 : 1);
    };
    std::stable_sort(layers_.begin(), layers_.end(),
                     [&](const LayerInfo& a, const LayerInfo& b) { return rank(a) < rank(b); });
  }

  // A passforge file says what each layer is and in which order it was written.
  const std::map<std::string, PassEntry> passes = readPassesAttribute(parts_);
  if (passes.empty()) return;
  auto entryOf = [&](const LayerInfo& layer) -> const PassEntry* {
    auto it = passes.find(layer.name);
    if (it != passes.end()) return &it->second;
    if (layer.passClass == PassClass::Beauty)  // the writer's beauty layer may not be "beauty"
      for (const auto& [name, entry] : passes)
        if (entry.passClass == PassClass::Beauty) return &entry;
    return nullptr;
  };
  for (LayerInfo& layer : layers_) {
    const PassEntry* entry = entryOf(layer);
    if (!entry) continue;
    layer.passClass = entry->passClass;
    std::stable_sort(layer.channels.begin(), layer.channels.end(),
                     [&](const ChannelInfo& a, const ChannelInfo& b) {
                       return indexIn(entry->channels, a.shortName) <
                              indexIn(entry->channels, b.shortName);
                     });
  }
  std::stable_sort(layers_.begin(), layers_.end(), [&](const LayerInfo& a, const LayerInfo& b) {
    const PassEntry* ea = entryOf(a);
    const PassEntry* eb = entryOf(b);
    return (ea ? ea->order : passes.size()) < (eb ? eb->order : passes.size());
  });
}

std::unique_ptr<oiio::ImageReader> ExrFileImpl::takeInput() const {
  {
    std::lock_guard<std::mutex> lock(inputsMutex_);
    if (!idleInputs_.empty()) {
      auto in = std::move(idleInputs_.back());
      idleInputs_.pop_back();
      return in;
    }
  }
  // None idle (the first fallback read, or all busy): open one, outside the lock.
  std::unique_ptr<oiio::ImageReader> in = openInput(path_);
  std::lock_guard<std::mutex> lock(inputsMutex_);
  ++inputsOpened_;
  return in;
}

void ExrFileImpl::returnInput(std::unique_ptr<oiio::ImageReader> in) const {
  std::lock_guard<std::mutex> lock(inputsMutex_);
  idleInputs_.push_back(std::move(in));
}

void ExrFileImpl::readPartRows(oiio::ImageReader& in, int part, int chBegin, int chEnd, int y0,
                               int y1, std::vector<float>& buffer) const {
  const PartInfo& info = parts_[part];
  const size_t span = size_t(chEnd - chBegin);
  const size_t rowValues = size_t(info.dataWindow.width()) * span;
  const int tileHeight = headers_[size_t(part)].tileHeight;
  bool ok = true;
  if (tileHeight == 0) {
    buffer.resize(rowValues * size_t(y1 - y0));
    ok = in.readScanlines(part, info.dataWindow.minY + y0, info.dataWindow.minY + y1, chBegin,
                          chEnd, buffer.data());
  } else {
    // Tiles must be read whole: cover [y0, y1) with tile rows, then drop the extra rows.
    const int t0 = y0 / tileHeight * tileHeight;
    const int t1 =
        std::min((y1 + tileHeight - 1) / tileHeight * tileHeight, info.dataWindow.height());
    std::vector<float> tiles(rowValues * size_t(t1 - t0));
    ok = in.readTiles(part, info.dataWindow.minX, info.dataWindow.maxX, info.dataWindow.minY + t0,
                      info.dataWindow.minY + t1, chBegin, chEnd, tiles.data());
    if (ok) {
      auto first = tiles.begin() + std::ptrdiff_t(rowValues * size_t(y0 - t0));
      buffer.assign(first, first + std::ptrdiff_t(rowValues * size_t(y1 - y0)));
    }
  }
  if (!ok || in.hasError()) {
    std::string error = in.error();
    throw RuntimeError(fmt::format("cannot read pixels of EXR '{}' (part {}, rows {}-{}): {}",
                                   path_, part, y0, y1,
                                   error.empty() ? "unknown OpenImageIO error" : error));
  }
}

void ExrFileImpl::readChannels(const std::vector<const ChannelInfo*>& channels, int y0, int y1,
                               std::vector<float>& out) const {
  // Output slots per part, so each part is read once per call.
  std::map<int, std::vector<size_t>> slotsByPart;
  const PartInfo* window = nullptr;
  for (size_t i = 0; i < channels.size(); ++i) {
    const ChannelInfo* channel = channels[i];
    if (!channel || channel->part < 0 || channel->part >= int(parts_.size()) ||
        channel->indexInPart < 0 ||
        channel->indexInPart >= int(headers_[size_t(channel->part)].channelNames.size()))
      throw RuntimeError(fmt::format("EXR '{}' has no channel '{}'", path_,
                                     channel ? channel->fullName : "<null>"));
    const PartInfo& part = parts_[channel->part];
    if (!window) window = &part;
    if (part.dataWindow != window->dataWindow)
      throw RuntimeError(fmt::format(
          "EXR '{}': channel '{}' lies in a part with another data window ({}x{} at ({}, {}) vs "
          "{}x{} at ({}, {}))",
          path_, channel->fullName, part.dataWindow.width(), part.dataWindow.height(),
          part.dataWindow.minX, part.dataWindow.minY, window->dataWindow.width(),
          window->dataWindow.height(), window->dataWindow.minX, window->dataWindow.minY));
    slotsByPart[channel->part].push_back(i);
  }
  out.clear();
  if (!window) return;
  if (y0 < 0 || y1 > window->dataWindow.height() || y0 > y1)
    throw RuntimeError(fmt::format("EXR '{}': rows {}-{} are outside the data window (0-{})", path_,
                                   y0, y1, window->dataWindow.height()));
  const size_t n = channels.size();
  const size_t pixels = size_t(window->dataWindow.width()) * size_t(y1 - y0);
  out.assign(pixels * n, 0.f);
  if (pixels == 0) return;

  std::unique_ptr<oiio::ImageReader> in;  // taken only for parts the fast path does not read
  std::vector<float> buffer;
  for (const auto& [part, slots] : slotsByPart) {
    if (core_) {
      std::vector<ChannelTarget> targets;
      for (size_t slot : slots) targets.push_back({channels[slot]->fullName, slot});
      std::string why;  // on failure OIIO rereads the rows and reports the error itself
      if (core_->handles(part, targets, why) &&
          core_->readRows(part, y0, y1, targets, n, out.data(), why))
        continue;
      noteFallback(fmt::format("part {}: {}", part, why));
    }
    if (!in) in = takeInput();
    // One read per part, covering the span of the channels asked for.
    int chBegin = channels[slots.front()]->indexInPart;
    int chEnd = chBegin + 1;
    for (size_t slot : slots) {
      chBegin = std::min(chBegin, channels[slot]->indexInPart);
      chEnd = std::max(chEnd, channels[slot]->indexInPart + 1);
    }
    const size_t span = size_t(chEnd - chBegin);
    std::vector<size_t> offsets;  // per slot, into a pixel of `buffer`
    for (size_t slot : slots) offsets.push_back(size_t(channels[slot]->indexInPart - chBegin));

    // On failure the input is dropped, not returned to the pool.
    readPartRows(*in, part, chBegin, chEnd, y0, y1, buffer);
    bool identity = span == n && slots.size() == n;
    for (size_t i = 0; identity && i < n; ++i) identity = slots[i] == i && offsets[i] == i;
    if (identity) {
      out.swap(buffer);  // already interleaved in the requested order
      continue;
    }
    for (size_t p = 0; p < pixels; ++p) {
      const float* src = &buffer[p * span];
      float* dst = &out[p * n];
      for (size_t k = 0; k < slots.size(); ++k) dst[slots[k]] = src[offsets[k]];
    }
  }
  if (in) returnInput(std::move(in));
}

}  // namespace

std::string layerLabel(const std::string& name, const std::string& view) {
  return view.empty() ? name : fmt::format("{} ({})", name, view);
}

std::string layerLabel(const LayerInfo& layer) {
  return layerLabel(layer.name, layer.view);
}

std::vector<std::string> describeReadFallbacks(const ExrFile& file) {
  std::vector<std::string> lines;
  for (const std::string& note : file.fallbackNotes())
    lines.push_back(fmt::format("read '{}' through OpenImageIO, not the fast path: {}",
                                file.path(), note));
  return lines;
}

std::unique_ptr<ExrFile> ExrFile::open(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw RuntimeError(fmt::format("cannot open EXR '{}': no such file", path));
  if (!fs::is_regular_file(path, ec))
    throw RuntimeError(fmt::format("cannot open EXR '{}': not a regular file", path));
  // Before OpenImageIO or OpenEXRCore allocate anything the header declares.
  const ExrHeaderSummary summary = checkExrFile(path, maxImageMemoryBytes());
  if (summary.luminanceChroma) return openLuminanceChromaExr(path, summary.luminanceChromaLayer);
  std::unique_ptr<ExrCoreScanlines> core =
      kExrCoreFastPath ? ExrCoreScanlines::open(path) : nullptr;
  std::vector<ExrPartHeader> headers;
  std::string why;
  if (core && core->readHeader(headers, why))  // no OpenImageIO unless a read needs it
    return std::make_unique<ExrFileImpl>(path, std::move(core), std::move(headers), nullptr);
  std::unique_ptr<oiio::ImageReader> in = openInput(path);
  headers = readOiioHeader(*in, path);
  auto file =
      std::make_unique<ExrFileImpl>(path, std::move(core), std::move(headers), std::move(in));
  if (kExrCoreFastPath)
    file->noteFallback(why.empty() ? "all parts: OpenEXRCore cannot parse the header"
                                   : "the header: " + why);
  return file;
}

}  // namespace pf
