// mib_fg_occlusion: the occlusion final gathering measured at the point (the
// unoccluded fraction of its gather rays, as gray); with final gathering off,
// `result_when_fg_is_off` (typically a mib_amb_occlusion) instead.
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class MibFgOcclusion final : public Shader {
 public:
  explicit MibFgOcclusion(const ShaderInputs& in) : whenOff_(in.get("result_when_fg_is_off")) {}

  Color eval(ShadingContext& ctx) const override {
    if (!ctx.scene().finalGatherEnabled()) return whenOff_.color(ctx);
    // With final gathering on the parameter is never evaluated. Points that
    // are not gathered (reached by reflections, or gather rays) read as open.
    const FinalGatherResult fg = ctx.finalGather();
    const float occ = fg.valid ? fg.occlusion : 1.f;
    const Color gray(occ, occ, occ, occ);
    ctx.setTerm(Term::Occlusion, gray);
    return gray;
  }

 private:
  Input whenOff_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  return std::make_unique<MibFgOcclusion>(inputs);
}

}  // namespace

const ShaderType& mibFgOcclusionType() {
  static const ShaderType type{
      "mib_fg_occlusion",
      "The occlusion measured by final gathering, as gray; a fallback result when final "
      "gathering is off.",
      {
          colorParam("result_when_fg_is_off", Color(1.f, 1.f, 1.f, 1.f),
                     "Returned when final gathering is off (connect a mib_amb_occlusion); "
                     "never evaluated when it is on."),
      },
      create,
  };
  return type;
}

}  // namespace pf
