// A luminance/chroma EXR read through Imf::RgbaInputFile: header attributes as PartInfo,
// pixels decoded once as float RGBA and handed out by rows.
#include "io/exr_yc_file.h"

#include <ImfAttribute.h>
#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <fmt/core.h>

#include <cstring>
#include <mutex>

#include "core/error.h"
#include "io/exr_compression.h"
#include "io/layer_class.h"

namespace pf {
namespace {

const char* compressionName(Imf::Compression c) {
  const ExrCompression* known = exrCompressionNumbered(int(c));
  return known ? known->name : "unknown";
}

Box2i boxOf(const Imath::Box2i& b) {
  return {b.min.x, b.min.y, b.max.x + 1, b.max.y + 1};
}

// String, int, float and 4x4 matrix attributes; the others (chromaticities, vectors, boxes)
// are not carried over.
ImageMetadata metadataOf(const Imf::Header& header) {
  ImageMetadata meta;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string name = it.name();
    if (name == "channels" || name == "compression" || name == "dataWindow" ||
        name == "displayWindow" || name == "lineOrder")
      continue;
    const Imf::Attribute& a = it.attribute();
    if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a))
      meta.strings[name] = s->value();
    else if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a))
      meta.ints[name] = i->value();
    else if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a))
      meta.floats[name] = f->value();
    else if (auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a)) {
      Mat4 matrix;
      std::memcpy(matrix.getValue(), m->value().getValue(), sizeof(float) * 16);
      meta.matrices[name] = matrix;
    }
  }
  return meta;
}

class LuminanceChromaExr final : public ExrFile {
 public:
  LuminanceChromaExr(std::string path, const std::string& prefix)
      : path_(std::move(path)), prefix_(prefix) {
    try {
      Imf::RgbaInputFile in(path_.c_str(), layerName());
      const Imf::Header& header = in.header();
      PartInfo part;
      if (header.hasName()) part.name = header.name();
      if (header.hasView()) part.view = header.view();
      part.compression = compressionName(header.compression());
      part.dataWindow = boxOf(header.dataWindow());
      part.displayWindow = boxOf(header.displayWindow());
      part.metadata = metadataOf(header);
      parts_.push_back(std::move(part));
      hasAlpha_ = (in.channels() & Imf::WRITE_A) != 0;
    } catch (const std::exception& e) {
      throw RuntimeError(fmt::format("cannot open EXR '{}': {}", path_, e.what()));
    }
    LayerInfo layer;
    layer.name = prefix_.empty() ? "beauty" : layerName();
    layer.view = parts_[0].view;
    if (!layer.view.empty()) views_.push_back(layer.view);
    layer.passClass = prefix_.empty() ? PassClass::Beauty : guessPassClass(layer.name);
    layer.dataWindow = parts_[0].dataWindow;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < (hasAlpha_ ? 4 : 3); ++c)
      layer.channels.push_back({prefix_ + names[c], names[c], PixelType::Half, 0, c});
    layers_.push_back(std::move(layer));
  }

  const std::string& path() const override { return path_; }
  const std::vector<PartInfo>& parts() const override { return parts_; }
  const std::vector<LayerInfo>& layers() const override { return layers_; }
  const LayerInfo* findLayer(const std::string& name) const override {
    return name == layers_[0].name ? &layers_[0] : nullptr;
  }
  const LayerInfo* findLayer(const std::string& name, const std::string& view) const override {
    return view.empty() || view == layers_[0].view ? findLayer(name) : nullptr;
  }
  const std::vector<std::string>& views() const override { return views_; }
  std::vector<std::string> fallbackNotes() const override {
    return {"part 0: a luminance/chroma image, read through Imf::RgbaInputFile"};
  }

  void readChannels(const std::vector<const ChannelInfo*>& channels, int y0, int y1,
                    std::vector<float>& out) const override {
    const Box2i& window = parts_[0].dataWindow;
    for (const ChannelInfo* c : channels)
      if (!c || c->part != 0 || c->indexInPart < 0 || c->indexInPart >= (hasAlpha_ ? 4 : 3))
        throw RuntimeError(
            fmt::format("EXR '{}' has no channel '{}'", path_, c ? c->fullName : "<null>"));
    if (y0 < 0 || y1 > window.height() || y0 > y1)
      throw RuntimeError(fmt::format("EXR '{}': rows {}-{} are outside the data window (0-{})",
                                     path_, y0, y1, window.height()));
    decode();
    const size_t n = channels.size(), width = size_t(window.width());
    out.resize(width * size_t(y1 - y0) * n);
    for (size_t p = 0; p < width * size_t(y1 - y0); ++p) {
      const float* src = &rgba_[(size_t(y0) * width + p) * 4];
      for (size_t k = 0; k < n; ++k) out[p * n + k] = src[channels[k]->indexInPart];
    }
  }

 private:
  std::string layerName() const {
    return prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1);
  }

  // The whole image at once: RgbaInputFile filters chroma across rows, and the header check
  // bounded the size.
  void decode() const {
    std::lock_guard<std::mutex> lock(decodeMutex_);
    if (decoded_) return;
    const Box2i& w = parts_[0].dataWindow;
    const size_t width = size_t(w.width()), height = size_t(w.height());
    try {
      Imf::RgbaInputFile in(path_.c_str(), layerName());
      std::vector<Imf::Rgba> pixels(width * height);
      // The frame buffer is addressed by absolute pixel coordinates.
      in.setFrameBuffer(pixels.data() - ptrdiff_t(w.minX) - ptrdiff_t(w.minY) * ptrdiff_t(width), 1,
                        width);
      in.readPixels(w.minY, w.maxY - 1);
      rgba_.resize(width * height * 4);
      for (size_t i = 0; i < pixels.size(); ++i) {
        rgba_[i * 4 + 0] = pixels[i].r;
        rgba_[i * 4 + 1] = pixels[i].g;
        rgba_[i * 4 + 2] = pixels[i].b;
        rgba_[i * 4 + 3] = pixels[i].a;
      }
    } catch (const std::exception& e) {
      throw RuntimeError(fmt::format("cannot read pixels of EXR '{}': {}", path_, e.what()));
    }
    decoded_ = true;
  }

  std::string path_, prefix_;
  bool hasAlpha_ = false;
  std::vector<PartInfo> parts_;
  std::vector<LayerInfo> layers_;
  std::vector<std::string> views_;
  mutable std::mutex decodeMutex_;
  mutable bool decoded_ = false;
  mutable std::vector<float> rgba_;
};

}  // namespace

std::unique_ptr<ExrFile> openLuminanceChromaExr(const std::string& path,
                                                const std::string& layerPrefix) {
  return std::make_unique<LuminanceChromaExr>(path, layerPrefix);
}

}  // namespace pf
