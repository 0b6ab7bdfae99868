// Writes a RenderImage as a multilayer (optionally multi-part) OpenEXR through OIIO.
// The layout rules are documented in docs/exr-layout.md.
#include "io/exr_writer.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "core/atomic_output.h"
#include "core/error.h"
#include "io/chromaticities.h"
#include "io/exr_compression.h"
#include "io/exr_reader.h"
#include "io/exr_strip_writer.h"
#include "io/exr_writer_internal.h"
#include "io/oiio_loader.h"
#include "io/oiio_windows.h"
#include "passes/pass_manifest.h"

namespace pf {
namespace {

// Data passes must survive bit-exactly; this is what they get next to a lossy compression.
constexpr const char* kLosslessForData = "zip";
constexpr const char* kBeautyPartName = "rgba";
constexpr const char* kDataPartName = "data";

// Rows converted and handed to OIIO at once: bounds the extra memory per part.
constexpr int kStripRows = 64;

// Throws InputError listing the valid names, or for a bad ":<level>" suffix.
void validateCompression(const std::string& compression) {
  const std::string_view base = baseCompression(compression);
  const ExrCompression* known = exrCompressionNamed(base);
  if (!known) {
    std::vector<const char*> names;
    for (const ExrCompression& c : kExrCompressions) names.push_back(c.name);
    throw InputError(fmt::format(
        "unknown EXR compression '{}' (valid: {}; zip, zips, dwaa and dwab accept ':<level>')",
        compression, fmt::join(names, ", ")));
  }
  if (base.size() == compression.size()) return;

  std::string levelText = compression.substr(base.size() + 1);
  int level = 0;
  auto [end, ec] = std::from_chars(levelText.data(), levelText.data() + levelText.size(), level);
  bool numeric = ec == std::errc() && end == levelText.data() + levelText.size();
  if (!numeric || level < 1 || level > known->maxLevel)
    throw InputError(fmt::format(
        "bad EXR compression level in '{}' (zip and zips take 1-9, dwaa and dwab a positive "
        "integer such as dwaa:45; the other compressions take no level)",
        compression));
}

// Data passes are float whatever the layer asks for (the contract keeps them lossless).
PixelType writtenType(const ImageLayer& layer) {
  return layer.passClass == PassClass::Data ? PixelType::Float : layer.type;
}

void validateImage(const RenderImage& image) {
  if (image.displayWindow.empty())
    throw InputError(fmt::format("EXR display window {}x{} is empty", image.displayWindow.width(),
                                 image.displayWindow.height()));
  if (image.dataWindow.empty())
    throw InputError(fmt::format("EXR data window {}x{} is empty", image.dataWindow.width(),
                                 image.dataWindow.height()));
  if (image.layers.empty()) throw InputError("EXR image has no layers");

  const size_t pixelCount = size_t(image.dataWindow.width()) * size_t(image.dataWindow.height());
  std::set<std::string> exrNames;
  for (const ImageLayer& layer : image.layers) {
    if (layer.name.empty()) throw InputError("EXR layer without a name");
    if (layer.channels.empty())
      throw InputError(fmt::format("EXR layer '{}' has no channels", layer.name));
    if (layer.pixels.size() != pixelCount * layer.channels.size())
      throw InputError(
          fmt::format("EXR layer '{}' holds {} values, expected {} ({}x{} pixels x {} channels)",
                      layer.name, layer.pixels.size(), pixelCount * layer.channels.size(),
                      image.dataWindow.width(), image.dataWindow.height(), layer.channels.size()));
    for (size_t c = 0; c < layer.channels.size(); ++c) {
      const std::string& channel = layer.channels[c];
      // The reader splits layer and channel at the last dot.
      if (channel.empty() || channel.find('.') != std::string::npos)
        throw InputError(
            fmt::format("EXR layer '{}' has a bad channel name '{}'", layer.name, channel));
      if (!exrNames.insert(layer.exrChannelName(c)).second)
        throw InputError(fmt::format("EXR channel '{}' appears twice (layer '{}')",
                                     layer.exrChannelName(c), layer.name));
    }
  }
}

struct PartPlan {
  std::string name;  // "" for the only part of a single-part file
  std::vector<const ImageLayer*> layers;
  std::string compression;
  std::string colorInteropId;
};

// Beauty first (its part is "rgba"), then the other layers in the image's order.
std::vector<const ImageLayer*> orderedLayers(const RenderImage& image) {
  std::vector<const ImageLayer*> ordered;
  for (const ImageLayer& layer : image.layers)
    if (layer.passClass == PassClass::Beauty) ordered.push_back(&layer);
  for (const ImageLayer& layer : image.layers)
    if (layer.passClass != PassClass::Beauty) ordered.push_back(&layer);
  return ordered;
}

std::vector<PartPlan> planParts(const RenderImage& image, const ExrWriteOptions& options) {
  const bool lossy = isLossyCompression(options.compression);
  std::vector<PartPlan> parts;
  if (options.multipart) {
    // One part per pass; with a lossy compression data passes keep their own part, zip'ed.
    std::set<std::string> names;
    for (const ImageLayer* layer : orderedLayers(image)) {
      bool data = layer->passClass == PassClass::Data;
      PartPlan part;
      part.name = layer->passClass == PassClass::Beauty ? kBeautyPartName : layer->name;
      part.layers = {layer};
      part.compression = lossy && data ? kLosslessForData : options.compression;
      part.colorInteropId = data ? kDataPartName : image.colorInteropId;
      if (!names.insert(part.name).second)
        throw InputError(
            fmt::format("two EXR parts would be named '{}' (layer '{}')", part.name, layer->name));
      parts.push_back(std::move(part));
    }
    return parts;
  }

  PartPlan main{"", {}, options.compression, image.colorInteropId};
  PartPlan data{kDataPartName, {}, kLosslessForData, kDataPartName};
  for (const ImageLayer* layer : orderedLayers(image))
    (lossy && layer->passClass == PassClass::Data ? data : main).layers.push_back(layer);
  bool onlyData = std::all_of(main.layers.begin(), main.layers.end(),
                              [](const ImageLayer* l) { return l->passClass == PassClass::Data; });
  if (onlyData) main.colorInteropId = kDataPartName;
  if (!main.layers.empty()) parts.push_back(std::move(main));
  if (!data.layers.empty()) parts.push_back(std::move(data));
  // A multi-part file needs a name on every part.
  if (parts.size() > 1 && parts.front().name.empty()) parts.front().name = kBeautyPartName;
  return parts;
}

// The `passforge/passes` attribute: one entry per layer, in the image's order.
std::string passesJson(const RenderImage& image) {
  PassManifest manifest;
  for (const ImageLayer& layer : image.layers)
    manifest.entries.push_back({layer.name, layer.passClass, layer.channels, writtenType(layer)});
  return writePassManifest(manifest);
}

// A part's primaries. OpenEXR takes chromaticities as shared by all parts of a multi-part
// file: a later part may leave them out but not differ from, or add them to, the first part.
std::optional<Chromaticities> partChromaticities(const std::vector<PartPlan>& plans, size_t p) {
  auto own = chromaticitiesForInteropId(plans[p].colorInteropId);
  if (p > 0 && own != chromaticitiesForInteropId(plans.front().colorInteropId)) return std::nullopt;
  return own;
}

oiio::ImageLayout partLayout(const RenderImage& image, const PartPlan& part,
                             const std::optional<Chromaticities>& primaries,
                             const std::string& passes) {
  oiio::ImageLayout layout;
  setOiioWindows(layout, image.dataWindow, image.displayWindow);

  bool anyFloat = false;
  for (const ImageLayer* layer : part.layers) {
    bool isFloat = writtenType(*layer) == PixelType::Float;
    anyFloat |= isFloat;
    for (size_t c = 0; c < layer->channels.size(); ++c) {
      if (layer->passClass == PassClass::Beauty && layer->channels[c] == "A")
        layout.alphaChannel = int(layout.channelNames.size());
      layout.channelNames.push_back(layer->exrChannelName(c));
      layout.channelFormats.push_back(isFloat ? OIIO::TypeFloat : OIIO::TypeHalf);
    }
  }
  layout.format = anyFloat ? OIIO::TypeFloat : OIIO::TypeHalf;

  const ImageMetadata& meta = image.metadata;
  OIIO::ParamValueList& set = layout.attributes;
  for (const auto& [name, value] : meta.strings) set.attribute(name, value);
  for (const auto& [name, value] : meta.ints) set.attribute(name, value);
  for (const auto& [name, value] : meta.floats) set.attribute(name, value);
  for (const auto& [name, value] : meta.matrices)
    set.attribute(name, OIIO::TypeMatrix44, value.getValue());
  for (const auto& [name, value] : meta.rationals)
    set.attribute(name, OIIO::TypeRational, value.data());
  // The writer's own attributes win over same-named caller metadata.
  set.attribute(kPassManifestAttribute, passes);
  if (!part.colorInteropId.empty()) set.attribute("colorInteropID", part.colorInteropId);
  // The same primaries for readers that predate colorInteropID; none for data parts.
  if (primaries)
    set.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), primaries->data());
  if (!part.name.empty()) set.attribute("name", part.name);
  set.attribute("compression", part.compression);
  return layout;
}

// Interleaves the part's layers for rows [y0, y1) of the data window.
void fillStrip(const RenderImage& image, const PartPlan& part, int nchannels, int y0, int y1,
               std::vector<float>& strip) {
  const size_t width = size_t(image.dataWindow.width());
  strip.resize(width * size_t(y1 - y0) * size_t(nchannels));
  size_t channelOffset = 0;
  for (const ImageLayer* layer : part.layers) {
    const size_t n = layer->channels.size();
    for (int y = y0; y < y1; ++y)
      for (size_t x = 0; x < width; ++x) {
        const float* src = &layer->pixels[(size_t(y) * width + x) * n];
        float* dst = &strip[((size_t(y - y0) * width + x) * size_t(nchannels)) + channelOffset];
        std::copy(src, src + n, dst);
      }
    channelOffset += n;
  }
}

// Writes every part to `tempPath`; returns "" or the OIIO error.
std::string writeParts(const std::string& tempPath, const RenderImage& image,
                       const std::vector<PartPlan>& plans,
                       const detail::ExrPartWrittenHook& afterPart) {
  const std::string passes = passesJson(image);
  std::vector<oiio::ImageLayout> layouts;
  for (size_t p = 0; p < plans.size(); ++p)
    layouts.push_back(partLayout(image, plans[p], partChromaticities(plans, p), passes));

  std::string error;
  std::unique_ptr<oiio::ImageWriter> out = oiioLibrary().createWriter("openexr", error);
  if (!out) return error;
  if (layouts.size() > 1 && !out->supportsMultiImage())
    return "this OpenImageIO cannot write multi-part OpenEXR";

  std::vector<float> strip;
  for (size_t p = 0; p < plans.size(); ++p) {
    bool opened = p == 0 ? out->open(tempPath, layouts) : out->appendSubimage(tempPath, layouts[p]);
    if (!opened) return out->error();
    const int nchannels = int(layouts[p].channelNames.size());
    for (int y0 = 0; y0 < image.dataWindow.height(); y0 += kStripRows) {
      int y1 = std::min(y0 + kStripRows, image.dataWindow.height());
      fillStrip(image, plans[p], nchannels, y0, y1, strip);
      if (!out->writeScanlines(image.dataWindow.minY + y0, image.dataWindow.minY + y1,
                               OIIO::TypeFloat, strip.data()))
        return out->error();
    }
    if (afterPart) afterPart(tempPath, int(p));
  }
  if (!out->close()) return out->error();
  if (out->hasError()) return out->error();
  return "";
}

// A single-part file goes through the strip writer comp uses: OpenEXRCore + libdeflate for
// none/zip/zips (about twice OIIO's speed), OIIO for the other compressions.
void writeSinglePart(const std::string& path, const RenderImage& image, const PartPlan& part) {
  ExrStripSpec spec;
  spec.dataWindow = image.dataWindow;
  spec.displayWindow = image.displayWindow;
  for (const ImageLayer* layer : part.layers)
    for (size_t c = 0; c < layer->channels.size(); ++c) {
      spec.channelNames.push_back(layer->exrChannelName(c));
      spec.channelTypes.push_back(writtenType(*layer));
    }
  spec.compression = part.compression;
  spec.metadata = image.metadata;
  // The writer's own attributes win over same-named caller metadata, as in partSpec.
  spec.metadata.strings[kPassManifestAttribute] = passesJson(image);
  if (!part.colorInteropId.empty()) spec.metadata.strings["colorInteropID"] = part.colorInteropId;
  ExrStripWriter writer(path, spec);
  std::vector<float> strip;
  const int channels = static_cast<int>(spec.channelNames.size());
  for (int y0 = 0; y0 < image.dataWindow.height(); y0 += kStripRows) {
    const int y1 = std::min(y0 + kStripRows, image.dataWindow.height());
    fillStrip(image, part, channels, y0, y1, strip);
    writer.writeRows(y0, y1, strip.data());
  }
  writer.commit();
}

}  // namespace

bool isLossyCompression(const std::string& compression) {
  const ExrCompression* known = exrCompressionNamed(baseCompression(compression));
  return known && known->lossy;
}

void checkExrOutputPath(const std::string& path, const std::string& what, const std::string& hint) {
  const size_t dot = path.rfind('.');
  const size_t slash = path.rfind('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                        ? ""
                        : path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".exr")
    throw InputError(
        fmt::format("{} '{}' must end in .exr: it is written as OpenEXR whatever "
                    "its name{}",
                    what, path, hint.empty() ? "" : " (" + hint + ")"));
  checkOutputPath(path);
}

void validateExrWriteOptions(const ExrWriteOptions& options) {
  validateCompression(options.compression);
}

namespace detail {

void writeExrAtomically(const std::string& path, const RenderImage& image,
                        const ExrWriteOptions& options, const ExrPartWrittenHook& afterPart) {
  validateCompression(options.compression);
  validateImage(image);
  std::vector<PartPlan> plans = planParts(image, options);
  if (plans.size() == 1 && !afterPart) {
    writeSinglePart(path, image, plans.front());
    return;
  }

  AtomicOutput output(path, ".exr");  // checks the destination before anything is written
  const std::string error = writeParts(output.tempPath(), image, plans, afterPart);
  if (!error.empty()) {
    output.discard();
    throw RuntimeError(fmt::format("cannot write EXR '{}': {}", path, error));
  }
  output.commit();
}

}  // namespace detail

void writeExr(const std::string& path, const RenderImage& image, const ExrWriteOptions& options) {
  detail::writeExrAtomically(path, image, options, {});
}

ExrWriteOptions writeOptionsOf(const ExrFile& file) {
  ExrWriteOptions options;
  options.compression = file.parts().front().compression;
  options.multipart = file.parts().size() > 1;
  return options;
}

}  // namespace pf
