// What mib_glossy_reflection and mib_glossy_refraction declare and read alike:
// the rows they share and the inputs behind them, as illuminationParams() does
// for the illumination shaders.
#pragma once

#include <vector>

#include "shaders/glossy_sampling.h"
#include "shading/param.h"
#include "shading/shader.h"

namespace pf {

// The shared rows, each placed where mental ray declares it.
ParamDecl glossyFalloffParam();     // falloff
ParamDecl glossyEdgeFactorParam();  // edge_factor
// `shaderRows` followed by u_axis, v_axis, dispersion, spectrum (both shaders end so).
std::vector<ParamDecl> glossyParams(std::vector<ParamDecl> shaderRows);

// The per-eval values of the shared inputs, read in one fixed order.
struct GlossySetup {
  GlossySampling sampling;
  TangentFrame frame;
  float maxDistance;  // >= 0
  float falloff;
  float edgeFactor;
  float dispersion;  // in [0, 1]
};

// The inputs both shaders hold: the shared rows plus max_distance, samples,
// u_spread and v_spread (same names, their own docs).
struct GlossyInputs {
  explicit GlossyInputs(const ShaderInputs& in);

  // samples, spreads, axes, then max_distance, falloff, edge_factor, dispersion.
  GlossySetup setup(ShadingContext& ctx) const;
  // The dispersion color of a sample at `offset`; white without dispersion.
  Color tint(float dispersion, Vec2 offset) const;

  Input maxDistance, falloff, edgeFactor, samples, uSpread, vSpread, uAxis, vAxis, dispersion;
  std::vector<Color> spectrum;
};

}  // namespace pf
