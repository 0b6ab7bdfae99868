// texture_lookup: a filtered image lookup usable on any color parameter.
// Color textures arrive in the working space (converted once at load by the
// TextureCache); data textures (`data`, or a raw/data color space) stay raw.
#include <fmt/core.h>

#include <filesystem>

#include "core/error.h"
#include "io/texture_cache.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

enum class Projection { Uv, PlanarXY, PlanarXZ, PlanarYZ };

TextureWrap parseWrap(const std::string& node, const std::string& s) {
  if (s == "periodic") return TextureWrap::Periodic;
  if (s == "clamp") return TextureWrap::Clamp;
  if (s == "black") return TextureWrap::Black;
  if (s == "mirror") return TextureWrap::Mirror;
  throw InputError(
      fmt::format("shader '{}': wrap '{}' is not one of periodic, clamp, black, "
                  "mirror",
                  node, s));
}

TextureFilter parseFilter(const std::string& node, const std::string& s) {
  if (s == "smartcubic") return TextureFilter::SmartCubic;
  if (s == "bicubic") return TextureFilter::Bicubic;
  if (s == "bilinear") return TextureFilter::Bilinear;
  if (s == "closest") return TextureFilter::Closest;
  throw InputError(
      fmt::format("shader '{}': filter '{}' is not one of smartcubic, bicubic, "
                  "bilinear, closest",
                  node, s));
}

Projection parseProjection(const std::string& node, const std::string& s) {
  if (s == "uv") return Projection::Uv;
  if (s == "planar_xy") return Projection::PlanarXY;
  if (s == "planar_xz") return Projection::PlanarXZ;
  if (s == "planar_yz") return Projection::PlanarYZ;
  throw InputError(
      fmt::format("shader '{}': projection '{}' is not one of uv, planar_xy, "
                  "planar_xz, planar_yz",
                  node, s));
}

class TextureLookup final : public Shader {
 public:
  TextureLookup(const TextureCache& cache, int handle, TextureLookupOptions options,
                Projection projection, Vec3 scale, Vec3 offset, Color gain)
      : cache_(cache),
        handle_(handle),
        options_(options),
        projection_(projection),
        scale_(scale),
        offset_(offset),
        gain_(gain) {}

  Color eval(ShadingContext& ctx) const override {
    const SurfacePoint& hit = ctx.hit;
    Vec2 coord = hit.uv;
    if (projection_ != Projection::Uv) {
      const Vec3 p = transformPoint(hit.worldToObject, hit.P);
      coord = projection_ == Projection::PlanarXY   ? Vec2(p.x, p.y)
              : projection_ == Projection::PlanarXZ ? Vec2(p.x, p.z)
                                                    : Vec2(p.y, p.z);
    }
    const float s = coord.x * scale_.x + offset_.x;
    const float t = coord.y * scale_.y + offset_.y;
    // The pixel footprint in texture space picks the mip level: uv units per
    // world unit come from dP/du, dP/dv (planar projections: object units).
    float ds = 0.f, dt = 0.f;
    if (hit.footprint > 0.f) {
      const bool uvProjection = projection_ == Projection::Uv;
      const float lu = uvProjection ? length(hit.dPdu) : 1.f;
      const float lv = uvProjection ? length(hit.dPdv) : 1.f;
      if (lu > 0.f) ds = std::abs(scale_.x) * hit.footprint / lu;
      if (lv > 0.f) dt = std::abs(scale_.y) * hit.footprint / lv;
    }
    // uv has v = 0 at the bottom of the image, OIIO's t = 0 at the top.
    const Color c = cache_.lookup(handle_, Vec2(s, 1.f - t), options_, ds, 0.f, 0.f, dt);
    return Color(c.r * gain_.r, c.g * gain_.g, c.b * gain_.b, c.a * gain_.a);
  }

 private:
  const TextureCache& cache_;
  int handle_;
  TextureLookupOptions options_;
  Projection projection_;
  Vec3 scale_, offset_;
  Color gain_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  const std::string& node = inputs.nodeName();
  const std::string& file = inputs.get("file").value.string;
  if (file.empty()) throw InputError(fmt::format("shader '{}': `file` is empty", node));
  if (!build.textures)
    throw RuntimeError(fmt::format("shader '{}': no texture cache to load '{}'", node, file));
  TextureLookupOptions options;
  options.wrap = parseWrap(node, inputs.get("wrap").value.string);
  options.filter = parseFilter(node, inputs.get("filter").value.string);
  const Projection projection = parseProjection(node, inputs.get("projection").value.string);

  std::filesystem::path path(file);
  if (path.is_relative() && !build.sceneDirectory.empty())
    path = std::filesystem::path(build.sceneDirectory) / path;
  int handle;
  try {
    handle = build.textures->acquire(path.string(), inputs.get("colorspace").value.string,
                                     inputs.get("data").boolean());
  } catch (const InputError& e) {
    throw InputError(fmt::format("shader '{}': {}", node, e.what()));
  }
  return std::make_unique<TextureLookup>(
      *build.textures, handle, options, projection, inputs.get("uv_scale").value.vector,
      inputs.get("uv_offset").value.vector, inputs.get("gain").value.color);
}

}  // namespace

const ShaderType& textureLookupType() {
  static const ShaderType type{
      "texture_lookup",
      "Filtered, mip-mapped image lookup in the working space (color) or raw (data).",
      {
          fileParam("file", "Image file; relative paths are relative to the scene file."),
          stringParam("colorspace", "",
                      "Color space of the file; \"\" = the config's file rules, \"raw\" (or any "
                      "data space) = no conversion."),
          booleanParam("data", false, "Data texture (normals, masks): values stay raw."),
          choiceParam("wrap", "periodic", {"periodic", "clamp", "black", "mirror"},
                      "Outside [0,1]: periodic, clamp, black or mirror."),
          choiceParam("filter", "smartcubic", {"smartcubic", "bicubic", "bilinear", "closest"},
                      "Interpolation within a mip level: smartcubic, bicubic, bilinear, closest."),
          choiceParam("projection", "uv", {"uv", "planar_xy", "planar_xz", "planar_yz"},
                      "Coordinates: the surface uv, or planar_xy / planar_xz / planar_yz of the "
                      "object-space position."),
          vectorParam("uv_scale", Vec3(1.f, 1.f, 0.f), "Multiplies the coordinates (x, y)."),
          vectorParam("uv_offset", Vec3(0.f), "Added after uv_scale (x, y)."),
          colorParam("gain", Color(1.f, 1.f, 1.f, 1.f),
                     "Multiplies the looked-up color and alpha (a glTF baseColorFactor)."),
      },
      create,
  };
  return type;
}

}  // namespace pf
