// Final gathering: a one-bounce diffuse gather at camera hits. Cosine-weighted
// rays from the point, each hit shaded with direct lighting only (the hit's
// context is marked so shaders there do not gather again), the environment on
// a miss or beyond the max distance.
#pragma once

#include "shading/shading_context.h"

namespace pf {

class RenderScene;

// Whether ctx is a point final gathering serves: gathering on, a camera-depth
// point (no reflection/refraction above it), not itself a gather ray's hit.
bool isFinalGatherPoint(const RenderScene& scene, const ShadingContext& ctx);

// The gather at ctx's point; invalid (no irradiance, occlusion 1) where
// isFinalGatherPoint() is false.
FinalGatherResult gatherFinal(const RenderScene& scene, const ShadingContext& ctx);

}  // namespace pf
