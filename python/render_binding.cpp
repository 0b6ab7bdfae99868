// passforge.render(): a scene (file or dict) rendered as `passforge render` renders one frame,
// to numpy arrays, optionally written to an EXR (render/shot_render.h).
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "python/arguments.h"
#include "python/bindings.h"
#include "python/progress.h"
#include "python/results.h"
#include "render/shot_render.h"
#include "shaders/registry.h"
#include "shading/light_type.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf::python {
namespace {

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
  d["output"] = written ? py::object(pathToPython(frame.outputs.exr)) : py::object(py::none());
  d["preview"] = written && !frame.outputs.preview.empty()
                     ? py::object(pathToPython(frame.outputs.preview))
                     : py::object(py::none());
  return d;
}

py::dict render(const py::object& scene, const py::object& output, const py::object& preview,
                const py::object& samples, const py::object& resolution, const py::object& threads,
                const py::object& frame, const py::object& region, const py::object& set,
                const py::object& baseDir, const py::object& progress) {
  const RenderArguments a = renderArguments(scene, output, preview, samples, resolution, threads,
                                            frame, region, set, baseDir);
  const std::vector<std::string> overrides =
      renderOptionOverrides(a.overrides, a.samples, a.resolution);
  ShotRenderSettings settings;
  settings.write = a.output.has_value();
  if (settings.write) {
    settings.output = *a.output;
    settings.preview = a.preview.value_or("none");
  }
  settings.threads = a.threads;
  if (a.region)
    settings.region = Region{(*a.region)[0], (*a.region)[1], (*a.region)[2], (*a.region)[3]};
  PythonProgress reporter(progressArgument(progress));
  settings.onProgress = reporter.callback();

  RenderedFrame rendered;
  {
    py::gil_scoped_release release;
    const SceneFile file = a.scenePath.empty()
                               ? SceneFile(a.sceneText, "<scene dict>", a.baseDir, overrides,
                                           builtinShaders(), builtinLights())
                               : loadRenderScene(a.scenePath, overrides, builtinRegistries());
    ShotRender shot(std::move(settings), builtinRegistries());
    rendered = shot.render(file, a.frame.value_or(file.stillFrame()), false, false);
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
        py::arg("resolution") = py::none(), py::arg("threads") = py::int_(0),
        py::arg("frame") = py::none(), py::arg("region") = py::none(), py::arg("set") = py::none(),
        py::arg("base_dir") = py::none(), py::arg("progress") = py::none(),
        R"(Renders one frame of a scene, as `passforge render` does, to numpy arrays.

scene       a scene file path, or a dict in the scene format (docs/scene-format.md); a
            dict's relative files resolve against base_dir (default: the working directory)
output      write the multilayer EXR here (default: nothing is written)
preview     also write this preview image (.png/.jpg/.tif; only with output)
samples     --samples: options.samples
resolution  --resolution: "WxH" or (width, height)
threads     --threads: 0 (every core) to 1024
frame       --frame (default: the scene's still frame, options.frames.start)
region      --region: (x0, y0, x1, y1)
set         --set: {"options.shadows": False, "shaders.floor.params.exponent": 40}; values
            are Python values, passed as JSON
progress    called as progress(done, total) in pixels while rendering

Returns a dict: passes {name: H x W x C float32 array}, layers [{name, class, channels,
types}], metadata {attribute: value}, dataWindow, displayWindow, frame, stats, warnings,
droppedBlackPasses, output, preview. The GIL is released while rendering.
Raises passforge.InputError (bad scene or arguments, each named with the form it accepts),
passforge.RenderError (I/O).)");
}

}  // namespace pf::python
