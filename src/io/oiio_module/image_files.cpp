// ImageReader and ImageWriter over OIIO's ImageInput and ImageOutput.
#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "io/oiio_module/module_parts.h"

namespace pf::oiio {

OIIO::ImageSpec toSpec(const ImageLayout& layout) {
  OIIO::ImageSpec spec;
  spec.x = layout.x;
  spec.y = layout.y;
  spec.width = layout.width;
  spec.height = layout.height;
  spec.full_x = layout.fullX;
  spec.full_y = layout.fullY;
  spec.full_width = layout.fullWidth;
  spec.full_height = layout.fullHeight;
  spec.tile_width = layout.tileWidth;
  spec.tile_height = layout.tileHeight;
  spec.nchannels = int(layout.channelNames.size());
  spec.channelnames = layout.channelNames;
  spec.channelformats = layout.channelFormats;
  spec.format = layout.format;
  spec.alpha_channel = layout.alphaChannel;
  spec.z_channel = layout.zChannel;
  spec.deep = layout.deep;
  for (const OIIO::ParamValue& value : layout.extraAttributes)
    spec.extra_attribs.add_or_replace(value);
  for (const OIIO::ParamValue& value : layout.attributes)
    spec.attribute(value.name(), value.type(), value.data());
  return spec;
}

ImageLayout fromSpec(const OIIO::ImageSpec& spec) {
  ImageLayout layout;
  layout.x = spec.x;
  layout.y = spec.y;
  layout.width = spec.width;
  layout.height = spec.height;
  layout.fullX = spec.full_x;
  layout.fullY = spec.full_y;
  layout.fullWidth = spec.full_width;
  layout.fullHeight = spec.full_height;
  layout.tileWidth = spec.tile_width;
  layout.tileHeight = spec.tile_height;
  layout.channelNames = spec.channelnames;
  for (int c = 0; c < spec.nchannels; ++c) layout.channelFormats.push_back(spec.channelformat(c));
  layout.format = spec.format;
  layout.alphaChannel = spec.alpha_channel;
  layout.zChannel = spec.z_channel;
  layout.deep = spec.deep;
  layout.attributes = spec.extra_attribs;
  return layout;
}

namespace {

class OiioImageReader final : public ImageReader {
 public:
  // Right after open(): the first subimage's spec says how many there are.
  explicit OiioImageReader(std::unique_ptr<OIIO::ImageInput> in)
      : in_(std::move(in)),
        subimages_(std::max(1, in_->spec().get_int_attribute("oiio:subimages", 1))) {}

  int subimageCount() const override { return subimages_; }
  bool seek(int subimage, ImageLayout& layout) override {
    if (!in_->seek_subimage(subimage, 0)) return false;
    layout = fromSpec(in_->spec());
    return true;
  }
  bool readScanlines(int subimage, int y0, int y1, int chBegin, int chEnd, float* out) override {
    return in_->read_scanlines(subimage, 0, y0, y1, 0, chBegin, chEnd, OIIO::TypeFloat, out);
  }
  bool readTiles(int subimage, int x0, int x1, int y0, int y1, int chBegin, int chEnd,
                 float* out) override {
    return in_->read_tiles(subimage, 0, x0, x1, y0, y1, 0, 1, chBegin, chEnd, OIIO::TypeFloat, out);
  }
  bool readImage(int chBegin, int chEnd, float* out, std::ptrdiff_t xstride) override {
    return in_->read_image(0, 0, chBegin, chEnd, OIIO::TypeFloat, out, xstride);
  }
  bool hasError() const override { return in_->has_error(); }
  std::string error() override { return in_->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageInput> in_;
  int subimages_;
};

class OiioImageWriter final : public ImageWriter {
 public:
  explicit OiioImageWriter(std::unique_ptr<OIIO::ImageOutput> out) : out_(std::move(out)) {}

  bool supportsMultiImage() const override { return out_->supports("multiimage"); }
  bool open(const std::string& path, const std::vector<ImageLayout>& subimages) override {
    std::vector<OIIO::ImageSpec> specs;
    for (const ImageLayout& layout : subimages) specs.push_back(toSpec(layout));
    if (specs.size() == 1) return out_->open(path, specs.front());
    return out_->open(path, int(specs.size()), specs.data());
  }
  bool appendSubimage(const std::string& path, const ImageLayout& layout) override {
    return out_->open(path, toSpec(layout), OIIO::ImageOutput::AppendSubimage);
  }
  bool writeScanlines(int y0, int y1, OIIO::TypeDesc format, const void* data) override {
    return out_->write_scanlines(y0, y1, 0, format, data);
  }
  bool writeImage(OIIO::TypeDesc format, const void* data, std::ptrdiff_t xstride) override {
    return out_->write_image(format, data, xstride);
  }
  bool close() override { return out_->close(); }
  bool hasError() const override { return out_->has_error(); }
  std::string error() override { return out_->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageOutput> out_;
};

}  // namespace

std::unique_ptr<ImageReader> openImageReader(const std::string& path, const std::string& format,
                                             std::string& error) {
  auto in = OIIO::ImageInput::create(format.empty() ? path : format);
  if (!in) {
    error = OIIO::geterror();
    return nullptr;
  }
  OIIO::ImageSpec spec;
  if (!in->open(path, spec)) {
    error = in->geterror();
    return nullptr;
  }
  return std::make_unique<OiioImageReader>(std::move(in));
}

std::unique_ptr<ImageWriter> createImageWriter(const std::string& formatOrPath,
                                               std::string& error) {
  auto out = OIIO::ImageOutput::create(formatOrPath);
  if (!out) {
    error = OIIO::geterror();
    return nullptr;
  }
  return std::make_unique<OiioImageWriter>(std::move(out));
}

}  // namespace pf::oiio
