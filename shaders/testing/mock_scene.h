// Test doubles for shader and light unit tests: a SceneServices with a
// configurable light list and occluder, fixed lights, constant shaders and a
// helper that builds ShaderInputs from a type's table. Test-only.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shading/light.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf::testing {

class MockScene : public SceneServices {
 public:
  // Blocks a shadow ray (origin, dir, maxDistance) when it returns true; null: nothing blocks.
  std::function<bool(const Vec3&, const Vec3&, float)> occluder;
  bool shadows = true;
  std::map<int, std::vector<int>> instanceLightLists;
  mutable int occlusionQueries = 0;
  mutable Vec3 lastShadowOrigin{0.f}, lastShadowDir{0.f};
  mutable float lastShadowDistance = 0.f;

  void addLight(std::unique_ptr<Light> light) {
    views_.push_back(light.get());
    owned_.push_back(std::move(light));
  }

  TraceResult trace(const ShadingContext&, const Vec3&, RayKind, float, uint64_t) const override {
    return {};
  }
  bool probe(const Vec3&, const Vec3&, float, float, float, RayKind, ProbeHit&) const override {
    return false;
  }
  bool occluded(const Vec3& origin, const Vec3& dir, float maxDistance,
                float /*time*/) const override {
    ++occlusionQueries;
    lastShadowOrigin = origin;
    lastShadowDir = dir;
    lastShadowDistance = maxDistance;
    return occluder && occluder(origin, dir, maxDistance);
  }
  Color environment(const ShadingContext&, const Vec3&, const Shader*) const override {
    return Color();
  }
  const std::vector<const Light*>& lights() const override { return views_; }
  const std::vector<int>& instanceLights(int instance) const override {
    auto it = instanceLightLists.find(instance);
    return it == instanceLightLists.end() ? none_ : it->second;
  }
  bool shadowsEnabled() const override { return shadows; }
  const Mat4& worldToCamera() const override { return identity_; }
  int maxReflectionDepth() const override { return 2; }
  int maxRefractionDepth() const override { return 2; }
  bool finalGatherEnabled() const override { return false; }

 private:
  std::vector<std::unique_ptr<Light>> owned_;
  std::vector<const Light*> views_;
  std::vector<int> none_;
  Mat4 identity_;
};

// A light from a fixed direction with a fixed color (no shadows, no falloff);
// `samples` > 1 repeats it, and `litSamples` of them reach the point.
class FixedLight : public Light {
 public:
  FixedLight(Vec3 toLight, Color color, int group = -1, int samples = 1, int litSamples = -1)
      : toLight_(normalize(toLight)),
        color_(color),
        samples_(samples),
        lit_(litSamples < 0 ? samples : litSamples) {
    setIdentity("fixed", group);
  }
  int sampleCount() const override { return samples_; }
  bool sample(const ShadingContext& ctx, int index, LightSample& out) const override {
    if (index >= lit_) return false;
    out.color = color_;
    out.direction = toLight_;
    out.distance = 1.f;
    out.dotNL = dot(ctx.hit.N, toLight_);
    return true;
  }

 private:
  Vec3 toLight_;
  Color color_;
  int samples_, lit_;
};

// Returns one color; optionally writes a utility term (to test term isolation).
class ConstantShader : public Shader {
 public:
  explicit ConstantShader(Color c, bool writesOcclusion = false)
      : color_(c), writesOcclusion_(writesOcclusion) {}
  Color eval(ShadingContext& ctx) const override {
    if (writesOcclusion_) ctx.setTerm(Term::Occlusion, Color(9.f, 9.f, 9.f, 9.f));
    return color_;
  }

 private:
  Color color_;
  bool writesOcclusion_;
};

// One parameter override: a literal, a link, or light indices.
struct Arg {
  ParamValue value;
  const Shader* link = nullptr;
  std::vector<int> lights;
};
inline Arg literal(ParamValue v) {
  return Arg{std::move(v), nullptr, {}};
}
inline Arg color(float r, float g, float b) {
  return literal(ParamValue::ofColor(r, g, b));
}
inline Arg scalar(float s) {
  return literal(ParamValue::ofScalar(s));
}
inline Arg integer(int i) {
  return literal(ParamValue::ofInteger(i));
}
inline Arg vector(float x, float y, float z) {
  return literal(ParamValue::ofVector(x, y, z));
}
inline Arg text(std::string s) {
  ParamValue v = ParamValue::ofType(ParamType::String);
  v.string = std::move(s);
  return literal(v);
}
inline Arg linked(const Shader* s) {
  return Arg{ParamValue(), s, {}};
}
inline Arg lightList(std::vector<int> indices) {
  return Arg{ParamValue::ofType(ParamType::LightArray), nullptr, std::move(indices)};
}

// The table's defaults with `args` applied, as the scene builder would pass them.
inline ShaderInputs makeInputs(const ShaderType& type, const std::map<std::string, Arg>& args,
                               const std::string& nodeName = "test_node") {
  std::vector<Input> inputs;
  for (const ParamDecl& d : type.params) {
    Input in;
    in.value = d.defaultValue;
    auto it = args.find(d.name);
    if (it != args.end()) {
      in.isSet = true;
      if (it->second.link) {
        in.link = it->second.link;
      } else {
        in.value = it->second.value;
        in.lightIndices = it->second.lights;
      }
    }
    inputs.push_back(std::move(in));
  }
  for (const auto& [name, arg] : args)
    if (!type.findParam(name)) throw std::logic_error("no parameter " + name);
  return ShaderInputs(nodeName, type.params, std::move(inputs));
}

// A front-facing hit at the origin, N = Ng = +Z, viewed along -Z.
inline SurfacePoint facingHit() {
  SurfacePoint p;
  p.P = Vec3(0.f);
  p.N = p.Ng = Vec3(0.f, 0.f, 1.f);
  p.I = Vec3(0.f, 0.f, -1.f);
  p.dotNd = -1.f;
  p.instance = 0;
  return p;
}

}  // namespace pf::testing
