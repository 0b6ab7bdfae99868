// The parameter rows and inputs the two glossy shaders share.
#include "shaders/glossy_inputs.h"

#include <algorithm>

#include "shading/shading_context.h"

namespace pf {

ParamDecl glossyFalloffParam() {
  return scalarParam("falloff", 2.f,
                     "Power of the fade: (1 - t / max_distance)^falloff; <= 0 means 2.");
}

ParamDecl glossyEdgeFactorParam() {
  return scalarParam("edge_factor", 5.f,
                     "Narrowness of the edge: edge = (1 + min(dot(I, n), 0))^edge_factor.");
}

std::vector<ParamDecl> glossyParams(std::vector<ParamDecl> shaderRows) {
  std::vector<ParamDecl> rows = std::move(shaderRows);
  rows.push_back(vectorParam("u_axis", Vec3(0.f),
                             "Anisotropy u direction (world); 0 = dP/du, else the object's Z "
                             "axis."));
  rows.push_back(
      vectorParam("v_axis", Vec3(0.f), "Anisotropy v direction (world); 0 = cross(N, u)."));
  rows.push_back(scalarParam("dispersion", 0.f,
                             "Faux chromatic aberration, 0 (none) to 1 (the full spectrum)."));
  rows.push_back(colorArrayParam("spectrum", defaultGlossySpectrum(),
                                 "Colors of the dispersion \"rainbow\", interpolated linearly."));
  return rows;
}

GlossyInputs::GlossyInputs(const ShaderInputs& in)
    : maxDistance(in.get("max_distance")),
      falloff(in.get("falloff")),
      edgeFactor(in.get("edge_factor")),
      samples(in.get("samples")),
      uSpread(in.get("u_spread")),
      vSpread(in.get("v_spread")),
      uAxis(in.get("u_axis")),
      vAxis(in.get("v_axis")),
      dispersion(in.get("dispersion")),
      spectrum(in.get("spectrum").value.colors) {}

GlossySetup GlossyInputs::setup(ShadingContext& ctx) const {
  // Linked inputs are evaluated in this order by both shaders (as before the
  // two shared this code), so their results are unchanged.
  GlossySetup s;
  s.sampling = glossySampling(ctx, samples.integer(), uSpread.scalar(ctx), vSpread.scalar(ctx));
  s.frame = glossyFrame(ctx.hit, s.sampling.uSpread != s.sampling.vSpread, uAxis.vector(ctx),
                        vAxis.vector(ctx));
  s.maxDistance = std::max(0.f, maxDistance.scalar(ctx));
  s.falloff = falloff.scalar(ctx);
  s.edgeFactor = edgeFactor.scalar(ctx);
  s.dispersion = std::clamp(dispersion.scalar(ctx), 0.f, 1.f);
  return s;
}

Color GlossyInputs::tint(float dispersionAmount, Vec2 offset) const {
  return dispersionAmount > 0.f ? dispersionTint(spectrum, dispersionAmount, offset)
                                : Color(1.f, 1.f, 1.f, 1.f);
}

}  // namespace pf
