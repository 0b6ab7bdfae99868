// passforge.read() and passforge.info(): the layers of an EXR as numpy arrays, and the
// description `passforge info --json` prints (io/exr_reader.h, io/exr_describe.h).
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <memory>
#include <unordered_map>

#include "core/error.h"
#include "io/exr_describe.h"
#include "io/exr_reader.h"
#include "python/arguments.h"
#include "python/bindings.h"
#include "python/results.h"

namespace pf::python {
namespace {

// An input file that cannot be opened is the user's to fix, as for `passforge info`.
std::unique_ptr<ExrFile> openInput(const std::string& path) {
  try {
    return ExrFile::open(path);
  } catch (const RuntimeError& e) {
    throw InputError(e.what());
  }
}

py::dict metadataOf(const PartInfo& part) {
  py::dict d = metadataToPython(part.metadata);
  for (const auto& [name, attribute] : part.otherAttributes) d[py::str(name)] = attribute.value;
  return d;
}

// The layers asked for, in that order: a bare name is the default view's, "diffuse (right)"
// a view's. One lookup table, not a search of every layer per name.
std::vector<const LayerInfo*> selectLayers(const ExrFile& exr, const std::string& file,
                                           const std::vector<std::string>& names) {
  // As ExrFile::findLayer: a bare name is the default view's layer, else the one in no view.
  const std::string defaultView = exr.views().empty() ? "" : exr.views().front();
  std::unordered_map<std::string, const LayerInfo*> byName, inNoView, byLabel;
  for (const LayerInfo& l : exr.layers()) {
    if (l.view == defaultView) byName.emplace(l.name, &l);
    if (l.view.empty()) inNoView.emplace(l.name, &l);
    if (!l.view.empty()) byLabel.emplace(layerLabel(l), &l);
  }
  auto lookUp = [](const auto& table, const std::string& key) -> const LayerInfo* {
    auto it = table.find(key);
    return it == table.end() ? nullptr : it->second;
  };
  std::vector<const LayerInfo*> layers;
  for (const std::string& name : names) {
    const LayerInfo* layer = lookUp(byName, name);
    if (!layer) layer = lookUp(inNoView, name);
    if (!layer) layer = lookUp(byLabel, name);
    if (!layer) {
      std::string known;
      for (const LayerInfo& l : exr.layers()) known += (known.empty() ? "" : ", ") + layerLabel(l);
      throw InputError("'" + file + "' has no layer '" + name + "' (it has " + known + ")");
    }
    layers.push_back(layer);
  }
  return layers;
}

// The pixels of `layers`, one H x W x C buffer each. The layers of one part are read together,
// in strips: each read decodes the part's chunks once for all of its layers, where one read
// per layer decoded every chunk once per layer (quadratic in the layers of a part).
std::vector<std::vector<float>> readLayers(const ExrFile& exr,
                                           const std::vector<const LayerInfo*>& layers) {
  constexpr size_t kStripValues = size_t(1) << 22;  // floats read at once (16 MB)
  std::vector<std::vector<float>> pixels(layers.size());
  std::map<int, std::vector<size_t>> byPart;  // layer indices by the part of their channels
  for (size_t i = 0; i < layers.size(); ++i) byPart[layers[i]->channels.front().part].push_back(i);
  for (const auto& [part, indices] : byPart) {
    const Box2i& window = exr.parts()[size_t(part)].dataWindow;
    const size_t width = size_t(window.width()), height = size_t(window.height());
    std::vector<const ChannelInfo*> channels;
    for (size_t i : indices) {
      for (const ChannelInfo& c : layers[i]->channels) channels.push_back(&c);
      pixels[i].resize(width * height * layers[i]->channels.size());
    }
    const size_t rowValues = std::max<size_t>(1, width * channels.size());
    const size_t stripRows = std::max<size_t>(1, kStripValues / rowValues);
    std::vector<float> strip;
    for (size_t y0 = 0; y0 < height; y0 += stripRows) {
      const size_t y1 = std::min(height, y0 + stripRows);
      exr.readChannels(channels, int(y0), int(y1), strip);
      // Each pixel of the strip holds every layer's channels one after another.
      size_t first = 0;  // of the layer's channels in a strip pixel
      for (size_t i : indices) {
        const size_t count = layers[i]->channels.size();
        float* out = pixels[i].data() + y0 * width * count;
        for (size_t p = 0; p < (y1 - y0) * width; ++p)
          std::copy_n(&strip[p * channels.size() + first], count, out + p * count);
        first += count;
      }
    }
  }
  return pixels;
}

py::dict read(const py::object& path, const py::object& only) {
  const ReadArguments a = readArguments(path, only);
  std::unique_ptr<ExrFile> exr;
  std::vector<const LayerInfo*> layers;
  std::vector<std::vector<float>> pixels;
  {
    py::gil_scoped_release release;
    exr = openInput(a.path);
    if (a.layers) {
      layers = selectLayers(*exr, a.path, *a.layers);
    } else {
      for (const LayerInfo& layer : exr->layers()) layers.push_back(&layer);
    }
    pixels = readLayers(*exr, layers);
  }
  py::dict passes;
  py::list layerList;
  for (size_t i = 0; i < layers.size(); ++i) {
    const LayerInfo& layer = *layers[i];
    std::vector<std::string> names;
    std::vector<PixelType> types;
    for (const ChannelInfo& c : layer.channels) {
      names.push_back(c.shortName);
      types.push_back(c.type);
    }
    const Box2i& window = exr->parts()[size_t(layer.channels.front().part)].dataWindow;
    py::dict entry = layerToPython(layer.name, layer.passClass, names, types);
    entry["part"] = layer.channels.front().part;
    if (!layer.view.empty()) entry["view"] = layer.view;
    layerList.append(entry);
    passes[py::str(layerLabel(layer))] =
        pixelsToNumpy(std::move(pixels[i]), window.height(), window.width(), int(names.size()));
  }
  const PartInfo& first = exr->parts().front();
  py::dict d;
  d["file"] = pathToPython(a.path);
  d["passes"] = passes;
  d["layers"] = layerList;
  d["metadata"] = metadataOf(first);
  d["dataWindow"] = windowToPython(first.dataWindow);
  d["displayWindow"] = windowToPython(first.displayWindow);
  return d;
}

py::object info(const py::object& path) {
  const std::string file = infoArguments(path);
  nlohmann::json description;
  {
    py::gil_scoped_release release;
    description = describeExrFile(file);
  }
  return toPython(description);
}

}  // namespace

void bindExr(py::module_& m) {
  m.def("read", &read, py::arg("path"), py::kw_only(), py::arg("layers") = py::none(),
        R"(Reads the layers of an OpenEXR (single- or multi-part, any writer) as numpy arrays.

layers  names of the layers to read (default: every layer)

Returns a dict: file, passes {name: H x W x C float32 array over the layer's part's data
window}, layers [{name, class, channels, types, part}], metadata {attribute: value} and the
dataWindow and displayWindow of the first part. Raises passforge.InputError for a missing,
unreadable or non-EXR file or an unknown layer.)");
  m.def("info", &info, py::arg("path"),
        R"(The description `passforge info --json` prints, as a dict {file, parts, layers}
(docs/exr-layout.md). Raises passforge.InputError for a missing, unreadable or non-EXR file.)");
}

}  // namespace pf::python
