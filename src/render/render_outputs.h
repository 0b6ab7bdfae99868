// Where a render writes (the EXR and its preview), decided and checked before anything is
// built or rendered, so a bad output name fails in a second and leaves every file as it was.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace pf {

struct RenderOutputs {
  std::string exr;
  std::string preview;  // "" = no preview
};

// The preview a scene's outputs ask for: `preview`, "" for "none", else the EXR name
// with .png.
std::string previewPathOf(const OutputDesc& outputs);

// The checks, with InputError naming what is wrong:
// - the EXR name ends in .exr (`-o beauty.png` would name the EXR and its default
//   preview the same file);
// - the preview has a display-image extension (.png, .jpg, .jpeg, .tif, .tiff);
// - a preview needs a beauty pass among the passes written (`lightGroups` resolve the
//   "light_groups" group);
// - neither is an existing FIFO, device or directory, and they are not the same file.
RenderOutputs checkRenderOutputs(const OutputDesc& outputs,
                                 const std::vector<std::string>& lightGroups);

}  // namespace pf
