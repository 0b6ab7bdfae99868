// glTF 2.0 through tinygltf (Debian's shared library, built with its stb image loader; the
// images are never decoded here: textures are read by the TextureCache from their files or
// from the embedded bytes). tinygltf checks the JSON; everything it leaves unchecked (indices
// into arrays, byte ranges of accessors, the node graph) is checked here before use.
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#include "scene/gltf_file.h"

#include <fmt/core.h>
#include <tiny_gltf.h>

#include <Imath/ImathMatrix.h>
#include <Imath/ImathQuat.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/input_file.h"
#include "core/json_source.h"
#include "core/limits.h"
#include "scene/gltf_json.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using Mat4d = Imath::M44d;

// --- Files: every file tinygltf reads goes through the input-file checks. ---

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void*) {
  try {
    std::string bytes = readInputFile(path, "glTF file", Limit::ObjFile);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& e) {
    if (err) *err += e.message() + "\n";
    return false;
  }
}

bool fileExists(const std::string& path, void*) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// No ~ or $VAR expansion (tinygltf's default runs wordexp on names from the file).
std::string keepPath(const std::string& path, void*) {
  return path;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "passforge does not write glTF files\n";
  return false;
}

// Images stay encoded: embedded ones (a GLB buffer view, a data: URI) are kept by index.
struct EmbeddedImages {
  std::map<int, std::shared_ptr<const std::string>> bytes;
};

bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  if (image->uri.empty() || image->uri.rfind("data:", 0) == 0)
    static_cast<EmbeddedImages*>(user)->bytes[index] = std::make_shared<const std::string>(
        reinterpret_cast<const char*>(bytes), static_cast<size_t>(std::max(size, 0)));
  return true;
}

std::string extensionOfImage(const std::string& bytes) {
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG", 4) == 0) return ".png";
  if (bytes.size() >= 3 && std::memcmp(bytes.data(), "\xFF\xD8\xFF", 3) == 0) return ".jpg";
  return "";
}

// tinygltf's error text: its lines, each cut (they quote values whole, a 5 MiB data URI
// among them), and at most a few of them.
std::string libraryMessage(const std::string& err) {
  constexpr size_t kMaxLines = 4;
  std::vector<std::string> lines;
  size_t total = 0;
  for (size_t start = 0; start < err.size();) {
    size_t end = err.find('\n', start);
    if (end == std::string::npos) end = err.size();
    if (end > start) {
      ++total;
      if (lines.size() < kMaxLines) lines.push_back(cutMessage(err.substr(start, end - start)));
    }
    start = end + 1;
  }
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "; ") + l;
  if (total > lines.size()) out += fmt::format(" (and {} more)", total - lines.size());
  return out;
}

// --- Transforms: glTF is column-vector, column-major; passforge row-vector (p' = p M). ---

// A column-major column-vector matrix is, read in order, its row-vector transpose.
Mat4d rowVectorMatrix(const std::vector<double>& m) {
  Mat4d r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i][j] = m[static_cast<size_t>(4 * i + j)];
  return r;
}

Mat4 toFloat(const Mat4d& m) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i][j] = static_cast<float>(m[i][j]);
  return r;
}

// --- Accessors ---

size_t componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

size_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// One component as a number: floats as they are, integers as they are or, `normalized`, as
// glTF maps them to [0, 1] / [-1, 1].
double readComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    default: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Names made unique in the order they come: "cube", "cube.2", "cube.3". Each base name
// remembers the next suffix to try, so n copies of one name take O(n) lookups, not O(n^2)
// (20 000 nodes called "cube" took over 30 s).
class UniqueNames {
 public:
  std::string make(const std::string& name) {
    if (used_.insert(name).second) return name;
    int& next = nextSuffix_.try_emplace(name, 2).first->second;
    std::string candidate;
    do candidate = fmt::format("{}.{}", name, next++);
    while (!used_.insert(candidate).second);
    return candidate;
  }

 private:
  std::unordered_set<std::string> used_;
  std::unordered_map<std::string, int> nextSuffix_;
};

}  // namespace

struct GltfFile::Impl {
  std::string path;
  std::unique_ptr<GltfJson> json;  // the file's JSON as written: field checks, locations
  tinygltf::Model model;
  EmbeddedImages images;
  std::vector<std::string> meshNames;
  std::unordered_map<std::string, int> meshByName;  // findMesh, for files of many meshes
  std::vector<MeshMaterial> materials;
  std::vector<GltfMeshNode> meshNodes;
  std::vector<Mat4d> meshNodeWorld;  // meshNodes' transforms in double, for flattened()
  std::vector<GltfCamera> cameras;
  std::vector<GltfLight> lights;
  UniqueNames lightNames;  // lights() names are unique
  int defaultScene = -1;   // the scene traversed, -1 when the file has none

  // At the glTF pointer `pointer`, with its line:column in the file.
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    json->fail(pointer, what);
  }

  // The accessor's elements as doubles, `components` per element, every byte range checked.
  // `ref` is the pointer of the value that names the accessor, `what` says what it is.
  std::vector<double> readAccessor(int index, const std::vector<size_t>& allowedComponents,
                                   const std::string& ref, const std::string& what) const {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
      fail(ref, fmt::format("{}: accessor {} is not in the file ({} accessors)", what, index,
                            model.accessors.size()));
    const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
    const std::string at = fmt::format("/accessors/{}", index);
    const std::string name = fmt::format("{} (accessor {})", what, index);
    if (a.sparse.isSparse) fail(at + "/sparse", name + ": sparse accessors are not supported");
    const size_t components = componentCount(a.type);
    if (std::find(allowedComponents.begin(), allowedComponents.end(), components) ==
        allowedComponents.end())
      fail(at + "/type", name + ": its element type does not fit");
    const size_t bytes = componentBytes(a.componentType);
    if (bytes == 0)
      fail(at + "/componentType",
           fmt::format("{}: component type {} is not valid", name, a.componentType));
    std::vector<double> out;
    if (a.count == 0) return out;
    if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model.bufferViews.size())
      fail(at, fmt::format("{}: buffer view {} is not in the file", name, a.bufferView));
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
    const std::string viewAt = fmt::format("/bufferViews/{}", a.bufferView);
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
      fail(viewAt + "/buffer", fmt::format("{}: buffer {} is not in the file", name, view.buffer));
    const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(view.buffer)].data;
    const size_t element = components * bytes;
    const size_t stride = view.byteStride ? view.byteStride : element;
    if (stride < element)
      fail(viewAt + "/byteStride", name + ": its byte stride is smaller than one element");
    // The last element must end inside the view, and the view inside its buffer.
    const uint64_t count = a.count;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(viewAt + "/byteLength",
           fmt::format("{}: buffer view {} runs past the end of buffer {} ({} bytes)", name,
                       a.bufferView, view.buffer, data.size()));
    if (a.byteOffset > view.byteLength || count > (view.byteLength - a.byteOffset) / stride + 1 ||
        a.byteOffset + (count - 1) * stride + element > view.byteLength)
      fail(at + "/count",
           fmt::format("{}: {} elements run past the end of buffer view {} ({} bytes)", name, count,
                       a.bufferView, view.byteLength));
    out.resize(count * components);
    const unsigned char* base = data.data() + view.byteOffset + a.byteOffset;
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < components; ++c)
        out[i * components + c] =
            readComponent(base + i * stride + c * bytes, a.componentType, a.normalized);
    return out;
  }

  // --- Materials ---

  // `ref`: the texture reference's pointer.
  GltfImage textureImage(const tinygltf::TextureInfo& info, const std::string& ref) const {
    GltfImage image;
    if (info.index < 0) return image;
    if (static_cast<size_t>(info.index) >= model.textures.size())
      fail(ref + "/index", fmt::format("texture {} is not in the file", info.index));
    const int source = model.textures[static_cast<size_t>(info.index)].source;
    if (source < 0 || static_cast<size_t>(source) >= model.images.size())
      fail(fmt::format("/textures/{}", info.index),
           fmt::format("the texture's image {} is not in the file", source));
    const tinygltf::Image& img = model.images[static_cast<size_t>(source)];
    auto embedded = images.bytes.find(source);
    if (embedded != images.bytes.end()) {
      image.bytes = embedded->second;
      image.extension = extensionOfImage(*image.bytes);
      if (image.extension.empty())
        fail(fmt::format("/images/{}", source),
             fmt::format("embedded image {} is neither PNG nor JPEG", source));
    } else {
      // tinygltf has percent-decoded nothing: the URI is relative to the glTF file.
      fs::path file(img.uri);
      image.file = (file.is_absolute() ? file : fs::path(path).parent_path() / file)
                       .lexically_normal()
                       .string();
      std::error_code ec;
      if (!fs::is_regular_file(image.file, ec))  // else the texture cache says it, unlocated
        fail(fmt::format("/images/{}/uri", source),
             fmt::format("the image file {} is not there (or not a regular file)",
                         jsonExcerpt(nlohmann::json(image.file), 200)));
    }
    return image;
  }

  static double number(const tinygltf::Value& object, const char* key, double otherwise) {
    if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber()) return otherwise;
    return object.Get(key).GetNumberAsDouble();
  }

  static const tinygltf::Value* extension(const tinygltf::Material& m, const char* name) {
    auto it = m.extensions.find(name);
    return it == m.extensions.end() ? nullptr : &it->second;
  }

  Color colorOf(const std::vector<double>& v, size_t size, const std::string& pointer) const {
    if (v.size() != size) fail(pointer, fmt::format("needs {} numbers, has {}", size, v.size()));
    return Color(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                 size == 4 ? static_cast<float>(v[3]) : 1.f);
  }

  void readMaterials() {
    UniqueNames used;
    for (size_t i = 0; i < model.materials.size(); ++i) {
      const tinygltf::Material& m = model.materials[i];
      GltfMaterial g;
      g.name = used.make(m.name.empty() ? fmt::format("material{}", i) : m.name);
      const std::string at = fmt::format("/materials/{}", i);
      const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
      g.baseColor = colorOf(pbr.baseColorFactor, 4, at + "/pbrMetallicRoughness/baseColorFactor");
      g.baseColorTexture =
          textureImage(pbr.baseColorTexture, at + "/pbrMetallicRoughness/baseColorTexture");
      g.metallic = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
      g.roughness = static_cast<float>(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
      if (!m.emissiveFactor.empty())
        g.emission = colorOf(m.emissiveFactor, 3, at + "/emissiveFactor");
      if (const tinygltf::Value* s = extension(m, "KHR_materials_specular")) {
        float factor = static_cast<float>(number(*s, "specularFactor", 1.0));
        Color color(1.f, 1.f, 1.f, 1.f);
        if (s->Has("specularColorFactor") && s->Get("specularColorFactor").IsArray() &&
            s->Get("specularColorFactor").ArrayLen() == 3)
          for (int c = 0; c < 3; ++c) {
            const tinygltf::Value& v = s->Get("specularColorFactor").Get(c);
            (&color.r)[c] = v.IsNumber() ? static_cast<float>(v.GetNumberAsDouble()) : 1.f;
          }
        g.specularColor = Color(color.r * factor, color.g * factor, color.b * factor, 1.f);
      }
      if (const tinygltf::Value* e = extension(m, "KHR_materials_ior"))
        g.ior = static_cast<float>(std::max(number(*e, "ior", 1.5), 1.0));
      if (const tinygltf::Value* e = extension(m, "KHR_materials_emissive_strength")) {
        float strength = static_cast<float>(std::max(number(*e, "emissiveStrength", 1.0), 0.0));
        g.emission =
            Color(g.emission.r * strength, g.emission.g * strength, g.emission.b * strength, 1.f);
      }
      materials.emplace_back(std::move(g));
    }
  }

  // --- The node graph ---

  Mat4d localMatrix(const tinygltf::Node& n, size_t index) const {
    const std::string at = fmt::format("/nodes/{}", index);
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16) fail(at + "/matrix", "a matrix needs 16 numbers");
      const Mat4d m = rowVectorMatrix(n.matrix);
      // glTF's matrices are affine: column-major, so the last row is elements 3, 7, 11, 15.
      if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        fail(at + "/matrix",
             "not an affine matrix: elements 3, 7 and 11 must be 0 and 15 must be 1");
      return m;
    }
    Mat4d s, r, t;  // identity
    if (!n.scale.empty()) {
      if (n.scale.size() != 3) fail(at + "/scale", "a scale needs 3 numbers");
      s.setScale(Imath::V3d(n.scale[0], n.scale[1], n.scale[2]));
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4) fail(at + "/rotation", "a rotation needs 4 numbers");
      // glTF stores (x, y, z, w); Imath's quaternion rotates row vectors.
      Imath::Quatd q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      if (q.length() <= 0.0) fail(at + "/rotation", "its rotation quaternion is zero");
      r = q.normalized().toMatrix44();
    }
    if (!n.translation.empty()) {
      if (n.translation.size() != 3) fail(at + "/translation", "a translation needs 3 numbers");
      t.setTranslation(Imath::V3d(n.translation[0], n.translation[1], n.translation[2]));
    }
    return s * r * t;  // row vectors: scale, then rotate, then translate
  }

  // Where a node's transform is singular (a zero scale, or a matrix of determinant 0): the
  // pointer of the value, or "" when it is invertible. Meshes and cameras under it cannot be
  // placed (passforge needs invertible transforms), so the error names this value.
  std::string singularPart(const tinygltf::Node& n, size_t index, const Mat4d& local) const {
    const std::string at = fmt::format("/nodes/{}", index);
    if (!n.matrix.empty())
      return std::fabs(local.determinant()) < 1e-30 ? at + "/matrix" : std::string();
    for (size_t k = 0; k < n.scale.size(); ++k)
      if (n.scale[k] == 0.0) return fmt::format("{}/scale/{}", at, k);
    return "";
  }

  static Mat4 withoutScale(const Mat4d& m) {
    Mat4d r = m;
    for (int row = 0; row < 3; ++row) {
      Imath::V3d axis(r[row][0], r[row][1], r[row][2]);
      double len = axis.length();
      if (len > 0.0)
        for (int c = 0; c < 3; ++c) r[row][c] /= len;
    }
    return toFloat(r);
  }

  void traverse() {
    if (model.scenes.empty()) {
      // No scene: every root node (a node nobody lists as a child) is shown.
      std::vector<bool> child(model.nodes.size(), false);
      for (const tinygltf::Node& n : model.nodes)
        for (int c : n.children)
          if (c >= 0 && static_cast<size_t>(c) < child.size()) child[static_cast<size_t>(c)] = true;
      std::vector<int> roots;
      std::vector<std::string> refs;
      for (size_t i = 0; i < child.size(); ++i)
        if (!child[i]) {
          roots.push_back(static_cast<int>(i));
          refs.push_back(fmt::format("/nodes/{}", i));
        }
      traverseFrom(roots, refs);
      return;
    }
    int scene = model.defaultScene;
    if (scene >= 0 && static_cast<size_t>(scene) >= model.scenes.size())
      fail("/scene",
           fmt::format("scene {} is not in the file ({} scenes)", scene, model.scenes.size()));
    if (scene < 0) scene = 0;
    defaultScene = scene;
    const std::vector<int>& roots = model.scenes[static_cast<size_t>(scene)].nodes;
    std::vector<std::string> refs;
    for (size_t k = 0; k < roots.size(); ++k)
      refs.push_back(fmt::format("/scenes/{}/nodes/{}", scene, k));
    traverseFrom(roots, refs);
  }

  // The world transform of node `index` as floats, or an error naming the value that makes it
  // unusable: `singular` (the nearest singular transform on its path from the root), or the
  // node when its transforms multiply out of float range.
  Mat4 worldOf(size_t index, const Mat4d& world, const std::string& singular,
               const char* what) const {
    if (!singular.empty())
      fail(singular, fmt::format("the transform is singular (a zero scale?), so the {} of node "
                                 "{} cannot be placed",
                                 what, index));
    const Mat4 m = toFloat(world);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (!std::isfinite(m[i][j]))
          fail(fmt::format("/nodes/{}", index),
               fmt::format("the world transform of node {} is out of float range", index));
    return m;
  }

  // Depth first with an explicit stack; a node reached twice (a cycle, or a child of two
  // parents, both invalid glTF) is an error, so the walk ends. `refs` are the pointers of
  // the values that list the roots.
  void traverseFrom(const std::vector<int>& roots, const std::vector<std::string>& refs) {
    std::vector<bool> seen(model.nodes.size(), false);
    UniqueNames meshNodeNames;
    struct Item {
      int node;
      Mat4d parent;
      std::string ref;       // the value that lists the node
      std::string singular;  // the nearest singular transform above, or ""
    };
    std::vector<Item> stack;
    for (size_t k = roots.size(); k-- > 0;) stack.push_back({roots[k], Mat4d(), refs[k], ""});
    while (!stack.empty()) {
      Item item = std::move(stack.back());
      stack.pop_back();
      if (item.node < 0 || static_cast<size_t>(item.node) >= model.nodes.size())
        fail(item.ref,
             fmt::format("node {} is not in the file ({} nodes)", item.node, model.nodes.size()));
      const size_t index = static_cast<size_t>(item.node);
      if (seen[index])
        fail(item.ref,
             fmt::format("node {} is reached twice (a cycle, or a child of two parents)", index));
      seen[index] = true;
      const tinygltf::Node& n = model.nodes[index];
      const Mat4d local = localMatrix(n, index);
      const Mat4d world = local * item.parent;
      const std::string singular =
          item.singular.empty() ? singularPart(n, index, local) : item.singular;
      if (n.mesh >= 0) {
        if (static_cast<size_t>(n.mesh) >= model.meshes.size())
          fail(fmt::format("/nodes/{}/mesh", index),
               fmt::format("mesh {} is not in the file", n.mesh));
        GltfMeshNode m;
        m.name = meshNodeNames.make(n.name.empty() ? fmt::format("node{}", index) : n.name);
        m.mesh = n.mesh;
        m.node = static_cast<int>(index);
        m.objectToWorld = worldOf(index, world, singular, "mesh");
        meshNodes.push_back(std::move(m));
        meshNodeWorld.push_back(world);
      }
      if (n.camera >= 0) addCamera(n, index, world, singular);
      auto light = n.extensions.find("KHR_lights_punctual");
      if (light != n.extensions.end()) addLight(light->second, index, world);
      for (size_t k = n.children.size(); k-- > 0;)
        stack.push_back(
            {n.children[k], world, fmt::format("/nodes/{}/children/{}", index, k), singular});
    }
  }

  void addCamera(const tinygltf::Node& n, size_t index, const Mat4d& world,
                 const std::string& singular) {
    if (static_cast<size_t>(n.camera) >= model.cameras.size())
      fail(fmt::format("/nodes/{}/camera", index),
           fmt::format("camera {} is not in the file", n.camera));
    const tinygltf::Camera& c = model.cameras[static_cast<size_t>(n.camera)];
    const std::string at = fmt::format("/cameras/{}", n.camera);
    GltfCamera cam;
    cam.name = !n.name.empty()   ? n.name
               : !c.name.empty() ? c.name
                                 : fmt::format("camera{}", n.camera);
    cam.node = static_cast<int>(index);
    cam.camera = n.camera;
    worldOf(index, world, singular, "camera");
    cam.cameraToWorld = withoutScale(world);
    if (c.type == "orthographic") {
      cam.orthographic = true;
      if (!(c.orthographic.ymag > 0.0)) fail(at + "/orthographic/ymag", "ymag must be > 0");
      if (!(c.orthographic.xmag > 0.0)) fail(at + "/orthographic/xmag", "xmag must be > 0");
      cam.orthoHeight = static_cast<float>(2.0 * c.orthographic.ymag);
      cam.aspectRatio = static_cast<float>(c.orthographic.xmag / c.orthographic.ymag);
    } else {
      const double yfov = c.perspective.yfov;
      if (!(yfov > 0.0 && yfov < 3.14159))
        fail(at + "/perspective/yfov", fmt::format("yfov {} is not in (0, pi)", yfov));
      cam.yfovDegrees = static_cast<float>(yfov * 180.0 / 3.14159265358979323846);
      cam.aspectRatio = static_cast<float>(std::max(c.perspective.aspectRatio, 0.0));
    }
    cameras.push_back(std::move(cam));
  }

  void addLight(const tinygltf::Value& ext, size_t index, const Mat4d& world) {
    const std::string ref = fmt::format("/nodes/{}/extensions/KHR_lights_punctual", index);
    if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsInt())
      fail(ref, "KHR_lights_punctual needs an integer `light`");
    const int li = ext.Get("light").GetNumberAsInt();
    if (li < 0 || static_cast<size_t>(li) >= model.lights.size())
      fail(ref + "/light",
           fmt::format("light {} is not in the file ({} lights)", li, model.lights.size()));
    const tinygltf::Light& l = model.lights[static_cast<size_t>(li)];
    const std::string at = fmt::format("/extensions/KHR_lights_punctual/lights/{}", li);
    GltfLight g;
    // The node's name is the one artists see (Blender's object); then the light's own.
    const std::string& node = model.nodes[index].name;
    g.name = lightNames.make(!node.empty()     ? node
                             : !l.name.empty() ? l.name
                                               : fmt::format("light{}", li));
    g.node = static_cast<int>(index);
    g.light = li;
    g.type = l.type;
    if (g.type != "point" && g.type != "spot" && g.type != "directional")
      fail(at + "/type", fmt::format("light type {} is not point, spot or directional",
                                     jsonExcerpt(nlohmann::json(l.type))));
    if (!l.color.empty()) g.color = colorOf(l.color, 3, at + "/color");
    g.intensity = static_cast<float>(std::max(l.intensity, 0.0));
    g.innerConeDegrees = static_cast<float>(l.spot.innerConeAngle * 180.0 / 3.14159265358979323846);
    g.outerConeDegrees = static_cast<float>(l.spot.outerConeAngle * 180.0 / 3.14159265358979323846);
    if (g.type == "spot" && !(g.outerConeDegrees > 0.f && g.outerConeDegrees <= 90.f &&
                              g.innerConeDegrees >= 0.f && g.innerConeDegrees < g.outerConeDegrees))
      fail(at + "/spot", "the spot cone angles must satisfy 0 <= inner < outer <= pi/2");
    const Mat4 m = toFloat(world);
    g.position = transformPoint(m, Vec3(0.f));
    g.direction = normalize(transformDir(m, Vec3(0.f, 0.f, -1.f)));
    if (!(length(g.direction) > 0.f) || !std::isfinite(g.position.x) ||
        !std::isfinite(g.position.y) || !std::isfinite(g.position.z))
      fail(fmt::format("/nodes/{}", index),
           fmt::format("light {} has no direction or position (a zero scale, or out of float "
                       "range)",
                       li));
    lights.push_back(std::move(g));
  }

  // --- Geometry ---

  // Appends the triangles of mesh `index`, transformed by `toWorld` (double precision): the
  // world transform of node `node`, or the identity (-1).
  void appendMesh(int index, const Mat4d& toWorld, int node, TriangleMesh& out) const {
    const tinygltf::Mesh& mesh = model.meshes[static_cast<size_t>(index)];
    const Mat4d normalMatrix = toWorld.inverse().transposed();
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string at = fmt::format("/meshes/{}/primitives/{}", index, p);
      const std::string what = fmt::format("mesh {} primitive {}", index, p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;  // points and lines have no surface to render
      auto attribute = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
      };
      const int positionAccessor = attribute("POSITION");
      const std::string attributes = at + "/attributes";
      if (positionAccessor < 0) fail(attributes, what + ": has no POSITION");
      const std::vector<double> pos =
          readAccessor(positionAccessor, {3}, attributes + "/POSITION", what + " POSITION");
      const size_t vertices = pos.size() / 3;
      std::vector<double> normals, uvs, tangents;
      if (attribute("NORMAL") >= 0)
        normals = readAccessor(attribute("NORMAL"), {3}, attributes + "/NORMAL", what + " NORMAL");
      if (attribute("TEXCOORD_0") >= 0)
        uvs = readAccessor(attribute("TEXCOORD_0"), {2}, attributes + "/TEXCOORD_0",
                           what + " TEXCOORD_0");
      if (attribute("TANGENT") >= 0)
        tangents =
            readAccessor(attribute("TANGENT"), {4}, attributes + "/TANGENT", what + " TANGENT");
      if ((!normals.empty() && normals.size() != 3 * vertices) ||
          (!uvs.empty() && uvs.size() != 2 * vertices) ||
          (!tangents.empty() && tangents.size() != 4 * vertices))
        fail(attributes, what + ": its attributes have different counts");

      std::vector<uint32_t> order;  // vertex indices, as listed
      if (prim.indices >= 0) {
        if (static_cast<size_t>(prim.indices) >= model.accessors.size())
          fail(at + "/indices",
               fmt::format("{}: accessor {} is not in the file", what, prim.indices));
        const int type = model.accessors[static_cast<size_t>(prim.indices)].componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
          fail(fmt::format("/accessors/{}/componentType", prim.indices),
               what + ": indices must be unsigned integers");
        for (double v : readAccessor(prim.indices, {1}, at + "/indices", what + " indices")) {
          if (v >= static_cast<double>(vertices))
            fail(fmt::format("/accessors/{}", prim.indices),
                 fmt::format("{}: index {} is outside its {} vertices", what, v, vertices));
          order.push_back(static_cast<uint32_t>(v));
        }
      } else {
        for (size_t v = 0; v < vertices; ++v) order.push_back(static_cast<uint32_t>(v));
      }
      std::vector<uint32_t> tris;  // 3 per triangle, into this primitive's vertices
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        tris.assign(order.begin(), order.end() - static_cast<std::ptrdiff_t>(order.size() % 3));
      } else {
        for (size_t k = 2; k < order.size(); ++k) {
          if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
            tris.insert(tris.end(), {order[0], order[k - 1], order[k]});
          else if (k % 2 == 0)
            tris.insert(tris.end(), {order[k - 2], order[k - 1], order[k]});
          else
            tris.insert(tris.end(), {order[k - 1], order[k - 2], order[k]});
        }
      }
      if (tris.empty()) continue;
      if (out.positions.size() + vertices > std::numeric_limits<uint32_t>::max())
        fail(fmt::format("/meshes/{}", index), "more than 2^32 vertices");

      const size_t first = out.positions.size();
      for (size_t v = 0; v < vertices; ++v) {
        Imath::V3d p(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]), w;
        toWorld.multVecMatrix(p, w);
        const Vec3 q(static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z));
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
          fail(node >= 0 ? fmt::format("/nodes/{}", node) : attributes + "/POSITION",
               fmt::format("{}: vertex {} is not finite in world space", what, v));
        out.positions.push_back(q);
      }
      int slot = -1;
      if (prim.material >= 0) {
        if (static_cast<size_t>(prim.material) >= model.materials.size())
          fail(at + "/material",
               fmt::format("{}: material {} is not in the file", what, prim.material));
        slot = prim.material;
      }
      fillCorners(out, !normals.empty(), !uvs.empty(), !tangents.empty());
      for (size_t t = 0; t < tris.size(); t += 3) {
        for (size_t k = 0; k < 3; ++k) {
          const uint32_t v = tris[t + k];
          out.indices.push_back(static_cast<uint32_t>(first + v));
          if (!normals.empty()) {
            Imath::V3d n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]), w;
            normalMatrix.multDirMatrix(n, w);
            out.normals.push_back(normalize(
                Vec3(static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z))));
          } else if (!out.normals.empty()) {
            out.normals.push_back(faceNormal(out, t / 3, first, tris));
          }
          if (!uvs.empty())  // glTF's v runs down the image; passforge's (OBJ's) up
            out.uvs.emplace_back(static_cast<float>(uvs[2 * v]),
                                 static_cast<float>(1.0 - uvs[2 * v + 1]));
          else if (!out.uvs.empty())
            out.uvs.emplace_back(0.f, 0.f);
          if (!tangents.empty()) {
            Imath::V3d d(tangents[4 * v], tangents[4 * v + 1], tangents[4 * v + 2]), w;
            toWorld.multDirMatrix(d, w);
            out.tangents.emplace_back(static_cast<float>(w.x), static_cast<float>(w.y),
                                      static_cast<float>(w.z));
          } else if (!out.tangents.empty()) {
            out.tangents.emplace_back(0.f, 0.f, 0.f);
          }
        }
        out.materialSlots.push_back(slot);
      }
    }
  }

  static Vec3 faceNormal(const TriangleMesh& m, size_t tri, size_t first,
                         const std::vector<uint32_t>& tris) {
    const Vec3& a = m.positions[first + tris[3 * tri]];
    const Vec3& b = m.positions[first + tris[3 * tri + 1]];
    const Vec3& c = m.positions[first + tris[3 * tri + 2]];
    return normalize(cross(b - a, c - a));
  }

  // Before a primitive that has normals, uvs or tangents the mesh so far lacks (or the
  // reverse), the missing corners are filled: face normals, uv (0, 0), no tangent.
  static void fillCorners(TriangleMesh& m, bool normals, bool uvs, bool tangents) {
    const size_t corners = m.indices.size();
    if (normals && m.normals.empty() && corners > 0)
      for (size_t t = 0; t < corners / 3; ++t) {
        const Vec3& a = m.positions[m.indices[3 * t]];
        const Vec3& b = m.positions[m.indices[3 * t + 1]];
        const Vec3& c = m.positions[m.indices[3 * t + 2]];
        m.normals.insert(m.normals.end(), 3, normalize(cross(b - a, c - a)));
      }
    if (uvs && m.uvs.empty()) m.uvs.assign(corners, Vec2(0.f, 0.f));
    if (tangents && m.tangents.empty()) m.tangents.assign(corners, Vec3(0.f));
  }
};

GltfFile::GltfFile(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.path = path;
  const SourceLocation where{path, "", 0, 0};
  // The file itself: a regular file within the limit, read once to tell GLB from JSON.
  // The JSON as written first: the GLB header, and the fields tinygltf would default silently.
  d.json = std::make_unique<GltfJson>(path, readInputFile(path, "glTF file", Limit::ObjFile));
  d.json->checkFields();
  const std::string& bytes = d.json->bytes();
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(
      tinygltf::FsCallbacks{fileExists, keepPath, readWholeFile, refuseWrite, nullptr});
  loader.SetImageLoader(keepImageBytes, &d.images);
  std::string err, warn;
  const std::string base = fs::path(path).parent_path().string();
  bool ok;
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0)
    ok = loader.LoadBinaryFromMemory(&d.model, &err, &warn,
                                     reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), base);
  else
    ok = loader.LoadASCIIFromString(&d.model, &err, &warn, bytes.data(),
                                    static_cast<unsigned int>(bytes.size()), base);
  if (!ok || !err.empty())
    throw InputError(where, "invalid glTF: " +
                                (err.empty() ? std::string("cannot parse") : libraryMessage(err)));
  const std::vector<std::string>& required = d.model.extensionsRequired;
  for (size_t k = 0; k < required.size(); ++k)
    if (required[k] != "KHR_materials_emissive_strength" && required[k] != "KHR_lights_punctual" &&
        required[k] != "KHR_materials_specular" && required[k] != "KHR_materials_ior")
      d.fail(fmt::format("/extensionsRequired/{}", k),
             fmt::format("it requires extension {}, which passforge does not read",
                         cutMessage(required[k], 60)));
  UniqueNames used;
  for (size_t i = 0; i < d.model.meshes.size(); ++i) {
    const std::string& n = d.model.meshes[i].name;
    d.meshNames.push_back(used.make(n.empty() ? fmt::format("mesh{}", i) : n));
    d.meshByName.emplace(d.meshNames.back(), static_cast<int>(i));
  }
  d.readMaterials();
  d.traverse();
}

GltfFile::~GltfFile() = default;

const std::string& GltfFile::path() const {
  return impl_->path;
}
const std::vector<std::string>& GltfFile::meshNames() const {
  return impl_->meshNames;
}
int GltfFile::findMesh(const std::string& name) const {
  auto it = impl_->meshByName.find(name);
  return it == impl_->meshByName.end() ? -1 : it->second;
}

TriangleMesh GltfFile::mesh(int index) const {
  if (index < 0 || static_cast<size_t>(index) >= impl_->model.meshes.size())
    impl_->fail("/meshes", fmt::format("mesh {} is not in the file", index));
  TriangleMesh m;
  impl_->appendMesh(index, Mat4d(), -1, m);
  m.materials = impl_->materials;
  if (m.indices.empty())
    impl_->fail(fmt::format("/meshes/{}", index),
                fmt::format("mesh {} has no triangles",
                            jsonExcerpt(nlohmann::json(impl_->meshNames[size_t(index)]))));
  return m;
}

TriangleMesh GltfFile::flattened() const {
  TriangleMesh m;
  for (size_t k = 0; k < impl_->meshNodes.size(); ++k)
    impl_->appendMesh(impl_->meshNodes[k].mesh, impl_->meshNodeWorld[k], impl_->meshNodes[k].node,
                      m);
  m.materials = impl_->materials;
  if (m.indices.empty())
    impl_->fail(impl_->defaultScene >= 0 ? fmt::format("/scenes/{}", impl_->defaultScene) : "",
                "its scene shows no triangles");
  return m;
}

SourceLocation GltfFile::locate(const std::string& pointer) const {
  return impl_->json->locate(pointer);
}

const std::vector<GltfMeshNode>& GltfFile::meshNodes() const {
  return impl_->meshNodes;
}
const std::vector<GltfCamera>& GltfFile::cameras() const {
  return impl_->cameras;
}
const std::vector<GltfLight>& GltfFile::lights() const {
  return impl_->lights;
}

bool GltfFile::bounds(Vec3& lo, Vec3& hi) const {
  const Impl& d = *impl_;
  bool any = false;
  lo = Vec3(std::numeric_limits<float>::max());
  hi = Vec3(-std::numeric_limits<float>::max());
  for (const GltfMeshNode& n : d.meshNodes)
    for (size_t k = 0; k < d.model.meshes[static_cast<size_t>(n.mesh)].primitives.size(); ++k) {
      const tinygltf::Primitive& p = d.model.meshes[static_cast<size_t>(n.mesh)].primitives[k];
      auto it = p.attributes.find("POSITION");
      if (it == p.attributes.end()) continue;
      const std::vector<double> pos = d.readAccessor(
          it->second, {3}, fmt::format("/meshes/{}/primitives/{}/attributes/POSITION", n.mesh, k),
          "POSITION");
      for (size_t v = 0; v + 2 < pos.size(); v += 3) {
        const Vec3 w = transformPoint(
            n.objectToWorld, Vec3(static_cast<float>(pos[v]), static_cast<float>(pos[v + 1]),
                                  static_cast<float>(pos[v + 2])));
        if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
          d.fail(fmt::format("/nodes/{}", n.node),
                 fmt::format("mesh {} primitive {}: vertex {} is not finite in world space", n.mesh,
                             k, v / 3));
        lo = Vec3(std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z));
        hi = Vec3(std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z));
        any = true;
      }
    }
  return any;
}

bool isGltfPath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

}  // namespace pf
