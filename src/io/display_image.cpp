// Display-referred 8/16-bit images through an OCIO display/view, written atomically.
#include "io/display_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/atomic_output.h"
#include "core/error.h"
#include "io/oiio_loader.h"

namespace fs = std::filesystem;

namespace pf {

namespace {

// 8x8 Bayer matrix: each threshold (b + 0.5) / 64 appears once per tile, so a flat value
// dithers to the right average and exactly representable values are left unchanged.
constexpr int kBayer8[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38}, {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},  {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37}, {63, 31, 55, 23, 61, 29, 53, 21},
};

uint16_t quantize(float v, float maxValue, float threshold) {
  if (!(v > 0.f)) v = 0.f;  // also NaN
  if (v > 1.f) v = 1.f;
  return static_cast<uint16_t>(std::min(std::floor(v * maxValue + threshold), maxValue));
}

// Rows [y0, y1) of an image `width` wide: RGBA floats to `channels` quantized values each.
// The dither is keyed by the position in the whole image, so bands match the whole.
template <typename T>
void quantizeRows(const float* rgba, int width, int y0, int y1, const QuantizeOptions& options,
                  int channels, T* out) {
  const float maxValue = options.bits == 8 ? 255.f : 65535.f;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const float threshold = options.dither ? (kBayer8[y % 8][x % 8] + 0.5f) / 64.f : 0.5f;
      const size_t p = static_cast<size_t>(y - y0) * width + x;
      for (int c = 0; c < channels; ++c)
        out[p * channels + c] = static_cast<T>(quantize(rgba[p * 4 + c], maxValue, threshold));
    }
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isJpeg(const std::string& ext) {
  return ext == ".jpg" || ext == ".jpeg";
}

}  // namespace

DisplayImage makeDisplayImage(const float* rgba, int width, int height,
                              const ColorConversion& displayView, const QuantizeOptions& options) {
  if (options.bits != 8 && options.bits != 16) {
    throw InputError(fmt::format("display image bit depth must be 8 or 16, not {}", options.bits));
  }
  const size_t pixelCount = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<float> display(rgba, rgba + pixelCount * 4);
  displayView.apply(display.data(), pixelCount);

  DisplayImage image;
  image.width = width;
  image.height = height;
  image.channels = options.keepAlpha ? 4 : 3;
  image.bits = options.bits;
  image.values.resize(pixelCount * image.channels);
  quantizeRows(display.data(), width, 0, height, options, image.channels, image.values.data());
  return image;
}

void checkDisplayImagePath(const std::string& path, int bits) {
  const std::string ext = lowerExtension(path);
  if (!isJpeg(ext) && ext != ".png" && ext != ".tif" && ext != ".tiff") {
    throw InputError(fmt::format(
        "'{}': unsupported display image extension '{}' (use .png, .jpg, .jpeg, .tif or .tiff)",
        path, ext));
  }
  if (bits != 8 && bits != 16) {
    throw InputError(fmt::format("'{}': bit depth must be 8 or 16, not {}", path, bits));
  }
  if (isJpeg(ext) && bits != 8) {
    throw InputError(fmt::format("'{}': JPEG is 8-bit only; use .png or .tif for 16 bits", path));
  }
}

namespace {

// The file's layout: JPEG drops alpha.
oiio::ImageLayout displayLayout(int width, int height, int channels, int bits, bool jpeg) {
  const OIIO::TypeDesc format = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  oiio::ImageLayout layout;
  layout.width = layout.fullWidth = width;
  layout.height = layout.fullHeight = height;
  layout.format = format;
  // OIIO's default names: Y for one channel, else R, G, B, A.
  for (int c = 0; c < channels; ++c)
    layout.channelNames.push_back(channels == 1 ? "Y" : std::string(1, "RGBA"[c]));
  if (channels == 4) layout.alphaChannel = 3;
  layout.attributes.attribute("Software", "passforge " PASSFORGE_VERSION);
  if (jpeg) layout.attributes.attribute("Compression", "jpeg:95");
  // Values are written exactly as given: stop OIIO from un-premultiplying PNG RGBA.
  if (channels == 4) layout.attributes.attribute("oiio:UnassociatedAlpha", 1);
  return layout;
}

}  // namespace

void writeDisplayImage(const std::string& path, const DisplayImage& image, StaleTemporaries stale) {
  checkDisplayImagePath(path, image.bits);
  const bool jpeg = isJpeg(lowerExtension(path));
  const int channels = jpeg ? 3 : image.channels;

  // The writer is chosen from the real name; the data goes to a hidden temp name beside it.
  std::string error;
  std::unique_ptr<oiio::ImageWriter> out = oiioLibrary().createWriter(path, error);
  if (!out) throw RuntimeError(fmt::format("'{}': {}", path, error));
  AtomicOutput output(path, "", stale);  // checks the destination before anything is written

  const oiio::ImageLayout layout =
      displayLayout(image.width, image.height, channels, image.bits, jpeg);
  const OIIO::TypeDesc format = layout.format;

  // OIIO converts between integer types by rescaling, so hand it the exact type.
  std::vector<uint8_t> bytes;
  const void* data = image.values.data();
  if (image.bits == 8) {
    bytes.assign(image.values.begin(), image.values.end());
    data = bytes.data();
  }
  const std::ptrdiff_t xstride = static_cast<std::ptrdiff_t>(image.channels) * format.size();

  const bool ok = out->open(output.tempPath(), {layout}) &&
                  out->writeImage(format, data, xstride) && out->close();
  if (!ok) {
    const std::string why = out->error();
    out.reset();
    output.discard();
    throw RuntimeError(fmt::format("cannot write '{}': {}", path, why));
  }
  out.reset();
  output.commit();
}

struct DisplayImageStream::Impl {
  std::string path;
  int width = 0, height = 0, channels = 3, nextRow = 0;
  QuantizeOptions options;
  std::unique_ptr<oiio::ImageWriter> out;
  std::unique_ptr<AtomicOutput> output;
  std::vector<uint8_t> bytes8;
  std::vector<uint16_t> bytes16;

  [[noreturn]] void fail(const std::string& what) {
    const std::string why = out ? out->error() : "";
    out.reset();
    output->discard();
    throw RuntimeError(
        fmt::format("cannot write '{}': {}{}", path, what, why.empty() ? "" : ": " + why));
  }
};

DisplayImageStream::DisplayImageStream(const std::string& path, int width, int height,
                                       const QuantizeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  checkDisplayImagePath(path, options.bits);
  Impl& impl = *impl_;
  impl.path = path;
  impl.width = width;
  impl.height = height;
  impl.options = options;
  const bool jpeg = isJpeg(lowerExtension(path));
  impl.channels = jpeg ? 3 : options.keepAlpha ? 4 : 3;
  std::string error;
  impl.out = oiioLibrary().createWriter(path, error);
  if (!impl.out) throw RuntimeError(fmt::format("'{}': {}", path, error));
  impl.output = std::make_unique<AtomicOutput>(path);  // checks the destination first
  if (!impl.out->open(impl.output->tempPath(),
                      {displayLayout(width, height, impl.channels, options.bits, jpeg)}))
    impl.fail("cannot open");
}

DisplayImageStream::~DisplayImageStream() {
  if (impl_ && impl_->out) {
    impl_->out.reset();
    impl_->output->discard();
  }
}

void DisplayImageStream::writeRows(int y0, int y1, const float* rgba) {
  Impl& impl = *impl_;
  if (!impl.out || y0 != impl.nextRow || y1 < y0 || y1 > impl.height)
    throw RuntimeError(fmt::format("'{}': rows {}-{} written out of order (next is {})", impl.path,
                                   y0, y1, impl.nextRow));
  const size_t values = size_t(impl.width) * size_t(y1 - y0) * size_t(impl.channels);
  bool ok;
  if (impl.options.bits == 16) {
    impl.bytes16.resize(values);
    quantizeRows(rgba, impl.width, y0, y1, impl.options, impl.channels, impl.bytes16.data());
    ok = impl.out->writeScanlines(y0, y1, OIIO::TypeDesc::UINT16, impl.bytes16.data());
  } else {
    impl.bytes8.resize(values);
    quantizeRows(rgba, impl.width, y0, y1, impl.options, impl.channels, impl.bytes8.data());
    ok = impl.out->writeScanlines(y0, y1, OIIO::TypeDesc::UINT8, impl.bytes8.data());
  }
  if (!ok) impl.fail(fmt::format("rows {}-{}", y0, y1));
  impl.nextRow = y1;
}

void DisplayImageStream::commit() {
  Impl& impl = *impl_;
  if (!impl.out || impl.nextRow != impl.height)
    throw RuntimeError(
        fmt::format("'{}': only {} of {} rows were written", impl.path, impl.nextRow, impl.height));
  if (!impl.out->close()) impl.fail("closing");
  impl.out.reset();
  impl.output->commit();
}

}  // namespace pf
