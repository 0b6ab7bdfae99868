// The JSON of a glTF file as the user wrote it, kept beside tinygltf's model: tinygltf
// silently defaults values of the wrong type (a `baseColorFactor` of strings becomes white,
// a negative `byteOffset` 0), so every field passforge reads is checked here on the raw
// JSON, and every error about the file names its glTF pointer (`/nodes/12/scale`) with the
// line:column of the user's text.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"

namespace pf {

class JsonSource;

// At most `maxBytes` of `text` (cut on a UTF-8 boundary, "... (N bytes more)" appended):
// for messages that quote what a library says about the data, such as a 5 MiB data URI.
std::string cutMessage(const std::string& text, size_t maxBytes = 300);

class GltfJson {
 public:
  // `bytes` is the whole file: a GLB container (its header checked: version 2, a JSON chunk
  // first, inside the file) or JSON text. Throws InputError naming the file.
  GltfJson(std::string path, std::string bytes);
  ~GltfJson();

  bool binary() const { return binary_; }
  // The whole file, as given.
  const std::string& bytes() const { return bytes_; }
  // The JSON text (a GLB's JSON chunk).
  std::string_view text() const { return std::string_view(bytes_).substr(textStart_, textSize_); }

  // `pointer` in the file: line:column in a .gltf (the nearest enclosing value written when
  // the pointer's own is absent); a .glb's JSON chunk is located by the pointer alone.
  SourceLocation locate(const std::string& pointer) const;
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

  // Checks the type, and the range where glTF states one, of every field passforge reads:
  // asset.version and minVersion (2.x), the default scene's index, nodes (indices, matrix and
  // TRS arrays), meshes and primitives, accessors, buffer views and buffers (byte offsets and
  // lengths non-negative integers), materials (factors and texture indices), cameras, images,
  // textures and KHR_lights_punctual lights. Throws InputError at the first wrong value.
  // Text nlohmann cannot parse is left to tinygltf, which says why.
  void checkFields() const;

 private:
  std::string path_;
  bool binary_ = false;
  std::string bytes_;
  size_t textStart_ = 0, textSize_ = 0;
  mutable std::unique_ptr<JsonSource> located_;  // built on the first error only
  mutable bool unlocatable_ = false;             // JsonSource refused the text
};

}  // namespace pf
