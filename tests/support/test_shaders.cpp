// Small test shaders and scenes for render-core tests.
#include "support/test_shaders.h"

#include <limits>

#include "shaders/registry.h"
#include "shading/shading_context.h"

namespace pf::testing {
namespace {

class FacingShader : public Shader {
 public:
  explicit FacingShader(const ShaderInputs& in) : color_(in.get("color")), n_(in.get("samples")) {}
  Color eval(ShadingContext& ctx) const override {
    Color c = color_.color(ctx);
    Color diffuse = c * std::abs(dot(ctx.hit.N, ctx.hit.I));
    diffuse.a = 1.f;
    float s = 0.f;
    uint32_t n = static_cast<uint32_t>(n_.integer());
    for (uint32_t i = 0; i < n; ++i) {
      Vec2 u = ctx.sample2D(nodeId(), SamplePurpose::User, i, n);
      s += u.x * u.y;
    }
    Color spec = Color::gray(n ? 0.1f * s / n : 0.f);
    ctx.addTerm(Term::Diffuse, diffuse);
    ctx.addTerm(Term::Specular, spec);
    return diffuse + spec;
  }
  bool writesLightingTerms() const override { return true; }

 private:
  Input color_;  // copies: ShaderInputs is gone after the factory returns
  Input n_;
};

class NanShader : public Shader {
 public:
  explicit NanShader(const ShaderInputs&) {}
  Color eval(ShadingContext&) const override {
    return Color(std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.25f, 1.f);
  }
};

class EmitShader : public Shader {
 public:
  explicit EmitShader(const ShaderInputs& in) : color_(in.get("color")) {}
  Color eval(ShadingContext& ctx) const override { return color_.color(ctx); }

 private:
  Input color_;
};

const ShaderType kFacing{
    "test_facing",
    "test",
    {colorParam("color", Color(0.8f, 0.8f, 0.8f, 1.f), ""), integerParam("samples", 4, "")},
    [](const ShaderInputs& in, const ShaderBuildContext&) {
      return std::unique_ptr<Shader>(new FacingShader(in));
    }};
const ShaderType kNan{
    "test_nan", "test", {}, [](const ShaderInputs& in, const ShaderBuildContext&) {
      return std::unique_ptr<Shader>(new NanShader(in));
    }};
const ShaderType kEmit{"test_emit",
                       "test",
                       {colorParam("color", Color(1, 1, 1, 1), "")},
                       [](const ShaderInputs& in, const ShaderBuildContext&) {
                         return std::unique_ptr<Shader>(new EmitShader(in));
                       }};

}  // namespace

const ShaderRegistry& testShaders() {
  // The production shaders too: OBJ materials become mib_illum_phong nodes.
  static const ShaderRegistry registry([] {
    std::vector<const ShaderType*> types = builtinShaders().types();
    types.insert(types.end(), {&kFacing, &kNan, &kEmit});
    return types;
  }());
  return registry;
}

SceneDesc cornellTestScene(int width, int height, int samples) {
  SceneDesc d;
  d.file = "test";
  d.directory = ".";
  d.options.width = width;
  d.options.height = height;
  d.options.samples = samples;
  d.options.tileSize = 8;
  d.camera.eye = Vec3(0.f, 1.f, 3.4f);
  d.camera.target = Vec3(0.f, 1.f, 0.f);
  d.camera.fovDegrees = 40.f;

  ShaderDesc facing{"facing", "test_facing", {}, {}};
  ShaderDesc red{"red", "test_facing", {}, {}};
  red.params["color"].value = ParamValue::ofColor(0.9f, 0.1f, 0.1f);
  d.shaders = {facing, red};
  d.materials = {MaterialDesc{"walls", "facing", "", {}}, MaterialDesc{"ball", "red", "", {}}};

  ObjectDesc box;
  box.name = "box";
  box.type = "mesh";
  box.file = PASSFORGE_SHARED_DIR "/scenes/cornell/CornellBox-Original.obj";
  ObjectDesc ball;
  ball.name = "ball";
  ball.type = "sphere";
  ball.radius = 0.3f;
  d.objects = {box, ball};

  InstanceDesc boxInst;
  boxInst.name = "box";
  boxInst.object = "box";
  boxInst.material = "walls";
  InstanceDesc ballInst;
  ballInst.name = "ball";
  ballInst.object = "ball";
  ballInst.material = "ball";
  ballInst.transform.setTranslation(Vec3(0.3f, 0.3f, 0.3f));
  ballInst.label = 7;
  d.instances = {boxInst, ballInst};
  d.outputs.passes = {"beauty", "lighting", "data"};
  return d;
}

}  // namespace pf::testing
