// Small shaders and scenes for tests of the render core that must not depend
// on the production shader library.
#pragma once

#include "scene/scene_desc.h"
#include "shading/shader.h"

namespace pf::testing {

// "test_facing": diffuse term = color * |dot(N, I)|, plus a sampler-driven
// specular term (mean of n 2D samples) so patterns are exercised.
// "test_nan": returns NaN in red (to test sanitizing).
// "test_emit": not decomposed (its result goes to the emission pass).
const ShaderRegistry& testShaders();

// A Cornell box from ../shared with a sphere, every instance with a test material.
SceneDesc cornellTestScene(int width, int height, int samples);

}  // namespace pf::testing
