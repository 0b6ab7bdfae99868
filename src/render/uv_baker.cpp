// `passforge bake`: evaluates a shader node over an instance's uv space.
#include "render/uv_baker.h"

#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/hash.h"
#include "core/progress.h"

namespace pf {
namespace {

constexpr uint64_t kBakePatternKey = 0x62616b655f747831ull;  // "bake_tx1"
// A texel is touched when the triangle comes within its half-diagonal of the center.
const float kTouchRadius = 0.5f * std::sqrt(2.f);

// Which surface point shades one texel.
struct TexelSource {
  float distance = std::numeric_limits<float>::infinity();  // texel units, 0 = center inside
  int triangle = -1;
  float b1 = 0.f, b2 = 0.f;  // barycentrics of corners 1 and 2
  int insideCount = 0;       // triangles whose interior holds the center
};

// The texel center's uv: row 0 is the top of the image, where v = 1 (the
// orientation texture_lookup reads).
Vec2 texelUv(int x, int y, int res) {
  return Vec2((static_cast<float>(x) + 0.5f) / static_cast<float>(res),
              1.f - (static_cast<float>(y) + 0.5f) / static_cast<float>(res));
}

// Closest point of triangle (a, b, c) to p, as barycentrics (b1 on b, b2 on c).
void closestOnTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, float& b1,
                       float& b2) {
  // Ericson, Real-Time Collision Detection 5.1.5, in 2D.
  const Vec2 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.f && d2 <= 0.f) {
    b1 = 0.f;
    b2 = 0.f;
    return;
  }
  const Vec2 bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.f && d4 <= d3) {
    b1 = 1.f;
    b2 = 0.f;
    return;
  }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) {
    b1 = d1 / (d1 - d3);
    b2 = 0.f;
    return;
  }
  const Vec2 cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.f && d5 <= d6) {
    b1 = 0.f;
    b2 = 1.f;
    return;
  }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) {
    b1 = 0.f;
    b2 = d2 / (d2 - d6);
    return;
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) {
    b2 = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    b1 = 1.f - b2;
    return;
  }
  const float denom = 1.f / (va + vb + vc);
  b1 = vb * denom;
  b2 = vc * denom;
}

Vec2 cornerUv(const TriangleMesh& m, size_t tri, int k) {
  if (!m.uvs.empty()) return m.uvs[m.attributeIndex(tri, k)];
  return k == 0 ? Vec2(0.f, 0.f) : k == 1 ? Vec2(1.f, 0.f) : Vec2(0.f, 1.f);
}

// Rasterizes every uv triangle: each touched texel keeps its nearest triangle.
std::vector<TexelSource> rasterize(const TriangleMesh& m, int res) {
  std::vector<TexelSource> texels(static_cast<size_t>(res) * static_cast<size_t>(res));
  const float r = static_cast<float>(res);
  for (size_t tri = 0; tri < m.triangleCount(); ++tri) {
    // In texel units, y down like the image rows.
    Vec2 t[3];
    for (int k = 0; k < 3; ++k) {
      Vec2 uv = cornerUv(m, tri, k);
      t[k] = Vec2(uv.x * r, (1.f - uv.y) * r);
    }
    const float area = (t[1] - t[0]).cross(t[2] - t[0]);
    if (std::abs(area) < 1e-12f) continue;  // no uv area: nothing to bake
    const float minX = std::min({t[0].x, t[1].x, t[2].x}) - kTouchRadius;
    const float maxX = std::max({t[0].x, t[1].x, t[2].x}) + kTouchRadius;
    const float minY = std::min({t[0].y, t[1].y, t[2].y}) - kTouchRadius;
    const float maxY = std::max({t[0].y, t[1].y, t[2].y}) + kTouchRadius;
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - 0.5f)));
    const int x1 = std::min(res - 1, static_cast<int>(std::ceil(maxX - 0.5f)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - 0.5f)));
    const int y1 = std::min(res - 1, static_cast<int>(std::ceil(maxY - 0.5f)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        float b1, b2;
        closestOnTriangle(p, t[0], t[1], t[2], b1, b2);
        const Vec2 q = t[0] * (1.f - b1 - b2) + t[1] * b1 + t[2] * b2;
        float dist = (p - q).length();
        if (dist > kTouchRadius) continue;
        TexelSource& s =
            texels[static_cast<size_t>(y) * static_cast<size_t>(res) + static_cast<size_t>(x)];
        const bool inside = dist < 1e-6f;
        if (inside) {
          dist = 0.f;
          // Strictly inside (not on a shared edge): a second one means overlapping uvs.
          const float w0 = 1.f - b1 - b2;
          if (b1 > 1e-4f && b2 > 1e-4f && w0 > 1e-4f) ++s.insideCount;
        }
        if (dist < s.distance) {
          s.distance = dist;
          s.triangle = static_cast<int>(tri);
          s.b1 = b1;
          s.b2 = b2;
        }
      }
  }
  return texels;
}

// The shading point of a mesh at barycentrics (b1, b2) of a triangle, seen
// along -N (from the side its normal points to).
SurfacePoint meshPoint(const TriangleMesh& m, const RenderInstance& inst, size_t tri, float b1,
                       float b2) {
  const uint32_t* idx = &m.indices[3 * tri];
  const Vec3 &p0 = m.positions[idx[0]], &p1 = m.positions[idx[1]], &p2 = m.positions[idx[2]];
  const float b0 = 1.f - b1 - b2;
  SurfacePoint s;
  const Vec3 Pobj = b0 * p0 + b1 * p1 + b2 * p2;
  const Vec3 NgObj = cross(p1 - p0, p2 - p0);
  Vec3 NsObj = m.normals.empty() ? NgObj
                                 : b0 * m.normals[m.attributeIndex(tri, 0)] +
                                       b1 * m.normals[m.attributeIndex(tri, 1)] +
                                       b2 * m.normals[m.attributeIndex(tri, 2)];
  if (NsObj.length2() == 0.f) NsObj = NgObj;
  s.P = transformPoint(inst.objectToWorld, Pobj);
  s.N = normalize(transformNormal(inst.worldToObject, NsObj));
  s.Ng = normalize(transformNormal(inst.worldToObject, NgObj));
  if (dot(s.Ng, s.N) < 0.f) s.Ng = -s.Ng;  // the side the shading normal faces
  const Vec2 t0 = cornerUv(m, tri, 0), t1 = cornerUv(m, tri, 1), t2 = cornerUv(m, tri, 2);
  s.uv = b0 * t0 + b1 * t1 + b2 * t2;
  const Vec2 d1 = t1 - t0, d2 = t2 - t0;
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const float det = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(det) > 1e-12f) {
    s.dPdu = transformDir(inst.objectToWorld, (e1 * d2.y - e2 * d1.y) / det);
    s.dPdv = transformDir(inst.objectToWorld, (e2 * d1.x - e1 * d2.x) / det);
  }
  return s;
}

// A sphere point at uv (the renderer's parameterization: u longitude around
// +Y from +X toward -Z, v colatitude from +Y).
SurfacePoint spherePoint(float radius, const RenderInstance& inst, const Vec2& uv) {
  const float phi = 2.f * kPi * uv.x, theta = kPi * uv.y;
  const float st = std::sin(theta), ct = std::cos(theta);
  const float sp = std::sin(phi), cp = std::cos(phi);
  const Vec3 n(st * cp, ct, -st * sp);
  SurfacePoint s;
  s.P = transformPoint(inst.objectToWorld, n * radius);
  s.N = s.Ng = normalize(transformNormal(inst.worldToObject, n));
  s.uv = uv;
  s.dPdu = transformDir(inst.objectToWorld, 2.f * kPi * radius * Vec3(-st * sp, 0.f, -st * cp));
  s.dPdv = transformDir(inst.objectToWorld, kPi * radius * Vec3(ct * cp, -st, -ct * sp));
  return s;
}

int materialOf(const RenderScene& scene, const RenderInstance& inst, const Geometry& g,
               int triangle) {
  if (inst.material >= 0) return inst.material;
  const int slot = g.kind == Geometry::Kind::Mesh && triangle >= 0
                       ? g.mesh.materialSlot(static_cast<size_t>(triangle))
                       : -1;
  const int m = slot >= 0 ? inst.slotMaterials[static_cast<size_t>(slot)] : inst.defaultMaterial;
  return m >= 0 && m < static_cast<int>(scene.materials().size()) ? m : -1;
}

Color sanitized(Color c) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(c[i])) c[i] = 0.f;
  return c;
}

// Grows the filled region by `rings` texels: an empty texel takes the mean of
// its filled 8-neighbours of the previous ring.
size_t dilate(std::vector<Color>& texels, std::vector<char>& filled, int res, int rings) {
  size_t added = 0;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<Color> next = texels;
    std::vector<char> nextFilled = filled;
    bool grew = false;
    for (int y = 0; y < res; ++y)
      for (int x = 0; x < res; ++x) {
        const size_t i = static_cast<size_t>(y) * static_cast<size_t>(res) + static_cast<size_t>(x);
        if (filled[i]) continue;
        Color sum(0.f, 0.f, 0.f, 0.f);
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= res || ny >= res) continue;
            const size_t j =
                static_cast<size_t>(ny) * static_cast<size_t>(res) + static_cast<size_t>(nx);
            if (!filled[j]) continue;
            sum += texels[j];
            ++n;
          }
        if (n == 0) continue;
        next[i] = sum / static_cast<float>(n);
        nextFilled[i] = 1;
        ++added;
        grew = true;
      }
    texels.swap(next);
    filled.swap(nextFilled);
    if (!grew) break;
  }
  return added;
}

}  // namespace

std::string addDefaultBakeShader(SceneDesc& desc, int samples) {
  ShaderDesc s;
  s.name = kDefaultBakeShader;
  s.type = "mib_amb_occlusion";
  s.params["output_mode"].value = ParamValue::ofInteger(2);
  s.params["occlusion_in_alpha"].value = ParamValue::ofBoolean(true);
  s.params["samples"].value = ParamValue::ofInteger(samples);
  s.where = desc.options.where;
  desc.shaders.push_back(std::move(s));
  return kDefaultBakeShader;
}

BakeResult bakeInstance(const RenderScene& scene, int instance, const Shader& shader,
                        const BakeSettings& settings) {
  if (instance < 0 || instance >= static_cast<int>(scene.instances().size()))
    throw InputError(fmt::format("no instance {} to bake", instance));
  if (settings.resolution < 1 || settings.resolution > 16384)
    throw InputError(fmt::format("bake resolution {} is not in 1..16384", settings.resolution));
  if (settings.dilation < 0 || settings.dilation > 1024)
    throw InputError(fmt::format("bake dilation {} is not in 0..1024", settings.dilation));
  const RenderInstance& inst = scene.instances()[static_cast<size_t>(instance)];
  const Geometry& geom = scene.object(inst.object);
  const int res = settings.resolution;
  const size_t count = static_cast<size_t>(res) * static_cast<size_t>(res);

  BakeResult result;
  std::vector<TexelSource> sources;
  if (geom.kind == Geometry::Kind::Mesh) {
    if (geom.mesh.uvs.empty() && geom.mesh.triangleCount() > 1)
      throw InputError(fmt::format(
          "instance '{}' cannot be baked: its mesh has no uv layout (every triangle would "
          "cover the same texels)",
          inst.name));
    sources = rasterize(geom.mesh, res);
  }

  const RayCounts before = scene.rayCounts();
  std::vector<Color> texels(count);
  std::vector<char> filled(count, 0);
  const int threads = settings.threads > 0 ? settings.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  ProgressReporter progress("bake", size_t(res), settings.progress, "rows");
  arena.execute([&] {
    tbb::parallel_for(0, res, [&](int y) {
      struct Advance {  // however the row ends
        ProgressReporter& p;
        ~Advance() { p.advance(); }
      } advance{progress};
      for (int x = 0; x < res; ++x) {
        const size_t i = static_cast<size_t>(y) * static_cast<size_t>(res) + static_cast<size_t>(x);
        SurfacePoint p;
        int triangle = -1;
        if (geom.kind == Geometry::Kind::Sphere) {
          p = spherePoint(geom.radius, inst, texelUv(x, y, res));
        } else {
          const TexelSource& s = sources[i];
          if (s.triangle < 0) continue;
          triangle = s.triangle;
          p = meshPoint(geom.mesh, inst, static_cast<size_t>(s.triangle), s.b1, s.b2);
        }
        p.I = -p.N;
        p.dotNd = -1.f;
        p.t = 1.f;
        p.instance = instance;
        p.label = inst.label;
        p.material = materialOf(scene, inst, geom, triangle);
        p.objectToWorld = inst.objectToWorld;
        p.worldToObject = inst.worldToObject;
        ShadingContext ctx(scene, SampleKey::forPixel(x, y).with(kBakePatternKey), 0);
        ctx.hit = p;
        if (p.material >= 0)
          ctx.materialEnvironment = scene.materials()[static_cast<size_t>(p.material)].environment;
        texels[i] = sanitized(shader.eval(ctx));
        filled[i] = 1;
      }
    });
  });
  progress.finish();
  const RayCounts after = scene.rayCounts();
  for (size_t k = 0; k < after.size(); ++k) result.rays[k] = after[k] - before[k];

  for (char f : filled) result.coveredTexels += f ? 1 : 0;
  for (const TexelSource& s : sources) result.overlapTexels += s.insideCount > 1 ? 1 : 0;
  result.dilatedTexels = dilate(texels, filled, res, settings.dilation);

  RenderImage& image = result.image;
  image.displayWindow = image.dataWindow = Box2i::fromOriginSize(0, 0, res, res);
  ImageLayer layer;
  layer.name = "beauty";
  layer.channels = {"R", "G", "B", "A"};
  // Bare RGBA, as textures are read, but not a beauty: raw values like the bent_normal and
  // occlusion passes (class utility), so info and diff treat it as such.
  layer.passClass = PassClass::Utility;
  layer.type = settings.pixelType;
  layer.pixels.resize(count * 4);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < 4; ++c) layer.pixels[i * 4 + static_cast<size_t>(c)] = texels[i][c];
  image.layers.push_back(std::move(layer));
  image.colorInteropId = "data";  // raw values (directions, occlusion), not colors
  ImageMetadata& md = image.metadata;
  md.strings["software"] = "passforge " PASSFORGE_VERSION;
  md.strings["passforge/bake/instance"] = inst.name;
  md.strings["passforge/bake/shader"] = shader.name();
  md.ints["passforge/bake/resolution"] = res;
  md.ints["passforge/bake/dilation"] = settings.dilation;
  return result;
}

}  // namespace pf
