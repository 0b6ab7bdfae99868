// Textures for shader lookups. At scene build, each file is read once and
// written as a tiled, mip-mapped EXR: color textures converted with OCIO from
// their color space (explicit, else the config's file rules) into the working
// space, data textures (normals, masks) unchanged. Lookups at render time read
// those files through one OpenImageIO TextureSystem (thread-safe, filtered).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "io/texture_modes.h"

namespace pf {

class ColorManager;

struct TextureLookupOptions {
  TextureWrap wrap = TextureWrap::Periodic;
  TextureFilter filter = TextureFilter::SmartCubic;
};

// The finest level of a prepared texture in memory: 3 floats (R, G, B) per texel,
// rows from the top (t = 0) down, as the TextureSystem would return them.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width * height * 3
};

class TextureCache {
 public:
  // `color` converts color textures (must outlive the cache). `cacheDir` holds
  // the converted files; empty: $XDG_CACHE_HOME/passforge/textures, else
  // ~/.cache/passforge/textures, else <temp>/passforge-textures.
  explicit TextureCache(const ColorManager& color, std::filesystem::path cacheDir = {});
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // Prepares a texture and returns its handle. `colorSpace`: "" = file rules;
  // "raw" or a data space, or `data` = true: no conversion. Throws InputError
  // naming the file when it is missing or unreadable, or the space is unknown.
  // Call while building the scene (not concurrently with lookup()).
  int acquire(const std::string& path, const std::string& colorSpace, bool data);

  // Writes an image embedded in a scene file (a glTF's PNG or JPEG bytes) into the cache
  // directory under a name made from its content, once, and returns that file's path for
  // acquire(). `extension` (".png", ".jpg") tells readers the format.
  std::string storeEmbedded(std::string_view bytes, const std::string& extension);

  // Filtered lookup at texture coordinates (s, t) (OIIO's convention: t = 0 at
  // the top row), with the st footprint derivatives (0 = finest level).
  // Thread-safe. One- and two-channel textures give gray (and alpha);
  // missing alpha is 1.
  Color lookup(int handle, Vec2 st, const TextureLookupOptions& options, float dsdx = 0.f,
               float dtdx = 0.f, float dsdy = 0.f, float dtdy = 0.f) const;

  // The finest level of texture `handle` (as prepared by acquire(): converted to the working
  // space, premultiplied) as float RGB, read from the cache file once and shared by every
  // caller (one copy per texture). One channel is gray; two are gray and alpha (RGB = the
  // gray). Throws InputError naming the source file when its size is over the pixel or
  // image-memory limit (checked before allocating). Call while building the scene.
  std::shared_ptr<const RgbImage> finestLevelRgb(int handle);

  // What acquire() resolved, for logs and tests.
  const std::string& sourceColorSpace(int handle) const;  // "" when looked up raw
  const std::string& cachedFile(int handle) const;

 private:
  struct Impl;  // the OIIO TextureSystem and the prepared files
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
