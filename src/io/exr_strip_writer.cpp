#include "io/exr_strip_writer.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "core/error.h"

namespace pf {

namespace fs = std::filesystem;

struct ExrStripWriter::Impl {
  std::string path;
  std::string tempPath;
  std::unique_ptr<OIIO::ImageOutput> out;
  int dataY = 0;
  int height = 0;
  int nextRow = 0;
  bool committed = false;

  [[noreturn]] void fail(const std::string& what) {
    std::string error = out ? out->geterror() : OIIO::geterror();
    throw RuntimeError(
        fmt::format("cannot write EXR '{}': {}{}", path, what, error.empty() ? "" : ": " + error));
  }

  void discard() {
    if (out) {
      out->close();
      out.reset();
    }
    std::error_code ignored;
    fs::remove(tempPath, ignored);
  }
};

ExrStripWriter::ExrStripWriter(const std::string& path, const ExrStripSpec& s)
    : impl_(std::make_unique<Impl>()) {
  if (s.dataWidth <= 0 || s.dataHeight <= 0 || s.fullWidth <= 0 || s.fullHeight <= 0)
    throw InputError(fmt::format("EXR '{}': empty data or display window", path));
  if (s.channelNames.empty() || s.channelNames.size() != s.channelTypes.size())
    throw InputError(fmt::format("EXR '{}': no channels, or not one type per channel", path));

  OIIO::ImageSpec spec;
  spec.x = s.dataX;
  spec.y = s.dataY;
  spec.width = s.dataWidth;
  spec.height = s.dataHeight;
  spec.full_x = s.fullX;
  spec.full_y = s.fullY;
  spec.full_width = s.fullWidth;
  spec.full_height = s.fullHeight;
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  bool anyFloat = false;
  for (size_t c = 0; c < s.channelNames.size(); ++c) {
    bool isFloat = s.channelTypes[c] == PixelType::Float;
    anyFloat |= isFloat;
    if (s.channelNames[c] == "A") spec.alpha_channel = int(c);
    spec.channelnames.push_back(s.channelNames[c]);
    spec.channelformats.push_back(isFloat ? OIIO::TypeFloat : OIIO::TypeHalf);
  }
  spec.nchannels = int(spec.channelnames.size());
  spec.format = anyFloat ? OIIO::TypeFloat : OIIO::TypeHalf;
  for (const auto& [name, text] : s.otherAttributes)
    spec.attribute(name, OIIO::TypeDesc(text.type), text.value);
  for (const auto& [name, value] : s.metadata.strings) spec.attribute(name, value);
  for (const auto& [name, value] : s.metadata.ints) spec.attribute(name, value);
  for (const auto& [name, value] : s.metadata.floats) spec.attribute(name, value);
  for (const auto& [name, value] : s.metadata.matrices)
    spec.attribute(name, OIIO::TypeMatrix44, value.getValue());
  spec.attribute("compression", s.compression);

  Impl& impl = *impl_;
  impl.path = path;
  impl.dataY = s.dataY;
  impl.height = s.dataHeight;
  const fs::path target(path);
  std::random_device random;
  impl.tempPath =
      (target.parent_path() /
       fmt::format(".{}.tmp-{}-{:08x}.exr", target.filename().string(), ::getpid(), random()))
          .string();
  impl.out = OIIO::ImageOutput::create("openexr");
  if (!impl.out) impl.fail("no OpenEXR writer");
  if (!impl.out->open(impl.tempPath, spec)) {
    std::string error = impl.out->geterror();
    impl.out.reset();
    impl.discard();
    throw RuntimeError(fmt::format("cannot write EXR '{}': {}", path, error));
  }
}

ExrStripWriter::~ExrStripWriter() {
  if (impl_ && !impl_->committed) impl_->discard();
}

void ExrStripWriter::writeRows(int y0, int y1, const float* pixels) {
  Impl& impl = *impl_;
  if (y0 != impl.nextRow || y1 < y0 || y1 > impl.height)
    throw RuntimeError(fmt::format("EXR '{}': rows {}-{} written out of order (next is {})",
                                   impl.path, y0, y1, impl.nextRow));
  if (!impl.out->write_scanlines(impl.dataY + y0, impl.dataY + y1, 0, OIIO::TypeFloat, pixels))
    impl.fail(fmt::format("rows {}-{}", y0, y1));
  impl.nextRow = y1;
}

void ExrStripWriter::commit() {
  Impl& impl = *impl_;
  if (impl.nextRow != impl.height)
    throw RuntimeError(fmt::format("EXR '{}': only {} of {} rows were written", impl.path,
                                   impl.nextRow, impl.height));
  if (!impl.out->close() || impl.out->has_error()) impl.fail("closing");
  impl.out.reset();
  std::error_code ec;
  fs::rename(impl.tempPath, impl.path, ec);
  if (ec) {
    impl.discard();
    throw RuntimeError(fmt::format("cannot write EXR '{}': renaming '{}' failed: {}", impl.path,
                                   impl.tempPath, ec.message()));
  }
  impl.committed = true;
}

}  // namespace pf
