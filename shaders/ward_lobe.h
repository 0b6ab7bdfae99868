// Ward's anisotropic glossy lobe, shared by mib_illum_ward and mib_illum_ward_deriv.
#pragma once

#include "shaders/illumination.h"

namespace pf {

class WardLobe final : public SpecularLobe {
 public:
  // `u`, `v`: unit tangents (brushing frame); ignored when shinyU == shinyV.
  WardLobe(const Color& glossy, float shinyU, float shinyV, const Vec3& u, const Vec3& v)
      : glossy_(glossy), shinyU_(shinyU), shinyV_(shinyV), u_(u), v_(v) {}

  Color eval(const LobeGeometry& g) const override {
    // Non-positive shininess would mean an infinitely wide lobe of zero height.
    if (shinyU_ <= 0.f || shinyV_ <= 0.f || g.dotNV <= 0.f || g.dotNL <= 0.f) return Color();
    const Vec3 H = normalize(g.V + g.L);
    const float hn = dot(g.N, H);
    if (hn <= 0.f) return Color();
    float exponent;
    if (shinyU_ == shinyV_) {
      exponent = shinyU_ * shinyU_ * (1.f - hn * hn) / (hn * hn);  // tan^2 / alpha^2
    } else {
      const float hu = dot(H, u_) * shinyU_, hv = dot(H, v_) * shinyV_;
      exponent = (hu * hu + hv * hv) / (hn * hn);
    }
    // alpha = 1 / shiny, so 1 / (alpha_u alpha_v) = shinyU * shinyV.
    const float k = g.dotNL * shinyU_ * shinyV_ * std::exp(-exponent) /
                    (4.f * kPi * std::sqrt(g.dotNL * g.dotNV));
    return glossy_ * k;
  }

 private:
  Color glossy_;
  float shinyU_, shinyV_;
  Vec3 u_, v_;
};

}  // namespace pf
