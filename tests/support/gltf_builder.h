// Builds small glTF 2.0 files for tests: accessors over one binary buffer, written as a
// .gltf with an external .bin or as a .glb (JSON and BIN chunks).
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pf::test {

class GltfBuilder {
 public:
  nlohmann::json doc;
  std::string bin;  // buffer 0

  GltfBuilder() {
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = nlohmann::json::array();
    doc["bufferViews"] = nlohmann::json::array();
    doc["accessors"] = nlohmann::json::array();
  }

  // A buffer view over `bytes` appended to the buffer (4-byte aligned); returns its index.
  int view(const void* bytes, size_t size) {
    while (bin.size() % 4) bin.push_back('\0');
    const size_t offset = bin.size();
    bin.append(static_cast<const char*>(bytes), size);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    return static_cast<int>(doc["bufferViews"].size()) - 1;
  }

  // An accessor of float VEC2/VEC3/VEC4 or SCALAR elements; returns its index.
  int floats(const std::vector<float>& values, const std::string& type) {
    const size_t n = type == "SCALAR" ? 1 : static_cast<size_t>(type.back() - '0');
    const int v = view(values.data(), values.size() * sizeof(float));
    doc["accessors"].push_back(
        {{"bufferView", v}, {"componentType", 5126}, {"count", values.size() / n}, {"type", type}});
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  int indices(const std::vector<uint16_t>& values) {
    const int v = view(values.data(), values.size() * sizeof(uint16_t));
    doc["accessors"].push_back(
        {{"bufferView", v}, {"componentType", 5123}, {"count", values.size()}, {"type", "SCALAR"}});
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  // A mesh of one primitive; `attributes` maps names to accessors. Returns its index.
  int mesh(const std::string& name, const nlohmann::json& attributes, int indexAccessor = -1,
           int material = -1, int mode = 4) {
    nlohmann::json prim{{"attributes", attributes}, {"mode", mode}};
    if (indexAccessor >= 0) prim["indices"] = indexAccessor;
    if (material >= 0) prim["material"] = material;
    doc["meshes"].push_back({{"name", name}, {"primitives", {prim}}});
    return static_cast<int>(doc["meshes"].size()) - 1;
  }

  int node(const nlohmann::json& n) {
    doc["nodes"].push_back(n);
    return static_cast<int>(doc["nodes"].size()) - 1;
  }

  void scene(const std::vector<int>& roots) {
    doc["scenes"] = {{{"nodes", roots}}};
    doc["scene"] = 0;
  }

  // Writes `dir/name.gltf` and `dir/name.bin`; returns the .gltf path.
  std::string writeGltf(const std::string& dir, const std::string& name) {
    nlohmann::json d = doc;
    d["buffers"] = {{{"byteLength", bin.size()}, {"uri", name + ".bin"}}};
    std::ofstream(dir + "/" + name + ".bin", std::ios::binary) << bin;
    std::ofstream(dir + "/" + name + ".gltf") << d.dump(1);
    return dir + "/" + name + ".gltf";
  }

  // Writes `dir/name.glb` (the buffer embedded); returns its path.
  std::string writeGlb(const std::string& dir, const std::string& name) {
    nlohmann::json d = doc;
    std::string body = bin;
    while (body.size() % 4) body.push_back('\0');
    d["buffers"] = {{{"byteLength", body.size()}}};
    std::string json = d.dump();
    while (json.size() % 4) json.push_back(' ');
    std::string out = "glTF";
    auto u32 = [&out](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + body.size()));
    u32(static_cast<uint32_t>(json.size()));
    u32(0x4E4F534A);  // JSON
    out += json;
    u32(static_cast<uint32_t>(body.size()));
    u32(0x004E4942);  // BIN
    out += body;
    std::ofstream(dir + "/" + name + ".glb", std::ios::binary) << out;
    return dir + "/" + name + ".glb";
  }
};

}  // namespace pf::test
