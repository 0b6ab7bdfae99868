// ExrStripWriter: strips to a temporary EXR through OpenEXRCore or OIIO, renamed on commit.
#include "io/exr_strip_writer.h"

#include <fmt/core.h>

#include <memory>

#include "core/atomic_output.h"
#include "core/error.h"
#include "io/attribute_value.h"
#include "io/chromaticities.h"
#include "io/exr_core/exr_core_strip_sink.h"
#include "io/exr_core/fast_path.h"
#include "io/oiio_loader.h"
#include "io/oiio_windows.h"

namespace pf {

struct ExrStripWriter::Impl {
  std::string path;
  std::unique_ptr<AtomicOutput> output;  // the temporary file and its rename
  std::string tempPath;
  // One of the two: OpenEXRCore + libdeflate for none/zip/zips, OIIO for the rest.
  std::unique_ptr<ExrCoreStripSink> core;
  std::unique_ptr<oiio::ImageWriter> out;
  int dataY = 0;
  int height = 0;
  int nextRow = 0;
  bool committed = false;
  std::string fallbackReason;

  [[noreturn]] void fail(const std::string& what) {
    std::string error = out ? out->error() : "";
    throw RuntimeError(
        fmt::format("cannot write EXR '{}': {}{}", path, what, error.empty() ? "" : ": " + error));
  }

  void discard() {
    core.reset();
    if (out) {
      out->close();
      out.reset();
    }
    if (output) output->discard();
  }

  void openOiio(const ExrStripSpec& s);
};

void ExrStripWriter::Impl::openOiio(const ExrStripSpec& s) {
  oiio::ImageLayout layout;
  setOiioWindows(layout, s.dataWindow, s.displayWindow);
  bool anyFloat = false;
  for (size_t c = 0; c < s.channelNames.size(); ++c) {
    bool isFloat = s.channelTypes[c] == PixelType::Float;
    anyFloat |= isFloat;
    if (s.channelNames[c] == "A") layout.alphaChannel = int(c);
    layout.channelNames.push_back(s.channelNames[c]);
    layout.channelFormats.push_back(isFloat ? OIIO::TypeFloat : OIIO::TypeHalf);
  }
  layout.format = anyFloat ? OIIO::TypeFloat : OIIO::TypeHalf;
  for (const auto& [name, attribute] : s.otherAttributes)
    layout.extraAttributes.add_or_replace(toParamValue(name, attribute));
  OIIO::ParamValueList& set = layout.attributes;
  for (const auto& [name, value] : s.metadata.strings) set.attribute(name, value);
  for (const auto& [name, value] : s.metadata.ints) set.attribute(name, value);
  for (const auto& [name, value] : s.metadata.floats) set.attribute(name, value);
  for (const auto& [name, value] : s.metadata.matrices)
    set.attribute(name, OIIO::TypeMatrix44, value.getValue());
  for (const auto& [name, value] : s.metadata.rationals)
    set.attribute(name, OIIO::TypeRational, value.data());
  set.attribute("compression", s.compression);

  std::string error;
  out = oiioLibrary().createWriter("openexr", error);
  if (!out)
    throw RuntimeError(fmt::format("cannot write EXR '{}': no OpenEXR writer: {}", path, error));
  if (!out->open(tempPath, {layout})) {
    error = out->error();
    out.reset();
    discard();
    throw RuntimeError(fmt::format("cannot write EXR '{}': {}", path, error));
  }
}

namespace {

// The spec with the `chromaticities` its colorInteropID implies, unless it has its own (an
// input's, carried by comp): readers older than colorInteropID learn the primaries.
ExrStripSpec withChromaticities(const ExrStripSpec& spec) {
  ExrStripSpec out = spec;
  auto interop = spec.metadata.strings.find("colorInteropID");
  if (interop == spec.metadata.strings.end() || out.otherAttributes.count("chromaticities"))
    return out;
  if (auto primaries = chromaticitiesForInteropId(interop->second))
    out.otherAttributes["chromaticities"] = chromaticitiesAttribute(*primaries);
  return out;
}

}  // namespace

ExrStripWriter::ExrStripWriter(const std::string& path, const ExrStripSpec& spec)
    : impl_(std::make_unique<Impl>()) {
  const ExrStripSpec s = withChromaticities(spec);
  if (s.dataWindow.empty() || s.displayWindow.empty())
    throw InputError(fmt::format("EXR '{}': empty data or display window", path));
  if (s.channelNames.empty() || s.channelNames.size() != s.channelTypes.size())
    throw InputError(fmt::format("EXR '{}': no channels, or not one type per channel", path));

  Impl& impl = *impl_;
  impl.path = path;
  impl.dataY = s.dataWindow.minY;
  impl.height = s.dataWindow.height();
  impl.output = std::make_unique<AtomicOutput>(path, ".exr");  // checks the destination
  impl.tempPath = impl.output->tempPath();
  std::string unsupported;  // why Core cannot write it: then OIIO does
  if (!kExrCoreFastPath || !ExrCoreStripSink::supports(s, unsupported)) {
    if (!kExrCoreFastPath)
      impl.fallbackReason = "OpenEXR 3.2+ needs no fast path";
    else if (unsupported.rfind("compression ", 0) == 0)
      impl.fallbackReason = unsupported;
    else  // supports() names the attribute it cannot map
      impl.fallbackReason = "attribute '" + unsupported + "' has no EXR type the fast path writes";
    impl.openOiio(s);
    return;
  }
  try {
    impl.core = std::make_unique<ExrCoreStripSink>(impl.tempPath, path, s);
  } catch (...) {
    impl.discard();
    throw;
  }
}

const std::string& ExrStripWriter::fallbackReason() const { return impl_->fallbackReason; }

ExrStripWriter::~ExrStripWriter() {
  if (impl_ && !impl_->committed) impl_->discard();
}

void ExrStripWriter::writeRows(int y0, int y1, const float* pixels) {
  Impl& impl = *impl_;
  if (y0 != impl.nextRow || y1 < y0 || y1 > impl.height)
    throw RuntimeError(fmt::format("EXR '{}': rows {}-{} written out of order (next is {})",
                                   impl.path, y0, y1, impl.nextRow));
  if (impl.core)
    impl.core->writeRows(y0, y1, pixels);
  else if (!impl.out->writeScanlines(impl.dataY + y0, impl.dataY + y1, OIIO::TypeFloat, pixels))
    impl.fail(fmt::format("rows {}-{}", y0, y1));
  impl.nextRow = y1;
}

void ExrStripWriter::commit() {
  Impl& impl = *impl_;
  if (impl.nextRow != impl.height)
    throw RuntimeError(fmt::format("EXR '{}': only {} of {} rows were written", impl.path,
                                   impl.nextRow, impl.height));
  if (impl.core) {
    impl.core->finish();  // on failure the destructor removes the temporary file
    impl.core.reset();
  } else {
    if (!impl.out->close() || impl.out->hasError()) impl.fail("closing");
    impl.out.reset();
  }
  impl.output->commit();  // on failure it removes the temporary file
  impl.committed = true;
}

}  // namespace pf
