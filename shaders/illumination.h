// What the six mib_illum_* shaders share: the ambient/diffuse parameters, the
// light list (`mode` + `lights`) and the light loop that writes the ambient,
// diffuse and specular terms (and their light-group shares). A model adds only
// its parameter rows and its specular lobe.
#pragma once

#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "shading/light.h"
#include "shading/shader.h"

namespace pf {

// The `mode` values of a light list.
enum class LightListMode : int {
  Explicit = 0,   // exactly the lights named in `lights`
  Inclusive = 1,  // the global list, restricted to `lights`
  Exclusive = 2,  // the global list without `lights`
  Global = 4,     // the global list; `lights` is ignored
};

// Resolves `mode`/`lights` against the global list of a shaded point (the
// instance's light list, or every light when the instance has none).
class LightSelection {
 public:
  // Throws InputError for a mode other than 0, 1, 2, 4 (naming `nodeName`).
  LightSelection(int mode, std::vector<int> listed, int lightCount, const std::string& nodeName);

  LightListMode mode() const { return mode_; }
  // The indices (into the scene's lights) to loop over at a point whose
  // instance has the light list `instanceLights` (empty = all lights).
  // Inclusive/exclusive filtering happens in uses(); candidates() may return more.
  const std::vector<int>& candidates(const std::vector<int>& instanceLights) const;
  bool uses(int lightIndex) const;

 private:
  LightListMode mode_;
  std::vector<int> listed_;
  std::vector<char> isListed_;  // by light index
  std::vector<int> allLights_;
};

// The geometry a specular lobe sees for one light sample.
struct LobeGeometry {
  Vec3 N;       // shading normal (faces the viewer)
  Vec3 V;       // toward the viewer, -I
  Vec3 L;       // toward the light
  float dotNL;  // > 0
  float dotNV;  // may be <= 0 at silhouettes with bumped normals
};

// A model's specular term for one light sample, with the specular (or glossy)
// color already applied. Built on the stack once per eval from the inputs.
class SpecularLobe {
 public:
  virtual ~SpecularLobe() = default;
  virtual Color eval(const LobeGeometry& g) const = 0;
};

// The parameter rows every illumination shader starts with / ends with.
std::vector<ParamDecl> illuminationLeadingParams();   // ambience, ambient, diffuse
std::vector<ParamDecl> illuminationTrailingParams();  // mode, lights
// leading + model + trailing, in the order mental ray declares them.
std::vector<ParamDecl> illuminationParams(std::vector<ParamDecl> modelParams);

class IlluminationShader : public Shader {
 public:
  IlluminationShader(const ShaderInputs& inputs, const ShaderBuildContext& build);
  bool writesLightingTerms() const override { return true; }

 protected:
  // ambience * ambient + the light loop with `lobe` (nullptr: diffuse only).
  // Records the terms at primary hits; returns their sum with alpha 1.
  Color illuminate(ShadingContext& ctx, const SpecularLobe* lobe) const;

 private:
  Input ambience_, ambient_, diffuse_;
  LightSelection lights_;
};

// A unit tangent for anisotropic lobes: `preferred` made perpendicular to N,
// else dP/du made perpendicular to N, else any tangent of N.
Vec3 tangentFrameU(const Vec3& N, const Vec3& preferred, const Vec3& dPdu);

// Beckmann D times the Cook-Torrance G over (pi dot(N,V) dot(N,L)), the
// Fresnel-free part of cooktorr/blinn; 0 for roughness <= 0 or dot(N,V) <= 0.
// `dotVH` receives dot(V, H) for the Fresnel factor.
float microfacetTerm(const LobeGeometry& g, float roughness, float& dotVH);

// Unpolarized Fresnel reflectance of a dielectric with index `ior` (>= 1) at
// cos(angle) `c` between the view direction and the microfacet normal.
float dielectricFresnel(float c, float ior);

}  // namespace pf
