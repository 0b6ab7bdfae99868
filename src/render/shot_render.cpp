// The frames of a scene file: outputs checked, built once per shot, rendered, written.
#include "render/shot_render.h"

#include <fmt/core.h>

#include <charconv>
#include <chrono>
#include <string_view>
#include <utility>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/input_file.h"
#include "io/exr_complete.h"
#include "io/preview_writer.h"
#include "merge/tile_merge.h"
#include "passes/pass_layout.h"
#include "scene/frame_motion.h"
#include "scene/gltf_file.h"

namespace pf {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// "WIDTHxHEIGHT", both whole numbers from 1 to 65536 and nothing else.
void parseResolution(const std::string& text, int& width, int& height) {
  const size_t x = text.find_first_of("xX");
  auto whole = [](std::string_view digits, int& out) {
    const char* end = digits.data() + digits.size();
    auto [stop, ec] = std::from_chars(digits.data(), end, out);
    return !digits.empty() && digits.front() != '-' && ec == std::errc() && stop == end &&
           out >= 1 && out <= 65536;
  };
  if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), width) ||
      !whole(std::string_view(text).substr(x + 1), height))
    throw InputError("--resolution '" + text + "' is not WIDTHxHEIGHT with sizes from 1 to 65536");
}

// One frame's files: the names with the frame put in. Several frames need a placeholder
// in each name, or each would overwrite the last.
RenderOutputs frameOutputs(const OutputDesc& outputs, const std::vector<std::string>& lightGroups,
                           int frame, bool sequence) {
  OutputDesc named = outputs;
  if (sequence && !hasFramePattern(outputs.exr))
    throw InputError("rendering several frames to one file '" + outputs.exr +
                     "': put the frame in the name, e.g. -o shot.####.exr (also %04d or $F4)");
  named.exr = expandFramePattern(outputs.exr, frame);
  if (!outputs.preview.empty() && outputs.preview != "none") {
    if (sequence && !hasFramePattern(outputs.preview))
      throw InputError("rendering several frames to one preview '" + outputs.preview +
                       "': put the frame in the name, e.g. --preview shot.####.png");
    named.preview = expandFramePattern(outputs.preview, frame);
  }
  return checkRenderOutputs(named, lightGroups);
}

// Whether a pass of the scene's outputs needs the scene a frame away (motion vectors).
bool writesMotion(const SceneDesc& desc) {
  PassLayoutRequest request{desc.outputs.passes, desc.outputs.pixelTypes, lightGroupNames(desc),
                            desc.outputs.cryptoDepth};
  return PassLayout::resolve(request).needsMotion();
}

}  // namespace

// --resolution becomes options.width/height overrides, so the scene's own limits (the
// pixel count) judge it exactly as they judge the scene file.
std::vector<std::string> renderOptionOverrides(std::vector<std::string> overrides, int samples,
                                               const std::string& resolution) {
  // As an override, --samples is part of the evaluated scene and so of its hash: tiles
  // rendered with other samples do not merge.
  if (samples != 0) {
    if (samples < 0 || samples > 65536)
      throw InputError(fmt::format("--samples {} is not in 1..65536", samples));
    overrides.push_back(fmt::format("options.samples={}", samples));
  }
  if (!resolution.empty()) {
    int width = 0, height = 0;
    parseResolution(resolution, width, height);
    overrides.push_back(fmt::format("options.width={}", width));
    overrides.push_back(fmt::format("options.height={}", height));
  }
  return overrides;
}

void checkRenderSceneFile(const std::string& path) {
  // Not /dev/zero, not 40 GB; a glTF scene carries its geometry, so it has the mesh limit.
  checkInputFile(path, "scene file", isGltfPath(path) ? Limit::ObjFile : Limit::SceneFile);
}

SceneFile loadRenderScene(const std::string& path, const std::vector<std::string>& overrides,
                          const SceneRegistries& registries) {
  checkRenderSceneFile(path);
  return SceneFile::load(path, overrides, registries.shaders, registries.lights);
}

ShotRender::ShotRender(ShotRenderSettings settings, const SceneRegistries& registries)
    : settings_(std::move(settings)), builder_(registries.shaders) {}

RenderedFrame ShotRender::render(const SceneFile& file, int frame, bool sequence, bool fresh) {
  RenderedFrame out;
  out.frame = frame;
  auto t0 = Clock::now();
  SceneDesc desc = file.at(frame);
  if (!settings_.output.empty()) desc.outputs.exr = settings_.output;
  if (!settings_.preview.empty()) desc.outputs.preview = settings_.preview;
  out.exrOptions = desc.outputs.write;
  validateExrWriteOptions(out.exrOptions);
  out.display = desc.options.color.display;
  out.view = desc.options.color.view;
  if (settings_.write) {
    // Before building and rendering: a bad output name must cost neither, nor touch old files.
    out.outputs = frameOutputs(desc.outputs, lightGroupNames(desc), frame, sequence);
    if (settings_.skipExisting && exrReadsBackComplete(out.outputs.exr)) {
      out.skipped = true;
      return out;
    }
    createOutputFolder(out.outputs.exr);
    if (!out.outputs.preview.empty()) createOutputFolder(out.outputs.preview);
  }
  const FrameMotion motion = frameMotion(file, desc, writesMotion(desc));
  double parseSeconds = secondsSince(t0);

  auto t1 = Clock::now();
  if (!built_ || fresh) {
    built_ = builder_.build(desc, motion);
  } else {
    const SceneAnimation& a = file.animation();
    builder_.update(*built_, desc, motion,
                    a.animatesUnder("/shaders") || a.animatesUnder("/lights") ||
                        a.animatesUnder("/environment"));
  }
  double buildSeconds = secondsSince(t1);

  RenderJobOptions options;
  options.threads = settings_.threads;
  options.progress = settings_.progress;
  options.onProgress = settings_.onProgress;
  // A shot keeps one channel layout on every frame (Nuke reads a sequence's layers from
  // its first frame); a still leaves out black passes it did not name.
  options.dropBlackPasses = !sequence && !desc.options.frames.endGiven;
  options.region = settings_.region;
  std::string tile;
  if (!settings_.tile.empty()) {
    int index = 0, count = 0;
    parseTileSpec(settings_.tile, index, count);
    const Box2i band = tileBand(index, count, desc.options.width, desc.options.height);
    options.region = Region{band.minX, band.minY, band.maxX, band.maxY};
    tile = fmt::format("{}/{}", index, count);
  }
  out.result = renderBuiltScene(desc, *built_, options);
  // What passforge merge checks the tiles of a frame by (with the scene hash and frame).
  if (!tile.empty()) out.result.image.metadata.strings["passforge/tile"] = tile;
  RenderStats& stats = out.result.stats;
  stats.phases.insert(stats.phases.begin(), {{"parse", parseSeconds}, {"build", buildSeconds}});
  return out;
}

void ShotRender::write(RenderedFrame& frame) const {
  auto t0 = Clock::now();
  writeExr(frame.outputs.exr, frame.result.image, frame.exrOptions);
  if (!frame.outputs.preview.empty())
    writePreview(frame.outputs.preview, frame.result.image, *built_->color, frame.display,
                 frame.view);
  frame.result.stats.phases.push_back({"write", secondsSince(t0)});
}

}  // namespace pf
