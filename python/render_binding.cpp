// passforge.render(): a scene (file or dict) rendered as `passforge render` renders one frame,
// to numpy arrays, optionally written to an EXR (render/shot_render.h).
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "python/bindings.h"
#include "python/convert.h"
#include "python/progress.h"
#include "render/shot_render.h"
#include "shading/light_type.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf::python {
namespace {

// The `set` mapping as --set KEY=VALUE overrides: VALUE is the JSON of the Python value.
std::vector<std::string> setOverrides(const py::object& set) {
  std::vector<std::string> overrides;
  if (set.is_none()) return overrides;
  if (!py::isinstance<py::dict>(set))
    throw py::type_error("set must be a dict mapping scene keys (\"options.samples\") to values");
  for (const auto& [key, value] : set.cast<py::dict>())
    overrides.push_back(py::str(key).cast<std::string>() + "=" + jsonText(value, false));
  return overrides;
}

// "WxH", or a (width, height) pair.
std::string resolutionText(const py::object& resolution) {
  if (resolution.is_none()) return "";
  if (py::isinstance<py::str>(resolution)) return resolution.cast<std::string>();
  const auto size = resolution.cast<std::pair<long long, long long>>();
  return std::to_string(size.first) + "x" + std::to_string(size.second);
}

py::dict statsToPython(const RenderStats& stats) {
  py::dict phases, rays;
  for (const PhaseTime& p : stats.phases) phases[py::str(p.name)] = p.seconds;
  for (size_t k = 0; k < stats.rays.size(); ++k)
    if (stats.rays[k]) rays[toString(static_cast<RayKind>(k))] = stats.rays[k];
  py::dict d;
  d["phases"] = phases;
  d["rays"] = rays;
  d["nonFiniteSamples"] = stats.nonFiniteSamples;
  d["triangles"] = stats.triangles;
  d["instances"] = stats.instances;
  d["lights"] = stats.lights;
  d["tiles"] = stats.tiles;
  d["width"] = stats.width;
  d["height"] = stats.height;
  d["samples"] = stats.samples;
  d["threads"] = stats.threads;
  return d;
}

py::dict frameToPython(RenderedFrame& frame, bool written) {
  RenderImage& image = frame.result.image;
  const int width = image.dataWindow.width(), height = image.dataWindow.height();
  py::dict passes;
  py::list layers;
  for (ImageLayer& layer : image.layers) {
    const int channels = int(layer.channels.size());
    layers.append(layerToPython(layer.name, layer.passClass, layer.channels,
                                std::vector<PixelType>(layer.channels.size(), layer.type)));
    passes[py::str(layer.name)] = pixelsToNumpy(std::move(layer.pixels), height, width, channels);
  }
  py::dict d;
  d["passes"] = passes;
  d["layers"] = layers;
  d["metadata"] = metadataToPython(image.metadata);
  d["dataWindow"] = windowToPython(image.dataWindow);
  d["displayWindow"] = windowToPython(image.displayWindow);
  d["frame"] = frame.frame;
  d["stats"] = statsToPython(frame.result.stats);
  d["warnings"] = py::cast(frame.result.warnings);
  d["droppedBlackPasses"] = py::cast(frame.result.droppedBlackPasses);
  d["output"] = written ? py::object(py::str(frame.outputs.exr)) : py::object(py::none());
  d["preview"] = written && !frame.outputs.preview.empty()
                     ? py::object(py::str(frame.outputs.preview))
                     : py::object(py::none());
  return d;
}

py::dict render(const py::object& scene, const py::object& output, const py::object& preview,
                std::optional<int> samples, const py::object& resolution, int threads,
                std::optional<int> frame, std::optional<std::vector<int>> region,
                const py::object& set, const py::object& baseDir, const py::object& progress) {
  const std::vector<std::string> overrides =
      renderOptionOverrides(setOverrides(set), samples.value_or(0), resolutionText(resolution));
  const bool fromDict = py::isinstance<py::dict>(scene);
  const std::string scenePath = fromDict ? "" : pathOf(scene);
  const std::string sceneText = fromDict ? jsonText(scene) : "";
  const std::string directory = baseDir.is_none() ? "" : pathOf(baseDir);
  if (region && region->size() != 4) throw py::value_error("region must be (x0, y0, x1, y1)");

  ShotRenderSettings settings;
  settings.write = !output.is_none();
  if (settings.write) {
    settings.output = pathOf(output);
    settings.preview = preview.is_none() ? "none" : pathOf(preview);
  }
  settings.threads = threads;
  if (region) settings.region = Region{(*region)[0], (*region)[1], (*region)[2], (*region)[3]};
  PythonProgress reporter(progress);
  settings.onProgress = reporter.callback();

  RenderedFrame rendered;
  {
    py::gil_scoped_release release;
    const SceneFile file = fromDict ? SceneFile(sceneText, "<scene dict>", directory, overrides,
                                                builtinShaders(), builtinLights())
                                    : loadRenderScene(scenePath, overrides);
    ShotRender shot(std::move(settings));
    rendered = shot.render(file, frame.value_or(file.stillFrame()), false, false);
    if (!rendered.outputs.exr.empty()) shot.write(rendered);
  }
  reporter.rethrow();
  py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& w : rendered.result.warnings) warn(w, py::handle(PyExc_RuntimeWarning));
  return frameToPython(rendered, !rendered.outputs.exr.empty());
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("render", &render, py::arg("scene"), py::kw_only(), py::arg("output") = py::none(),
        py::arg("preview") = py::none(), py::arg("samples") = py::none(),
        py::arg("resolution") = py::none(), py::arg("threads") = 0, py::arg("frame") = py::none(),
        py::arg("region") = py::none(), py::arg("set") = py::none(),
        py::arg("base_dir") = py::none(), py::arg("progress") = py::none(),
        R"(Renders one frame of a scene, as `passforge render` does, to numpy arrays.

scene       a scene file path, or a dict in the scene format (docs/scene-format.md); a
            dict's relative files resolve against base_dir (default: the working directory)
output      write the multilayer EXR here (default: nothing is written)
preview     also write this preview image (.png/.jpg/.tif; only with output)
samples     --samples: options.samples
resolution  --resolution: "WxH" or (width, height)
threads     --threads (0: every core)
frame       --frame (default: the scene's still frame, options.frames.start)
region      --region: (x0, y0, x1, y1)
set         --set: {"options.shadows": False, "shaders.floor.params.exponent": 40}; values
            are Python values, passed as JSON
progress    called as progress(done, total) in pixels while rendering

Returns a dict: passes {name: H x W x C float32 array}, layers [{name, class, channels,
types}], metadata {attribute: value}, dataWindow, displayWindow, frame, stats, warnings,
droppedBlackPasses, output, preview. The GIL is released while rendering.
Raises passforge.InputError (bad scene or arguments), passforge.RenderError (I/O).)");
}

}  // namespace pf::python
