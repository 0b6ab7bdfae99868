// Baking: evaluates a shader node over one instance's uv space into a texture
// (mental ray's lightmap writing). Texels the instance's triangles touch are
// shaded at the nearest surface point (conservative coverage, so bilinear
// lookups at triangle borders read valid data), then `dilation` rings of
// texels grow outward across the uv seams.
#pragma once

#include <string>

#include "io/image_types.h"
#include "render/render_scene.h"
#include "scene/scene_desc.h"

namespace pf {

struct BakeSettings {
  int resolution = 512;                    // texels per side (square)
  int dilation = 4;                        // rings of empty texels filled from their neighbours
  int threads = 0;                         // 0 = all cores
  PixelType pixelType = PixelType::Float;  // of the written layer
  bool progress = false;                   // texel rows baked, on stderr (core/progress.h)
};

struct BakeResult {
  RenderImage image;         // one RGBA layer ("beauty": plain R, G, B, A)
  size_t coveredTexels = 0;  // shaded on the surface
  size_t dilatedTexels = 0;  // filled by dilation
  size_t overlapTexels = 0;  // texel centers inside more than one uv triangle
  RayCounts rays{};          // rays the bake traced, by kind
};

// The name of the node addDefaultBakeShader() adds.
inline constexpr const char* kDefaultBakeShader = "passforge_bake_bent_normals";

// Adds the default bake node to `desc`: a mib_amb_occlusion with its table's
// defaults except output_mode 2 (world-space bent normals), occlusion in
// alpha and `samples` probes. Returns its name.
std::string addDefaultBakeShader(SceneDesc& desc, int samples);

// Bakes `shader` over instance `instance` of `scene` (mesh objects with a uv
// layout, quads, spheres). Sampling is keyed by texel, so the result does not
// depend on threads. Throws InputError for an instance that cannot be baked.
BakeResult bakeInstance(const RenderScene& scene, int instance, const Shader& shader,
                        const BakeSettings& settings);

}  // namespace pf
