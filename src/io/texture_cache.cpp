// Converts textures once into tiled mip-mapped working-space files and looks them up.
#include "io/texture_cache.h"

#include <OpenImageIO/hash.h>
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/limits.h"
#include "io/color_manager.h"
#include "io/oiio_loader.h"

namespace pf {
namespace fs = std::filesystem;

namespace {

// Bump when the conversion changes, so old cache files are not reused.
constexpr const char* kCacheVersion = "pf-texture-v1";

fs::path defaultCacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "passforge" / "textures";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "passforge" / "textures";
  return fs::temp_directory_path() / "passforge-textures";
}

bool equalsIgnoreCase(const std::string& a, const char* b) {
  return OIIO::Strutil::iequals(a, b);
}

// Refuses, before anything is allocated, an image over the pixel limit or one whose
// `channels` decoded to float would exceed the image-memory limit. `file` is named.
void checkTextureSize(const std::string& file, int width, int height, int channels) {
  const uint64_t pixels = uint64_t(std::max(width, 0)) * uint64_t(std::max(height, 0));
  if (width <= 0 || height <= 0 || channels <= 0)
    throw InputError(fmt::format("texture '{}': an empty image ({}x{}, {} channels)", file, width,
                                 height, channels));
  if (pixels > limitAmount(Limit::Pixels))
    throw InputError(fmt::format("texture '{}': {}x{} is too many pixels (the limit is {}; {})",
                                 file, width, height, limitAmount(Limit::Pixels),
                                 limitHint(Limit::Pixels)));
  const uint64_t bytes = pixels * uint64_t(channels) * sizeof(float);
  const uint64_t maxBytes = limitAmount(Limit::ImageMemory);
  if (bytes > maxBytes)
    throw InputError(fmt::format(
        "texture '{}': {}x{} with {} channels decodes to {:.1f} GiB, over the image-memory "
        "limit of {:.1f} GiB ({})",
        file, width, height, channels, double(bytes) / double(uint64_t(1) << 30),
        double(maxBytes) / double(uint64_t(1) << 30), limitHint(Limit::ImageMemory)));
}

}  // namespace

struct TextureCache::Impl {
  struct Entry {
    std::string key;
    std::string source, space, cached;
    void* handle = nullptr;                  // in `system`
    std::shared_ptr<const RgbImage> finest;  // read on the first finestLevelRgb()
  };

  Impl(const ColorManager& c, fs::path dir) : color(c), cacheDir(std::move(dir)) {}

  // The TextureSystem, made by the first acquire(): a scene without textures never loads
  // OpenImageIO.
  oiio::TextureSystem& textures() {
    if (!system) system = oiioLibrary().createTextureSystem();
    return *system;
  }

  // Reads `source`, converts it (unless `conversion` is null) and writes it as a tiled,
  // mip-mapped EXR at `target` (via a temp file, so a crash or a concurrent render never
  // leaves a half-written cache entry).
  void prepare(const std::string& source, const ColorConversion* conversion,
               const std::string& workingSpace, const fs::path& target) const {
    const size_t unique =
        std::hash<std::thread::id>()(std::this_thread::get_id()) ^ reinterpret_cast<size_t>(this);
    const fs::path temp =
        target.parent_path() /
        fmt::format("{}.{}-{:x}.tmp.exr", target.stem().string(), getpid(), unique);
    oiio::TexturePreparation request;
    request.source = source;
    request.output = temp.string();
    request.checkSize = [&](int width, int height, int channels) {
      checkTextureSize(source, width, height, std::max(channels, 4));
    };
    if (conversion)
      request.convert = [conversion](float* rgba, size_t pixels) {
        conversion->apply(rgba, pixels);
      };
    request.workingSpace = workingSpace;
    std::string error;
    switch (oiioLibrary().prepareTexture(request, error)) {
      case oiio::PrepareResult::Done:
        break;
      case oiio::PrepareResult::CannotRead:
        throw InputError(fmt::format("cannot read texture '{}': {}", source, error));
      case oiio::PrepareResult::CannotWrite: {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw RuntimeError(fmt::format("cannot write the texture cache file '{}' for '{}': {}",
                                       target.string(), source, error));
      }
    }
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) {
      fs::remove(temp, ec);
      if (!fs::exists(target))
        throw RuntimeError(fmt::format("cannot write the texture cache file '{}': {}",
                                       target.string(), ec.message()));
    }
  }

  const ColorManager& color;
  fs::path cacheDir;
  std::unique_ptr<oiio::TextureSystem> system;
  std::mutex mutex;
  std::vector<Entry> entries;
};

TextureCache::TextureCache(const ColorManager& color, fs::path cacheDir) {
  if (cacheDir.empty()) cacheDir = defaultCacheDirectory();
  std::error_code ec;
  fs::create_directories(cacheDir, ec);
  if (ec) {
    fs::path fallback = fs::temp_directory_path() / "passforge-textures";
    std::error_code ec2;
    fs::create_directories(fallback, ec2);
    if (ec2)
      throw RuntimeError(fmt::format("cannot create the texture cache directory '{}': {}",
                                     cacheDir.string(), ec.message()));
    cacheDir = fallback;
  }
  impl_ = std::make_unique<Impl>(color, std::move(cacheDir));
}

TextureCache::~TextureCache() = default;

std::string TextureCache::storeEmbedded(std::string_view bytes, const std::string& extension) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const fs::path file = impl_->cacheDir / fmt::format("embedded-{:016x}-{}{}", hashBytes(bytes),
                                                      bytes.size(), extension);
  std::error_code ec;
  if (fs::is_regular_file(file, ec) && fs::file_size(file, ec) == bytes.size())
    return file.string();
  // Written whole under a temporary name, then renamed: a reader never sees half a file.
  AtomicOutput out(file.string());
  {
    std::ofstream f(out.tempPath(), std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f.flush())
      throw RuntimeError(fmt::format("cannot write the embedded image '{}'", file.string()));
  }
  out.commit();
  return file.string();
}

int TextureCache::acquire(const std::string& path, const std::string& colorSpace, bool data) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw InputError(fmt::format("texture file '{}' does not exist", path));
  if (!fs::is_regular_file(status))
    throw InputError(fmt::format("texture '{}' is not a regular file", path));
  const ColorManager& color = impl_->color;

  // The space the pixels are in; raw textures keep their values.
  std::string space = data ? std::string() : colorSpace;
  bool raw = data;
  std::shared_ptr<const ColorConversion> conversion;
  try {
    if (!raw && space.empty()) space = color.colorSpaceForFile(path);
    raw = raw || equalsIgnoreCase(space, "raw") || color.isDataSpace(space);
    if (!raw) conversion = color.toWorking(space);
  } catch (const InputError& e) {
    throw InputError(fmt::format("texture '{}': {}", path, e.what()));
  }
  if (raw) space.clear();

  const std::string canonical = fs::weakly_canonical(path, ec).string();
  const auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
  const auto size = fs::file_size(path, ec);
  const std::string key =
      fmt::format("{}|{}|{}|{}|{}|{}|{}", kCacheVersion, canonical, mtime, size,
                  raw ? "raw" : space, color.configPath(), raw ? "" : color.workingSpace());
  for (size_t i = 0; i < impl_->entries.size(); ++i)
    if (impl_->entries[i].key == key) return static_cast<int>(i);

  const uint64_t hash = OIIO::farmhash::Fingerprint64(key.data(), key.size());
  const fs::path cached = impl_->cacheDir / fmt::format("{:016x}.exr", hash);
  if (!fs::exists(cached))
    impl_->prepare(path, conversion ? conversion.get() : nullptr, color.workingSpace(), cached);

  oiio::TextureSystem& textures = impl_->textures();
  void* handle = textures.handle(cached.string());
  if (!handle)
    throw RuntimeError(fmt::format("cannot open the texture cache file '{}' for '{}': {}",
                                   cached.string(), path, textures.error()));
  Impl::Entry entry;
  entry.key = key;
  entry.source = path;
  entry.space = space;
  entry.cached = cached.string();
  entry.handle = handle;
  impl_->entries.push_back(std::move(entry));
  return static_cast<int>(impl_->entries.size() - 1);
}

Color TextureCache::lookup(int handle, Vec2 st, const TextureLookupOptions& options, float dsdx,
                           float dtdx, float dsdy, float dtdy) const {
  const Impl::Entry& entry = impl_->entries[static_cast<size_t>(handle)];
  float result[4] = {0.f, 0.f, 0.f, 1.f};
  // acquire() made the system; a failed lookup (the file vanished) reads as black.
  if (!impl_->system->lookup(entry.handle, options.wrap, options.filter, st.x, st.y, dsdx, dtdx,
                             dsdy, dtdy, result))
    return Color(0.f, 0.f, 0.f, 1.f);
  return Color(result[0], result[1], result[2], result[3]);
}

std::shared_ptr<const RgbImage> TextureCache::finestLevelRgb(int handle) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl::Entry& entry = impl_->entries.at(static_cast<size_t>(handle));
  if (entry.finest) return entry.finest;
  std::string error;
  std::unique_ptr<oiio::ImageReader> in = oiioLibrary().openReader(entry.cached, "", error);
  oiio::ImageLayout finest;  // subimage 0, mip level 0
  if (!in || !in->seek(0, finest))
    throw RuntimeError(fmt::format("cannot open the texture cache file '{}' for '{}': {}",
                                   entry.cached, entry.source, in ? in->error() : error));
  checkTextureSize(entry.source, finest.width, finest.height, 3);
  const int channels = std::min(int(finest.channelNames.size()), 3);
  auto image = std::make_shared<RgbImage>();
  image->width = finest.width;
  image->height = finest.height;
  image->rgb.resize(size_t(finest.width) * size_t(finest.height) * 3);
  // Channels [0, channels) land in the first `channels` floats of each texel.
  if (!in->readImage(0, channels, image->rgb.data(), 3 * sizeof(float)))
    throw RuntimeError(fmt::format("cannot read the texture cache file '{}' for '{}': {}",
                                   entry.cached, entry.source, in->error()));
  if (channels < 3)  // gray (and gray + alpha): the gray in R, G and B
    for (size_t i = 0; i < image->rgb.size(); i += 3)
      image->rgb[i + 1] = image->rgb[i + 2] = image->rgb[i];
  entry.finest = std::move(image);
  return entry.finest;
}

const std::string& TextureCache::sourceColorSpace(int handle) const {
  return impl_->entries[static_cast<size_t>(handle)].space;
}
const std::string& TextureCache::cachedFile(int handle) const {
  return impl_->entries[static_cast<size_t>(handle)].cached;
}

}  // namespace pf
