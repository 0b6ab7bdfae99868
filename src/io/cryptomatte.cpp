// Cryptomatte ids, metadata and rank layers (Psyop Cryptomatte specification v1.2).
#include "io/cryptomatte.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "core/json_source.h"

namespace pf {
namespace {

uint32_t rotl32(uint32_t x, int r) {
  return (x << r) | (x >> (32 - r));
}

uint32_t finalMix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

constexpr std::string_view kPrefix = "cryptomatte/";

}  // namespace

uint32_t murmurHash3_32(std::string_view bytes, uint32_t seed) {
  constexpr uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t blocks = bytes.size() / 4;
  uint32_t h = seed;
  for (size_t i = 0; i < blocks; ++i) {
    // Little-endian whatever the host, so ids are the same everywhere.
    uint32_t k = uint32_t(data[4 * i]) | uint32_t(data[4 * i + 1]) << 8 |
                 uint32_t(data[4 * i + 2]) << 16 | uint32_t(data[4 * i + 3]) << 24;
    k *= c1;
    k = rotl32(k, 15);
    k *= c2;
    h ^= k;
    h = rotl32(h, 13);
    h = h * 5 + 0xe6546b64u;
  }
  const unsigned char* tail = data + blocks * 4;
  uint32_t k = 0;
  switch (bytes.size() & 3) {
    case 3:
      k ^= uint32_t(tail[2]) << 16;
      [[fallthrough]];
    case 2:
      k ^= uint32_t(tail[1]) << 8;
      [[fallthrough]];
    case 1:
      k ^= tail[0];
      k *= c1;
      k = rotl32(k, 15);
      k *= c2;
      h ^= k;
  }
  h ^= static_cast<uint32_t>(bytes.size());
  return finalMix(h);
}

float cryptomatteFloat(uint32_t hash) {
  const uint32_t exponent = (hash >> 23) & 0xffu;
  if (exponent == 0 || exponent == 0xffu) hash ^= 1u << 23;
  float f;
  std::memcpy(&f, &hash, sizeof f);
  return f;
}

std::string cryptomatteIdHex(float id) {
  uint32_t bits;
  std::memcpy(&bits, &id, sizeof bits);
  return fmt::format("{:08x}", bits);
}

std::string cryptomatteKey(std::string_view typeName) {
  return fmt::format("{:08x}", murmurHash3_32(typeName)).substr(0, 7);
}

std::string cryptomatteManifest(const std::vector<std::string>& names) {
  nlohmann::json manifest = nlohmann::json::object();  // keys sorted: the same text every run
  for (const std::string& name : names) manifest[name] = cryptomatteIdHex(cryptomatteId(name));
  return manifest.dump();
}

std::vector<CryptomatteCollision> cryptomatteCollisions(const std::vector<std::string>& names) {
  std::vector<std::pair<uint32_t, const std::string*>> ids;  // sorted by id, then name
  ids.reserve(names.size());
  for (const std::string& name : names) {
    uint32_t bits;
    const float id = cryptomatteId(name);
    std::memcpy(&bits, &id, sizeof bits);
    ids.emplace_back(bits, &name);
  }
  std::sort(ids.begin(), ids.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : *a.second < *b.second;
  });
  std::vector<CryptomatteCollision> out;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i + 1;
    CryptomatteCollision c;
    c.names.push_back(*ids[i].second);
    for (; j < ids.size() && ids[j].first == ids[i].first; ++j)
      if (*ids[j].second != c.names.back()) c.names.push_back(*ids[j].second);
    if (c.names.size() > 1) {
      std::memcpy(&c.id, &ids[i].first, sizeof c.id);
      out.push_back(std::move(c));
    }
    i = j;
  }
  return out;
}

std::string cryptomatteCollisionWarning(const std::string& typeName,
                                        const std::vector<CryptomatteCollision>& collisions,
                                        size_t examples) {
  if (collisions.empty()) return "";
  std::string shown;
  for (size_t k = 0; k < collisions.size() && k < examples; ++k) {
    std::string names;
    for (const std::string& n : collisions[k].names)
      names += (names.empty() ? "" : " and ") + jsonExcerpt(nlohmann::json(n));
    shown += fmt::format("{}{} (id {})", k ? "; " : "", names, cryptomatteIdHex(collisions[k].id));
  }
  const std::string more = collisions.size() > examples
                               ? fmt::format("; and {} more", collisions.size() - examples)
                               : "";
  return fmt::format(
      "{}: {} id{} shared by distinct names (32-bit hashes collide; a matte of one "
      "name selects the others too): {}{}",
      typeName, collisions.size(), collisions.size() == 1 ? " is" : "s are", shown, more);
}

void addCryptomatteMetadata(ImageMetadata& metadata, const std::string& typeName,
                            const std::vector<std::string>& names) {
  const std::string base = std::string(kPrefix) + cryptomatteKey(typeName) + "/";
  metadata.strings[base + "name"] = typeName;
  metadata.strings[base + "hash"] = "MurmurHash3_32";
  metadata.strings[base + "conversion"] = "uint32_to_float32";
  metadata.strings[base + "manifest"] = cryptomatteManifest(names);
}

std::vector<CryptomatteType> cryptomatteTypes(const ImageMetadata& metadata) {
  std::map<std::string, CryptomatteType> byKey;
  for (const auto& [attribute, value] : metadata.strings) {
    if (attribute.compare(0, kPrefix.size(), kPrefix) != 0) continue;
    const size_t slash = attribute.find('/', kPrefix.size());
    if (slash == std::string::npos) continue;
    const std::string key = attribute.substr(kPrefix.size(), slash - kPrefix.size());
    const std::string field = attribute.substr(slash + 1);
    CryptomatteType& type = byKey[key];
    type.key = key;
    if (field == "name") type.name = value;
    if (field == "hash") type.hash = value;
    if (field == "conversion") type.conversion = value;
    if (field != "manifest") continue;
    const nlohmann::json manifest = nlohmann::json::parse(value, nullptr, false);
    if (!manifest.is_object()) {
      type.manifestError = "the manifest is not a JSON object";
      continue;
    }
    for (const auto& [name, hex] : manifest.items()) {
      const std::string text = hex.is_string() ? hex.get<std::string>() : "";
      if (text.size() != 8 ||
          !std::all_of(text.begin(), text.end(), [](char c) { return std::isxdigit(c); })) {
        type.manifestError = "the manifest's id of '" + name + "' is not 8 hex digits";
        continue;
      }
      type.namesById[static_cast<uint32_t>(std::stoul(text, nullptr, 16))] = name;
    }
  }
  std::vector<CryptomatteType> types;
  for (auto& [key, type] : byKey)
    if (!type.name.empty()) types.push_back(std::move(type));
  return types;
}

std::optional<CryptomatteRankLayer> cryptomatteRankLayer(
    const std::string& layerName, const std::vector<CryptomatteType>& types) {
  if (layerName.size() < 3) return std::nullopt;
  const std::string digits = layerName.substr(layerName.size() - 2);
  if (!std::isdigit(static_cast<unsigned char>(digits[0])) ||
      !std::isdigit(static_cast<unsigned char>(digits[1])))
    return std::nullopt;
  const std::string stem = layerName.substr(0, layerName.size() - 2);
  for (size_t t = 0; t < types.size(); ++t) {
    const std::string& name = types[t].name;
    // The type's name as written, or its last component after a view-layer prefix either
    // side ("ViewLayer.CryptoObject" in the metadata, "CryptoObject00" in the file).
    const std::string shortName = name.substr(name.rfind('.') + 1);
    const bool prefixed =
        stem.size() > shortName.size() &&
        stem.compare(stem.size() - shortName.size(), shortName.size(), shortName) == 0 &&
        stem[stem.size() - shortName.size() - 1] == '.';
    if (stem == name || stem == shortName || prefixed)
      return CryptomatteRankLayer{t, std::stoi(digits)};
  }
  return std::nullopt;
}

std::string cryptomatteName(const CryptomatteType& type, float id) {
  uint32_t bits;
  std::memcpy(&bits, &id, sizeof bits);
  if (auto it = type.namesById.find(bits); it != type.namesById.end()) return it->second;
  return "[" + cryptomatteIdHex(id) + "]";
}

}  // namespace pf
