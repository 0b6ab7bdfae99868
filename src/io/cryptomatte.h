// Cryptomatte (Psyop, v1.2): names hashed with MurmurHash3_x86_32 into float ids, the
// header metadata that describes a Cryptomatte type, and the ranked (id, coverage) layers
// `<Type>00`, `<Type>01`, ... that hold two ranks each (docs/exr-layout.md, "Cryptomatte").
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/image_types.h"

namespace pf {

// MurmurHash3_x86_32 of the bytes (little-endian blocks, as the reference implementation
// on x86).
uint32_t murmurHash3_32(std::string_view bytes, uint32_t seed = 0);

// The spec's uint32_to_float32: the hash's bits as a float, except that an exponent of all
// zeros (denormals) or all ones (Inf, NaN) has bit 23 flipped, so every id is a finite,
// normal float.
float cryptomatteFloat(uint32_t hash);
inline float cryptomatteId(std::string_view name) {
  return cryptomatteFloat(murmurHash3_32(name));
}

// 8 lower-case hex digits of an id's float bits: the manifest's value for a name.
std::string cryptomatteIdHex(float id);

// The metadata key of a type: the first 7 hex digits of MurmurHash3 of its name
// ("CryptoObject" -> "f834d0a").
std::string cryptomatteKey(std::string_view typeName);

// The JSON manifest {"name":"8-hex id", ...} of the names, sorted and without duplicates.
std::string cryptomatteManifest(const std::vector<std::string>& names);

// Distinct names that get one id: 32-bit hashes collide (about one pair in 100 000 names),
// and a matte of one name then selects the other too. The spec accepts it; users must know.
struct CryptomatteCollision {
  float id = 0.f;
  std::vector<std::string> names;  // sorted, at least 2
};
// Every collision among `names` (duplicates are one name), ordered by id.
std::vector<CryptomatteCollision> cryptomatteCollisions(const std::vector<std::string>& names);
// One line for a type's collisions ("" when there are none): at most `examples` of them,
// each name cut to 40 characters, and how many more.
std::string cryptomatteCollisionWarning(const std::string& typeName,
                                        const std::vector<CryptomatteCollision>& collisions,
                                        size_t examples = 3);

// Writes cryptomatte/<key>/{name,hash,conversion,manifest} for one type.
void addCryptomatteMetadata(ImageMetadata& metadata, const std::string& typeName,
                            const std::vector<std::string>& names);

// One Cryptomatte type as a file's metadata describes it.
struct CryptomatteType {
  std::string key, name, hash, conversion;
  std::map<uint32_t, std::string> namesById;  // float bits -> name, from the manifest
  std::string manifestError;  // why the manifest could not be read ("" = fine or absent)
};

// The types in the metadata, by key order. Values that are not the spec's (hash other
// than MurmurHash3_32, ...) are kept as found: callers decide.
std::vector<CryptomatteType> cryptomatteTypes(const ImageMetadata& metadata);

// When `layerName` is a rank layer of one of the types (`<name>NN`, two decimal digits,
// after an optional view-layer prefix ending in '.'), the type's index and NN.
struct CryptomatteRankLayer {
  size_t type = 0;
  int index = 0;  // NN: ranks 2*NN and 2*NN+1
};
std::optional<CryptomatteRankLayer> cryptomatteRankLayer(const std::string& layerName,
                                                         const std::vector<CryptomatteType>& types);

// The name of an id in a type's manifest, else the id's hex digits in brackets.
std::string cryptomatteName(const CryptomatteType& type, float id);

}  // namespace pf
