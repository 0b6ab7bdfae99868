// The TextureSystem and the preparation of texture cache files (ImageBuf, make_texture).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include "io/oiio_module/module_parts.h"

namespace pf::oiio {
namespace {

OIIO::TextureOpt::Wrap toOiio(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Periodic:
      return OIIO::TextureOpt::WrapPeriodic;
    case TextureWrap::Clamp:
      return OIIO::TextureOpt::WrapClamp;
    case TextureWrap::Black:
      return OIIO::TextureOpt::WrapBlack;
    case TextureWrap::Mirror:
      return OIIO::TextureOpt::WrapMirror;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

OIIO::TextureOpt::InterpMode toOiio(TextureFilter filter) {
  switch (filter) {
    case TextureFilter::SmartCubic:
      return OIIO::TextureOpt::InterpSmartBicubic;
    case TextureFilter::Bicubic:
      return OIIO::TextureOpt::InterpBicubic;
    case TextureFilter::Bilinear:
      return OIIO::TextureOpt::InterpBilinear;
    case TextureFilter::Closest:
      return OIIO::TextureOpt::InterpClosest;
  }
  return OIIO::TextureOpt::InterpSmartBicubic;
}

class OiioTextureSystem final : public TextureSystem {
 public:
  OiioTextureSystem() : system_(OIIO::TextureSystem::create(/*shared=*/false)) {
    system_->attribute("gray_to_rgb", 1);  // one-channel data textures read as gray
    system_->attribute("automip", 0);      // the cache files are mip-mapped already
  }
  ~OiioTextureSystem() override { OIIO::TextureSystem::destroy(system_); }

  void* handle(const std::string& file) override {
    OIIO::TextureSystem::TextureHandle* h = system_->get_texture_handle(OIIO::ustring(file));
    return h && system_->good(h) ? h : nullptr;
  }

  bool lookup(void* handle, TextureWrap wrap, TextureFilter filter, float s, float t, float dsdx,
              float dtdx, float dsdy, float dtdy, float rgba[4]) const override {
    OIIO::TextureOpt opt;
    opt.swrap = opt.twrap = toOiio(wrap);
    opt.interpmode = toOiio(filter);
    opt.fill = 1.f;  // a missing alpha channel reads as opaque
    auto* h = static_cast<OIIO::TextureSystem::TextureHandle*>(handle);
    if (system_->texture(h, system_->get_perthread_info(), opt, s, t, dsdx, dtdx, dsdy, dtdy, 4,
                         rgba))
      return true;
    (void)system_->geterror();  // the file was opened by handle(); keep the error queue empty
    return false;
  }

  std::string error() const override { return system_->geterror(); }

 private:
  OIIO::TextureSystem* system_;
};

// The image as RGBA float (gray replicated, alpha 1 when absent).
OIIO::ImageBuf toRgba(const OIIO::ImageBuf& src) {
  const int n = src.nchannels();
  std::vector<int> order;
  if (n == 1)
    order = {0, 0, 0, -1};
  else if (n == 2)
    order = {0, 0, 0, 1};
  else if (n == 3)
    order = {0, 1, 2, -1};
  else
    order = {0, 1, 2, 3};
  const float values[4] = {0.f, 0.f, 0.f, 1.f};
  const std::string names[4] = {"R", "G", "B", "A"};
  OIIO::ImageBuf rgba = OIIO::ImageBufAlgo::channels(src, 4, order, values, names);
  rgba.specmod().alpha_channel = 3;
  return rgba;
}

bool writeMipmapped(const OIIO::ImageBuf& buf, const std::string& output, bool half,
                    std::string& error) {
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  if (half) config.set_format(OIIO::TypeDesc::HALF);
  config.attribute("compression", "zip");
  if (OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, buf, output, config))
    return true;
  error = OIIO::geterror();
  return false;
}

}  // namespace

std::unique_ptr<TextureSystem> createOiioTextureSystem() {
  return std::make_unique<OiioTextureSystem>();
}

PrepareResult prepareTextureFile(const TexturePreparation& request, std::string& error) {
  OIIO::ImageBuf src(request.source);
  // The header first: the read below decodes the whole image (to float when converting).
  const OIIO::ImageSpec& header = src.spec();
  if (src.has_error()) {
    error = src.geterror();
    return PrepareResult::CannotRead;
  }
  if (request.checkSize) request.checkSize(header.width, header.height, header.nchannels);
  if (!src.read(0, 0, true, request.convert ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UNKNOWN)) {
    error = src.geterror();
    return PrepareResult::CannotRead;
  }
  if (!request.convert)
    return writeMipmapped(src, request.output, false, error) ? PrepareResult::Done
                                                             : PrepareResult::CannotWrite;
  OIIO::ImageBuf rgba = toRgba(src);
  // Color spaces apply to unpremultiplied color.
  OIIO::ImageBufAlgo::unpremult(rgba, rgba);
  const OIIO::ROI roi = rgba.roi();
  std::vector<float> pixels(roi.npixels() * 4);
  rgba.get_pixels(roi, OIIO::TypeDesc::FLOAT, pixels.data());
  request.convert(pixels.data(), roi.npixels());
  rgba.set_pixels(roi, OIIO::TypeDesc::FLOAT, pixels.data());
  OIIO::ImageBufAlgo::premult(rgba, rgba);
  // For people inspecting the cache (OIIO's EXR reader reports any EXR as "Linear").
  rgba.specmod().attribute("passforge/colorSpace", request.workingSpace);
  return writeMipmapped(rgba, request.output, true, error) ? PrepareResult::Done
                                                           : PrepareResult::CannotWrite;
}

}  // namespace pf::oiio
