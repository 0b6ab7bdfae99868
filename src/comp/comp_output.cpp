// Comp outputs: an EXR written strip by strip, or a display image through OCIO.
#include "comp/comp_output.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_output.h"
#include "core/error.h"
#include "io/display_image.h"

namespace pf {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

class ExrOutput final : public CompOutput {
 public:
  ExrOutput(const std::string& path, const ExrStripSpec& spec) : writer_(path, spec) {}
  void writeRows(int y0, int y1, const float* pixels) override {
    writer_.writeRows(y0, y1, pixels);
  }
  void commit() override { writer_.commit(); }
  std::string fastPathNote() const override { return writer_.fallbackReason(); }

 private:
  ExrStripWriter writer_;
};

class DisplayOutput final : public CompOutput {
 public:
  DisplayOutput(std::string path, const DisplayOutputSettings& s, std::vector<int> rgb)
      : path_(std::move(path)), settings_(s), rgb_(std::move(rgb)) {
    image_.width = s.width;
    image_.height = s.height;
    image_.channels = 3;
    image_.bits = s.bits;
    image_.values.resize(size_t(s.width) * size_t(s.height) * 3);
  }

  int rowAlignment() const override { return 8; }

  void writeRows(int y0, int y1, const float* pixels) override {
    const size_t n = size_t(settings_.width) * size_t(y1 - y0);
    const size_t stride = settings_.channels.size();
    rgba_.resize(n * 4);
    for (size_t p = 0; p < n; ++p) {
      for (int c = 0; c < 3; ++c) rgba_[p * 4 + c] = pixels[p * stride + rgb_[c]];
      rgba_[p * 4 + 3] = 1.f;
    }
    QuantizeOptions options;
    options.bits = settings_.bits;
    options.dither = true;
    DisplayImage strip =
        makeDisplayImage(rgba_.data(), settings_.width, y1 - y0, *settings_.displayView, options);
    std::copy(strip.values.begin(), strip.values.end(),
              image_.values.begin() + std::ptrdiff_t(size_t(y0) * size_t(settings_.width) * 3));
  }

  void commit() override { writeDisplayImage(path_, image_); }

 private:
  std::string path_;
  DisplayOutputSettings settings_;
  std::vector<int> rgb_;  // output channel shown as R, G, B
  DisplayImage image_;
  std::vector<float> rgba_;
};

}  // namespace

bool isExrPath(const std::string& path) {
  return lowerExtension(path) == ".exr";
}

int checkCompOutputPath(const std::string& path, int bits) {
  checkOutputPath(path);  // not an existing FIFO, device or directory
  if (isExrPath(path)) {
    if (bits != 0)
      throw InputError(
          fmt::format("'{}': --bits applies to display outputs (.png, .jpg, .tif), "
                      "not to EXR, which keeps the input's pixel types",
                      path));
    return 0;
  }
  std::string ext = lowerExtension(path);
  if (bits == 0) bits = ext == ".tif" || ext == ".tiff" ? 16 : 8;
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".tif" && ext != ".tiff")
    throw InputError(fmt::format(
        "'{}': unsupported output extension '{}' (use .exr, .png, .jpg, .jpeg, .tif or .tiff)",
        path, ext));
  checkDisplayImagePath(path, bits);
  return bits;
}

std::unique_ptr<CompOutput> openExrOutput(const std::string& path, const ExrStripSpec& spec) {
  return std::make_unique<ExrOutput>(path, spec);
}

std::unique_ptr<CompOutput> openDisplayOutput(const std::string& path,
                                              const DisplayOutputSettings& settings) {
  const std::vector<std::string>& names = settings.channels;
  auto find = [&](const char* n) {
    auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : int(it - names.begin());
  };
  std::vector<int> rgb = {find("R"), find("G"), find("B")};
  if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0) {
    std::vector<int> color;
    for (int i = 0; i < int(names.size()); ++i)
      if (names[i] != "A") color.push_back(i);
    if (color.size() == 1)
      rgb = {color[0], color[0], color[0]};
    else if (color.size() >= 3)
      rgb = {color[0], color[1], color[2]};
    else
      throw InputError(
          fmt::format("'{}': the result's channels ({}) cannot be shown as RGB; "
                      "shuffle them to R,G,B or one channel first",
                      path, fmt::join(names, ",")));
  }
  return std::make_unique<DisplayOutput>(path, settings, std::move(rgb));
}

}  // namespace pf
