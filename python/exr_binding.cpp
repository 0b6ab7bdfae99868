// passforge.read() and passforge.info(): the layers of an EXR as numpy arrays, and the
// description `passforge info --json` prints (io/exr_reader.h, io/exr_describe.h).
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "core/error.h"
#include "io/exr_describe.h"
#include "io/exr_reader.h"
#include "python/bindings.h"
#include "python/convert.h"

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

py::dict read(const py::object& path, std::optional<std::vector<std::string>> only) {
  const std::string file = pathOf(path);
  std::unique_ptr<ExrFile> exr;
  std::vector<const LayerInfo*> layers;
  std::vector<std::vector<float>> pixels;
  {
    py::gil_scoped_release release;
    exr = openInput(file);
    if (only) {
      for (const std::string& name : *only) {
        const LayerInfo* layer = exr->findLayer(name);  // a bare name: the default view
        for (const LayerInfo& l : exr->layers())
          if (!layer && !l.view.empty() && layerLabel(l) == name) layer = &l;  // "diffuse (right)"
        if (!layer) {
          std::string known;
          for (const LayerInfo& l : exr->layers())
            known += (known.empty() ? "" : ", ") + layerLabel(l);
          throw InputError("'" + file + "' has no layer '" + name + "' (it has " + known + ")");
        }
        layers.push_back(layer);
      }
    } else {
      for (const LayerInfo& layer : exr->layers()) layers.push_back(&layer);
    }
    for (const LayerInfo* layer : layers) {
      std::vector<const ChannelInfo*> channels;
      for (const ChannelInfo& c : layer->channels) channels.push_back(&c);
      const Box2i& window = exr->parts()[size_t(layer->channels.front().part)].dataWindow;
      pixels.emplace_back();
      exr->readChannels(channels, 0, window.height(), pixels.back());
    }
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
  d["file"] = file;
  d["passes"] = passes;
  d["layers"] = layerList;
  d["metadata"] = metadataOf(first);
  d["dataWindow"] = windowToPython(first.dataWindow);
  d["displayWindow"] = windowToPython(first.displayWindow);
  return d;
}

py::object info(const py::object& path) {
  const std::string file = pathOf(path);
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
