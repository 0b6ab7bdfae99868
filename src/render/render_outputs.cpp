// The render's output names checked before rendering: EXR extension, preview format and
// beauty, non-regular destinations, the two outputs being one file.
#include "render/render_outputs.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_output.h"
#include "core/error.h"
#include "io/display_image.h"
#include "io/exr_writer.h"
#include "passes/pass_layout.h"

namespace pf {

namespace fs = std::filesystem;

std::string previewPathOf(const OutputDesc& outputs) {
  if (outputs.preview == "none") return "";
  if (!outputs.preview.empty()) return outputs.preview;
  return fs::path(outputs.exr).replace_extension(".png").string();
}

RenderOutputs checkRenderOutputs(const OutputDesc& outputs,
                                 const std::vector<std::string>& lightGroups) {
  RenderOutputs out{outputs.exr, previewPathOf(outputs)};
  checkExrOutputPath(out.exr, "the EXR output (-o or outputs.exr)",
                     "the preview image is named with --preview or outputs.preview");
  if (out.preview.empty()) return out;

  checkDisplayImagePath(out.preview, 8);
  const PassLayout layout =
      PassLayout::resolve({outputs.passes, outputs.pixelTypes, lightGroups, outputs.cryptoDepth});
  if (std::none_of(layout.passes().begin(), layout.passes().end(),
                   [](const PassDef& p) { return p.passClass == PassClass::Beauty; }))
    throw InputError(fmt::format(
        "the preview '{}' shows the beauty pass, which outputs.passes does not write: add "
        "\"beauty\" to the passes or give --preview none",
        out.preview));
  checkOutputPath(out.preview);
  std::error_code ec;
  if (resolveOutputPath(out.exr) == resolveOutputPath(out.preview) ||
      fs::equivalent(out.exr, out.preview, ec))
    throw InputError(fmt::format("the EXR output '{}' and the preview '{}' are the same file",
                                 out.exr, out.preview));
  return out;
}

}  // namespace pf
