// Tiles of one frame checked and assembled into the whole frame.
#include "merge/tile_merge.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <memory>
#include <string_view>

#include "core/error.h"
#include "io/exr_reader.h"
#include "io/layer_class.h"
#include "passes/black_passes.h"
#include "passes/default_recipe.h"
#include "passes/pass_manifest.h"

namespace pf {
namespace {

std::string regionText(const Box2i& b) {
  return fmt::format("rows {}-{}, columns {}-{}", b.minY, b.maxY - 1, b.minX, b.maxX - 1);
}

// An attribute of any kind as text, for comparing and for messages ("" = absent).
std::string attributeText(const PartInfo& part, const std::string& name) {
  const ImageMetadata& m = part.metadata;
  if (auto s = m.strings.find(name); s != m.strings.end()) return s->second;
  if (auto i = m.ints.find(name); i != m.ints.end()) return std::to_string(i->second);
  if (auto r = m.rationals.find(name); r != m.rationals.end())
    return fmt::format("{}/{}", r->second[0], r->second[1]);
  return "";
}

struct Tile {
  std::string path;
  std::unique_ptr<ExrFile> file;
  Box2i region;
  int index = 0, count = 0;
};

Tile openTile(const std::string& path) {
  Tile t;
  t.path = path;
  try {
    t.file = ExrFile::open(path);
  } catch (const RuntimeError& e) {
    throw InputError(e.what());  // a missing or damaged tile is bad input, as for comp and info
  }
  const PartInfo& part = t.file->parts().front();
  const std::string spec = attributeText(part, "passforge/tile");
  if (spec.empty())
    throw InputError(path +
                     ": not a passforge tile (no passforge/tile attribute; render it with "
                     "--tile I/N)");
  parseTileSpec(spec, t.index, t.count);
  t.region = part.dataWindow;
  for (const PartInfo& p : t.file->parts())
    if (!(p.dataWindow == t.region))
      throw InputError(path + ": its parts have different data windows");
  return t;
}

void checkBelongTogether(const std::vector<Tile>& tiles) {
  const Tile& first = tiles.front();
  const PartInfo& a = first.file->parts().front();
  for (const Tile& t : tiles) {
    const PartInfo& b = t.file->parts().front();
    for (const auto& [key, what] : tileIdentityKeys()) {
      const std::string x = attributeText(a, key), y = attributeText(b, key);
      if (x != y)
        throw InputError(
            fmt::format("{} ({}) is not a tile of the same render as {}: its {} ({}) is {}, not {}",
                        t.path, regionText(t.region), first.path, what, key,
                        y.empty() ? "absent" : y, x.empty() ? "absent" : x));
    }
    if (!(b.displayWindow == a.displayWindow))
      throw InputError(fmt::format("{} ({}): its display window differs from {}'s", t.path,
                                   regionText(t.region), first.path));
    if (b.compression != a.compression || t.file->parts().size() != first.file->parts().size())
      throw InputError(
          fmt::format("{} ({}): written with another compression or part layout "
                      "than {}",
                      t.path, regionText(t.region), first.path));
    if (t.count != first.count)
      throw InputError(fmt::format("{} is tile {}/{}, {} is tile {}/{}: not one split", t.path,
                                   t.index, t.count, first.path, first.index, first.count));
  }
}

// Every pixel of the display window in exactly one tile.
void checkCoverage(const std::vector<Tile>& tiles, const Box2i& frame) {
  for (size_t i = 0; i < tiles.size(); ++i) {
    const Tile& t = tiles[i];
    if (!(intersect(t.region, frame) == t.region))
      throw InputError(fmt::format("{} ({}) reaches outside the {}x{} frame", t.path,
                                   regionText(t.region), frame.width(), frame.height()));
    for (size_t j = 0; j < i; ++j)
      if (!intersect(t.region, tiles[j].region).empty())
        throw InputError(fmt::format("{} ({}) overlaps {} ({})", t.path, regionText(t.region),
                                     tiles[j].path, regionText(tiles[j].region)));
  }
  int64_t covered = 0;
  for (const Tile& t : tiles) covered += t.region.area();
  if (covered == frame.area()) return;
  // Name the first rows that lack pixels. Rows are swept between the tiles' edges, never
  // one by one: the display window comes from a file and may be huge.
  std::vector<int> edges{frame.minY, frame.maxY};
  for (const Tile& t : tiles) edges.insert(edges.end(), {t.region.minY, t.region.maxY});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto rowPixels = [&](int y) {
    int64_t n = 0;
    for (const Tile& t : tiles)
      if (y >= t.region.minY && y < t.region.maxY) n += t.region.width();
    return n;
  };
  int y0 = frame.minY, y1 = frame.minY;
  for (size_t k = 0; k + 1 < edges.size(); ++k)
    if (rowPixels(edges[k]) < frame.width()) {
      y0 = edges[k];
      y1 = edges[k + 1] - 1;
      while (k + 2 < edges.size() && rowPixels(edges[k + 1]) < frame.width())
        y1 = edges[++k + 1] - 1;
      break;
    }
  std::vector<int> present;
  for (const Tile& t : tiles) present.push_back(t.index);
  std::sort(present.begin(), present.end());
  std::string missing;
  for (int i = 0, k = 0; i < tiles.front().count; ++i) {
    if (k < static_cast<int>(present.size()) && present[static_cast<size_t>(k)] == i) {
      ++k;
      continue;
    }
    missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  }
  throw InputError(fmt::format(
      "the tiles do not cover the frame: rows {}-{} are missing{} ({} of {} tiles given)", y0, y1,
      missing.empty() ? ""
                      : " (tile " + missing + " of " + std::to_string(tiles.front().count) + ")",
      tiles.size(), tiles.front().count));
}

// The frame's layers in the render's order (its passforge/passes attribute), empty.
std::vector<ImageLayer> frameLayers(const Tile& first, const Box2i& frame) {
  const std::string text = attributeText(first.file->parts().front(), kPassManifestAttribute);
  if (text.empty())
    throw InputError(first.path + ": no passforge/passes attribute to rebuild the frame from");
  PassManifest manifest;
  try {
    manifest = readPassManifest(text);
  } catch (const InputError& e) {
    throw InputError(first.path + ": malformed passforge/passes attribute: " + e.what());
  }
  if (manifest.entries.empty())
    throw InputError(first.path + ": no passforge/passes attribute to rebuild the frame from");
  std::vector<ImageLayer> layers;
  for (PassManifestEntry& entry : manifest.entries) {
    ImageLayer layer;
    layer.name = entry.name;
    const LayerInfo* info = first.file->findLayer(layer.name);
    if (!info) throw InputError(first.path + ": no layer '" + layer.name + "' for its pass list");
    layer.channels = std::move(entry.channels);
    // Every channel the list names must be in the file before the frame is allocated.
    for (const std::string& c : layer.channels)
      if (std::none_of(info->channels.begin(), info->channels.end(),
                       [&](const ChannelInfo& ch) { return ch.shortName == c; }))
        throw InputError(first.path + ": layer '" + layer.name + "' has no channel " + c);
    layer.type = entry.type;
    layer.passClass = info->passClass;
    layer.pixels.assign(static_cast<size_t>(frame.area()) * layer.channels.size(), 0.f);
    layers.push_back(std::move(layer));
  }
  return layers;
}

// One read per strip of each part (every layer of the part at once: opening the file per
// layer made merging slower than rendering), scattered into the frame's layers.
void copyTile(const Tile& t, const Box2i& frame, std::vector<ImageLayer>& layers) {
  struct Target {
    ImageLayer* layer;
    size_t channel;
  };
  std::map<int, std::pair<std::vector<const ChannelInfo*>, std::vector<Target>>> byPart;
  for (ImageLayer& layer : layers) {
    const LayerInfo* info = t.file->findLayer(layer.name);
    if (!info) throw InputError(t.path + ": no layer '" + layer.name + "'");
    for (size_t c = 0; c < layer.channels.size(); ++c) {
      auto it =
          std::find_if(info->channels.begin(), info->channels.end(),
                       [&](const ChannelInfo& ch) { return ch.shortName == layer.channels[c]; });
      if (it == info->channels.end())
        throw InputError(t.path + ": layer '" + layer.name + "' has no channel " +
                         layer.channels[c]);
      auto& group = byPart[it->part];
      group.first.push_back(&*it);
      group.second.push_back({&layer, c});
    }
  }
  const size_t width = static_cast<size_t>(t.region.width());
  std::vector<float> strip;
  constexpr int kRows = 64;  // bounded memory whatever the frame size
  for (const auto& [part, group] : byPart) {
    const auto& [channels, targets] = group;
    const size_t n = channels.size();
    for (int y = 0; y < t.region.height(); y += kRows) {
      const int y1 = std::min(t.region.height(), y + kRows);
      t.file->readChannels(channels, y, y1, strip);
      for (int row = y; row < y1; ++row) {
        const size_t framePixel =
            static_cast<size_t>(t.region.minY + row - frame.minY) * frame.width() +
            static_cast<size_t>(t.region.minX - frame.minX);
        const float* src = strip.data() + static_cast<size_t>(row - y) * width * n;
        for (size_t k = 0; k < n; ++k) {
          const Target& target = targets[k];
          const size_t stride = target.layer->channels.size();
          float* dst = target.layer->pixels.data() + framePixel * stride + target.channel;
          for (size_t x = 0; x < width; ++x) dst[x * stride] = src[x * n + k];
        }
      }
    }
  }
}

bool wholeNumber(std::string_view text, int& out) {
  const char* end = text.data() + text.size();
  auto [stop, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && stop == end;
}

}  // namespace

Box2i tileBand(int index, int count, int width, int height) {
  if (count < 1 || index < 0 || index >= count)
    throw InputError(fmt::format("tile {}/{} does not exist: I runs from 0 to N-1", index, count));
  if (count > height)
    throw InputError(fmt::format("{} tiles of a {}-row frame: a tile is a band of at least one row",
                                 count, height));
  const auto row = [&](int i) {
    return static_cast<int>(static_cast<int64_t>(i) * height / count);
  };
  return Box2i{0, row(index), width, row(index + 1)};
}

void parseTileSpec(const std::string& text, int& index, int& count) {
  const size_t slash = text.find('/');
  const std::string_view s(text);
  if (slash == std::string::npos || !wholeNumber(s.substr(0, slash), index) ||
      !wholeNumber(s.substr(slash + 1), count) || count < 1 || index < 0 || index >= count)
    throw InputError("tile '" + text + "' is not I/N with 0 <= I < N (e.g. 0/4 .. 3/4)");
}

const std::vector<std::pair<std::string, std::string>>& tileIdentityKeys() {
  static const std::vector<std::pair<std::string, std::string>> keys{
      {"passforge/sceneHash", "scene"},
      {"passforge/frame", "frame"},
      {kPassManifestAttribute, "passes and pixel types"},
      {"software", "passforge version"},
      {"passforge/samples", "samples"},
      {"passforge/ocioConfig", "OCIO config"},
      {"passforge/workingSpace", "working space"}};
  return keys;
}

RenderImage mergeTiles(const std::vector<std::string>& paths, ExrWriteOptions& writeOptions) {
  if (paths.empty()) throw InputError("no tiles to merge");
  std::vector<Tile> tiles;
  for (const std::string& p : paths) tiles.push_back(openTile(p));
  checkBelongTogether(tiles);
  const PartInfo& part = tiles.front().file->parts().front();
  const Box2i frame = part.displayWindow;
  checkCoverage(tiles, frame);

  RenderImage image;
  image.displayWindow = frame;
  image.dataWindow = frame;
  image.layers = frameLayers(tiles.front(), frame);
  for (const Tile& t : tiles) copyTile(t, frame, image.layers);

  // The metadata of the render: any tile's, less what only a tile has.
  image.metadata = part.metadata;
  image.metadata.strings.erase("passforge/tile");
  image.metadata.strings.erase(kPassManifestAttribute);  // the writer writes its own
  // What a whole render of the still would have left out, decided over the whole frame.
  if (auto it = image.metadata.strings.find(kDropIfBlackAttribute);
      it != image.metadata.strings.end()) {
    std::vector<std::string> candidates;
    for (size_t start = 0; start <= it->second.size();) {
      const size_t comma = std::min(it->second.find(',', start), it->second.size());
      candidates.push_back(it->second.substr(start, comma - start));
      start = comma + 1;
    }
    image.metadata.strings.erase(it);
    if (!dropBlackLayers(image.layers, candidates).empty())
      image.metadata.strings["passforge/recipe"] =
          defaultRecipeJson(lightingLayerNames(image.layers));
  }
  int nonFinite = 0;
  float seconds = 0.f;
  for (const Tile& t : tiles) {
    const ImageMetadata& m = t.file->parts().front().metadata;
    if (auto it = m.ints.find("passforge/nonFinite"); it != m.ints.end()) nonFinite += it->second;
    if (auto it = m.floats.find("passforge/renderSeconds"); it != m.floats.end())
      seconds += it->second;
  }
  image.metadata.ints["passforge/nonFinite"] = nonFinite;
  image.metadata.floats["passforge/renderSeconds"] = seconds;
  if (auto it = part.metadata.strings.find("colorInteropID"); it != part.metadata.strings.end())
    image.colorInteropId = it->second;
  writeOptions = writeOptionsOf(*tiles.front().file);
  return image;
}

}  // namespace pf
