// `passforge info`: one JSON description of an EXR's parts and layers.
#include "io/exr_describe.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "core/error.h"
#include "core/printable_text.h"

namespace pf {
namespace {

using nlohmann::json;

// The shortest decimal that reads back as the same float (0.1f -> 0.1, not 0.10000000149).
json floatJson(float value) {
  if (!std::isfinite(value)) return nullptr;  // JSON has no NaN/Inf
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof(text), value);
  if (ec != std::errc()) return double(value);
  return std::stod(std::string(text, end));
}

json windowJson(const Box2i& w) {
  return {{"x", w.minX}, {"y", w.minY}, {"width", w.width()}, {"height", w.height()}};
}

json metadataJson(const PartInfo& part) {
  json meta = json::object();
  const ImageMetadata& m = part.metadata;
  for (const auto& [name, value] : m.strings) meta[name] = {{"type", "string"}, {"value", value}};
  for (const auto& [name, value] : m.ints) meta[name] = {{"type", "int"}, {"value", value}};
  for (const auto& [name, value] : m.rationals)
    meta[name] = {{"type", "rational"}, {"value", fmt::format("{}/{}", value[0], value[1])}};
  for (const auto& [name, value] : m.floats)
    meta[name] = {{"type", "float"}, {"value", floatJson(value)}};
  for (const auto& [name, value] : m.matrices) {
    json numbers = json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) numbers.push_back(floatJson(value[r][c]));
    meta[name] = {{"type", "m44f"}, {"value", numbers}};
  }
  for (const auto& [name, attr] : part.otherAttributes)
    meta[name] = {{"type", attr.type}, {"value", attr.value}};
  return meta;
}

// ---- text rendering ----

// Numbers as the shortest decimal ("1", not "1.0"); matrices as 16 numbers on one line.
std::string scalarText(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return fmt::format("{}", value.get<double>());
  return value.dump();
}

std::string valueText(const json& attribute) {
  const json& value = attribute.at("value");
  if (!value.is_array()) return scalarText(value);
  std::vector<std::string> numbers;
  for (const json& v : value) numbers.push_back(scalarText(v));
  return fmt::format("{}", fmt::join(numbers, " "));
}

// Every name and string printed below comes from the file: printableText (core) escapes
// what a terminal would act on. The JSON form escapes them itself.
std::string partLabel(const json& part) {
  std::string name = printableText(part.at("name").get<std::string>());
  return name.empty() ? fmt::format("part {}", part.at("index").get<int>())
                      : fmt::format("part {} \"{}\"", part.at("index").get<int>(), name);
}

// "diffuse", or "diffuse (right)" for a layer of a view.
std::string layerText(const json& layer) {
  return printableText(
      layerLabel(layer.at("name").get<std::string>(), layer.value("view", std::string())));
}

std::string windowText(const json& w) {
  return fmt::format("({},{}) {}x{}", w.at("x").get<int>(), w.at("y").get<int>(),
                     w.at("width").get<int>(), w.at("height").get<int>());
}

// "R G B A (half)" when all channels share a type, else "R (half) Z (float)".
std::string channelsText(const json& channels) {
  std::set<std::string> types;
  for (const json& c : channels) types.insert(c.at("type").get<std::string>());
  std::vector<std::string> items;
  for (const json& c : channels) {
    std::string name = printableText(c.at("name").get<std::string>());
    items.push_back(
        types.size() == 1 ? name : fmt::format("{} ({})", name, c.at("type").get<std::string>()));
  }
  std::string text = fmt::format("{}", fmt::join(items, " "));
  if (types.size() == 1) text += fmt::format(" ({})", *types.begin());
  return text;
}

std::string partsText(const json& channels) {
  std::set<int> parts;
  for (const json& c : channels) parts.insert(c.at("part").get<int>());
  return fmt::format("{}", fmt::join(parts, ","));
}

void appendMetadata(std::string& text, const json& metadata, const json* reference) {
  size_t width = 0, typeWidth = 0;
  for (const json* m : {&metadata, reference})
    if (m)
      for (const auto& [name, attr] : m->items()) {
        width = std::max(width, printableText(name).size());
        typeWidth = std::max(typeWidth, attr.at("type").get<std::string>().size());
      }
  for (const auto& [name, attr] : metadata.items()) {
    if (reference && reference->contains(name) && reference->at(name) == attr) continue;
    text += fmt::format("  {:<{}}  {:<{}}  {}\n", printableText(name), width,
                        printableText(attr.at("type").get<std::string>()), typeWidth,
                        printableText(valueText(attr)));
  }
  if (reference)
    for (const auto& [name, attr] : reference->items())
      if (!metadata.contains(name))
        text += fmt::format("  {:<{}}  (absent)\n", printableText(name), width);
}

}  // namespace

json describeExrFile(const std::string& path) {
  std::unique_ptr<ExrFile> file;
  try {
    file = ExrFile::open(path);
  } catch (const RuntimeError& e) {
    throw InputError(e.what());  // for info, the file is the user's input
  }
  return describeExr(*file);
}

json describeExr(const ExrFile& file) {
  json parts = json::array();
  for (size_t p = 0; p < file.parts().size(); ++p) {
    const PartInfo& part = file.parts()[p];
    json channels = json::array();
    for (const LayerInfo& layer : file.layers())
      for (const ChannelInfo& channel : layer.channels)
        if (channel.part == int(p)) channels.push_back({channel.indexInPart, channel.fullName});
    std::sort(channels.begin(), channels.end());
    json channelNames = json::array();
    for (const json& c : channels) channelNames.push_back(c[1]);

    parts.push_back({{"index", int(p)},
                     {"name", part.name},
                     {"compression", part.compression},
                     {"tiled", part.tiled},
                     {"dataWindow", windowJson(part.dataWindow)},
                     {"displayWindow", windowJson(part.displayWindow)},
                     {"channels", channelNames},
                     {"metadata", metadataJson(part)}});
    if (!part.view.empty()) parts.back()["view"] = part.view;
  }

  json layers = json::array();
  for (const LayerInfo& layer : file.layers()) {
    json channels = json::array();
    for (const ChannelInfo& channel : layer.channels)
      channels.push_back({{"name", channel.shortName},
                          {"fullName", channel.fullName},
                          {"type", toString(channel.type)},
                          {"part", channel.part}});
    layers.push_back(
        {{"name", layer.name}, {"class", toString(layer.passClass)}, {"channels", channels}});
    if (!layer.view.empty()) layers.back()["view"] = layer.view;
  }
  json description = {{"file", file.path()}, {"parts", parts}, {"layers", layers}};
  if (!file.views().empty()) description["views"] = file.views();  // the default view first
  return description;
}

std::string formatExrDescription(const json& description) {
  std::string text = fmt::format("{}\n", printableText(description.at("file").get<std::string>()));
  const json& parts = description.at("parts");

  text += fmt::format("parts: {}\n", parts.size());
  for (const json& part : parts)
    text += fmt::format(
        "  {}: {}{}, {}, data window {}, display window {}, {} channels\n", partLabel(part),
        part.contains("view") ? "view " + printableText(part.at("view").get<std::string>()) + ", "
                              : "",
        part.at("compression").get<std::string>(),
        part.at("tiled").get<bool>() ? "tiled" : "scanline", windowText(part.at("dataWindow")),
        windowText(part.at("displayWindow")), part.at("channels").size());
  if (description.contains("views")) {
    std::vector<std::string> views = description.at("views").get<std::vector<std::string>>();
    for (std::string& view : views) view = printableText(view);
    views[0] += " (default)";
    text += fmt::format("views: {}\n", fmt::join(views, ", "));
  }

  const json& layers = description.at("layers");
  text += fmt::format("layers: {}\n", layers.size());
  size_t nameWidth = 5, classWidth = 5, partWidth = 4;
  for (const json& layer : layers) {
    nameWidth = std::max(nameWidth, layerText(layer).size());
    classWidth = std::max(classWidth, layer.at("class").get<std::string>().size());
    partWidth = std::max(partWidth, partsText(layer.at("channels")).size());
  }
  text += fmt::format("  {:<{}}  {:<{}}  {:<{}}  CHANNELS\n", "LAYER", nameWidth, "CLASS",
                      classWidth, "PART", partWidth);
  for (const json& layer : layers)
    text +=
        fmt::format("  {:<{}}  {:<{}}  {:<{}}  {}\n", layerText(layer), nameWidth,
                    layer.at("class").get<std::string>(), classWidth,
                    partsText(layer.at("channels")), partWidth, channelsText(layer.at("channels")));

  // Parts usually share their metadata: later parts list only what differs from part 0.
  for (size_t p = 0; p < parts.size(); ++p) {
    const json& metadata = parts[p].at("metadata");
    if (p == 0) {
      text += fmt::format("metadata of {}:\n", partLabel(parts[p]));
      appendMetadata(text, metadata, nullptr);
    } else {
      text += fmt::format("metadata of {}: as part 0, except:\n", partLabel(parts[p]));
      appendMetadata(text, metadata, &parts[0].at("metadata"));
    }
  }
  return text;
}

}  // namespace pf
