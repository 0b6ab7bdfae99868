// `passforge sheet`: lays out one labeled thumbnail per layer of an EXR.
#include "comp/contact_sheet.h"

#include <fmt/core.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/printable_text.h"
#include "core/progress.h"
#include "io/color_manager.h"
#include "io/display_image.h"
#include "io/exr_compression.h"
#include "io/exr_reader.h"
#include "io/exr_window_read.h"
#include "io/id_palette.h"
#include "io/layer_class.h"
#include "io/oiio_loader.h"
#include "io/strip_downsampler.h"

namespace pf {
namespace {

enum class TileKind { Color, Range, Ids, Crypto };

TileKind tileKind(const LayerInfo& layer) {
  std::vector<std::string> channels;
  for (const ChannelInfo& c : layer.channels) channels.push_back(c.shortName);
  switch (layerContent(layer.name, layer.passClass, channels)) {
    case LayerContent::Color:
      return TileKind::Color;
    case LayerContent::Id:
      return TileKind::Ids;
    case LayerContent::Cryptomatte:
      return TileKind::Crypto;
    case LayerContent::Utility:
    case LayerContent::Normal:
    case LayerContent::Uv:
    case LayerContent::OtherData:
      break;
  }
  return TileKind::Range;
}

int channelNamed(const LayerInfo& layer, const char* name) {
  for (size_t c = 0; c < layer.channels.size(); ++c)
    if (layer.channels[c].shortName == name) return int(c);
  return -1;
}

// Which layer channels become the tile's R, G, B (-1 = black).
std::array<int, 3> shownChannels(const LayerInfo& layer) {
  int r = channelNamed(layer, "R"), g = channelNamed(layer, "G"), b = channelNamed(layer, "B");
  if (r >= 0 && g >= 0 && b >= 0) return {r, g, b};
  std::vector<int> color;
  for (size_t c = 0; c < layer.channels.size(); ++c)
    if (layer.channels[c].shortName != "A") color.push_back(int(c));
  if (color.empty()) color.push_back(0);
  if (color.size() == 1) return {color[0], color[0], color[0]};
  if (color.size() == 2) return {color[0], color[1], -1};
  return {color[0], color[1], color[2]};
}

std::string number(float v) {
  return fmt::format("{:.4g}", v);
}

struct LayerTile {
  const LayerInfo* layer = nullptr;
  TileKind kind = TileKind::Color;
  std::unique_ptr<StripDownsampler> thumbnail;
  std::vector<size_t> stripSlots;  // of its channels in its group's strips
  int group = 0;
  std::vector<float> rgba;  // display-referred tile
  std::string caption;
};

struct ReadGroup {  // layers whose parts share one data window, read together
  Box2i window;
  std::string compression;
  std::vector<const ChannelInfo*> channels;
};

void readGroup(const ExrFile& file, const ReadGroup& group, std::vector<LayerTile*>& tiles,
               ProgressReporter& progress) {
  const size_t stride = group.channels.size();
  const size_t bytesPerRow =
      std::max<size_t>(1, size_t(group.window.width()) * stride * sizeof(float));
  const int chunk = chunkRows(group.compression);
  int rows = int(std::clamp<size_t>((16u << 20) / bytesPerRow, 1, 512));
  rows = std::max(chunk, rows / chunk * chunk);

  struct Strip {
    int y0 = 0, y1 = 0;
    std::vector<float> data;
  };
  int next = 0;
  // Read one strip (OpenEXR decodes its chunks in parallel) while the previous one is
  // folded into the thumbnails, one layer per task.
  auto readNext = [&](tbb::flow_control& fc) -> std::shared_ptr<Strip> {
    if (next >= group.window.height()) {
      fc.stop();
      return nullptr;
    }
    auto s = std::make_shared<Strip>();
    s->y0 = next;
    s->y1 = next = std::min(next + rows, group.window.height());
    try {
      readChannelsInWindow(file, group.channels, group.window, s->y0, s->y1, s->data);
    } catch (const RuntimeError& e) {
      throw InputError(e.what());  // a truncated or damaged input
    }
    return s;
  };
  auto accumulate = [&](std::shared_ptr<Strip> s) {
    tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
      tiles[i]->thumbnail->add(interleavedChannels(s->data.data(), stride, tiles[i]->stripSlots),
                               s->y0, s->y1);
    });
    progress.advance(size_t(s->y1 - s->y0));
  };
  tbb::parallel_pipeline(2, tbb::make_filter<void, std::shared_ptr<Strip>>(
                                tbb::filter_mode::serial_in_order, readNext) &
                                tbb::make_filter<std::shared_ptr<Strip>, void>(
                                    tbb::filter_mode::serial_in_order, accumulate));
}

// Fills tile.rgba (display-referred) and tile.caption from the finished thumbnail.
void finishTile(LayerTile& tile, const ColorConversion& displayView) {
  const StripDownsampler& thumb = *tile.thumbnail;
  const std::vector<float> values = thumb.pixels();
  const size_t n = size_t(thumb.width()) * thumb.height();
  const int nch = thumb.channels();
  const std::array<int, 3> shown = shownChannels(*tile.layer);
  tile.rgba.assign(n * 4, 1.f);

  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  size_t nonFinite = 0;
  for (int c : shown) {
    if (c < 0) continue;
    const ValueRange& r = thumb.range(c);
    nonFinite += r.nonFinite;
    if (r.empty()) continue;
    lo = std::min(lo, r.min);
    hi = std::max(hi, r.max);
  }
  const bool empty = !(lo <= hi);

  std::vector<std::string> channelNames;
  for (const ChannelInfo& c : tile.layer->channels) channelNames.push_back(c.shortName);
  std::string detail;
  switch (tile.kind) {
    case TileKind::Color:
      for (size_t p = 0; p < n; ++p)
        for (int k = 0; k < 3; ++k)
          tile.rgba[p * 4 + k] = shown[k] < 0 ? 0.f : values[p * nch + shown[k]];
      displayView.apply(tile.rgba.data(), n);
      detail = fmt::format("{} ({})", fmt::join(channelNames, ","),
                           tile.layer->channels[0].type == PixelType::Half ? "half" : "float");
      if (!empty) detail += lo == 0.f && hi == 0.f ? " all 0" : fmt::format(" max {}", number(hi));
      break;
    case TileKind::Range: {
      // A constant layer shows as mid gray; one without finite values as black.
      const float flat = empty ? 0.f : 0.5f;
      const float scale = empty || hi == lo ? 0.f : 1.f / (hi - lo);
      for (size_t p = 0; p < n; ++p)
        for (int k = 0; k < 3; ++k) {
          float& out = tile.rgba[p * 4 + k];
          if (shown[k] < 0)
            out = 0.f;
          else
            out = scale == 0.f ? flat : (values[p * nch + shown[k]] - lo) * scale;
        }
      detail =
          empty ? std::string("no finite values")
                : fmt::format("{} [{}, {}]", fmt::join(channelNames, ","), number(lo), number(hi));
      break;
    }
    case TileKind::Ids:
      for (size_t p = 0; p < n; ++p) {
        const std::array<float, 3> rgb = idColor(values[p * nch + std::max(shown[0], 0)]);
        std::copy(rgb.begin(), rgb.end(), &tile.rgba[p * 4]);
      }
      detail = empty ? std::string("no finite values")
                     : fmt::format("ids {}..{}", number(lo), number(hi));
      break;
    case TileKind::Crypto: {
      // The colour of the layer's first-ranked id (R), darkened by its coverage (G): the
      // 00 layer is the familiar Cryptomatte view, 01.. show the ids behind edges.
      size_t named = 0;
      for (size_t p = 0; p < n; ++p) {
        const float coverage = std::clamp(values[p * nch + 1], 0.f, 1.f);
        const std::array<float, 3> rgb = cryptomatteIdColor(values[p * nch]);
        for (int k = 0; k < 3; ++k) tile.rgba[p * 4 + k] = rgb[k] * coverage;
        named += values[p * nch] != 0.f;
      }
      detail = fmt::format("Cryptomatte ids, {} of {} pixels named", named, n);
      break;
    }
  }
  if (nonFinite > 0) detail += fmt::format(", {} NaN/Inf", nonFinite);
  tile.caption = fmt::format("{} | {}", toString(tile.layer->passClass), detail);
}

// Draws text into an RGBA float canvas with the first font OIIO can load; false when none can.
class Labeler {
 public:
  // Draws into `canvas` (width x height RGBA floats) from now on; the font found stays.
  void target(std::vector<float>& canvas, int width, int height) {
    canvas_ = &canvas;
    width_ = width;
    height_ = height;
  }

  bool draw(int x, int y, std::string text, int size, int maxWidth,
            const std::array<float, 4>& color) {
    const oiio::Library& library = oiioLibrary();
    for (size_t f = font_; f < kFonts.size(); ++f) {
      // Shorten until it fits the cell.
      std::string shown = text;
      int shownWidth = library.textWidth(shown, size, kFonts[f]);
      if (shownWidth < 0) continue;
      while (shownWidth > maxWidth && shown.size() > 4) {
        shown = shown.substr(0, shown.size() - 4) + "...";
        shownWidth = library.textWidth(shown, size, kFonts[f]);
      }
      if (library.drawText(canvas_->data(), width_, height_, x, y, shown, size, kFonts[f],
                           color.data())) {
        font_ = f;
        return true;
      }
    }
    font_ = kFonts.size();
    return false;
  }

 private:
  // DejaVu comes with Debian's fonts-dejavu-core; "" lets OIIO pick a system font. The file
  // first: OIIO resolves a font name by listing the font folders at every call, which cost
  // ~4 ms a label (40 s for 10 000 layers).
  static inline const std::vector<std::string> kFonts = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "DejaVuSans", ""};
  std::vector<float>* canvas_ = nullptr;
  int width_ = 0, height_ = 0;
  size_t font_ = 0;
};

}  // namespace

SheetReport runSheet(const SheetOptions& options) {
  checkDisplayImagePath(options.output, options.bits);
  if (options.tileWidth < 16)
    throw InputError(fmt::format("--tile-width {} is too small (at least 16)", options.tileWidth));
  std::unique_ptr<ExrFile> file;
  try {
    file = ExrFile::open(options.input);
  } catch (const RuntimeError& e) {
    throw InputError(e.what());
  }
  if (file->layers().empty()) throw InputError(fmt::format("'{}' has no layers", options.input));

  ColorSettings settings;
  settings.configPath = options.colorConfig;
  settings.display = options.display;
  settings.view = options.view;
  std::unique_ptr<ColorManager> cm = ColorManager::load(settings);
  std::shared_ptr<const ColorConversion> displayView =
      cm->displayView(options.display, options.view);

  // Group layers by data window; size each thumbnail from its window.
  std::vector<LayerTile> tiles;
  std::vector<ReadGroup> groups;
  // Window -> group, so 10 000 layers in as many parts find their group without a search.
  std::map<std::array<int, 4>, int> groupOf;
  for (const LayerInfo& layer : file->layers()) {
    const PartInfo& part = file->parts()[layer.channels[0].part];
    const Box2i& window = layer.dataWindow;  // its part's; the union should it span parts
    const auto [known, added] = groupOf.emplace(
        std::array<int, 4>{window.minX, window.minY, window.maxX, window.maxY}, int(groups.size()));
    const int g = known->second;
    if (added) groups.push_back({window, part.compression, {}});
    LayerTile tile;
    tile.layer = &layer;
    tile.kind = tileKind(layer);
    tile.group = g;
    for (const ChannelInfo& c : layer.channels) {
      tile.stripSlots.push_back(groups[g].channels.size());
      groups[g].channels.push_back(&c);
    }
    int w = std::min(options.tileWidth, window.width());
    int h = std::max(1, int(std::lround(double(w) * window.height() / window.width())));
    const int maxHeight = options.tileWidth * 3 / 2;
    if (h > maxHeight) {
      h = maxHeight;
      w = std::max(1, int(std::lround(double(h) * window.width() / window.height())));
    }
    DownsampleRule rule;  // ids keep one source value per pixel: a mean means nothing there
    rule.value = tile.kind == TileKind::Ids || tile.kind == TileKind::Crypto ? BoxValue::First
                                                                             : BoxValue::Mean;
    rule.finiteOnly = true;
    tile.thumbnail = std::make_unique<StripDownsampler>(
        DownsampleGrid::spread(window.width(), window.height(), w, h), int(layer.channels.size()),
        rule);
    tiles.push_back(std::move(tile));
  }

  size_t totalRows = 0;
  for (const ReadGroup& g : groups) totalRows += size_t(g.window.height());
  ProgressReporter progress("sheet", totalRows, options.progress, "rows");
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    std::vector<std::vector<LayerTile*>> members(groups.size());
    for (LayerTile& t : tiles) members[size_t(t.group)].push_back(&t);
    for (size_t g = 0; g < groups.size(); ++g) readGroup(*file, groups[g], members[g], progress);
    progress.finish();
    tbb::parallel_for(size_t(0), tiles.size(),
                      [&](size_t i) { finishTile(tiles[i], *displayView); });
  });

  // Layout: a header line, then cells of thumbnail + two caption lines.
  constexpr int kMargin = 12, kGap = 12, kHeader = 34, kCaption = 40, kNameSize = 15,
                kTextSize = 12;
  const int count = int(tiles.size());
  const int columns = options.columns > 0 ? std::min(options.columns, count) : std::min(count, 4);
  const int rowsOfCells = (count + columns - 1) / columns;
  int cellWidth = 0, tileHeight = 0;
  for (const LayerTile& t : tiles) {
    cellWidth = std::max(cellWidth, t.thumbnail->width());
    tileHeight = std::max(tileHeight, t.thumbnail->height());
  }
  cellWidth = std::max(cellWidth, 160);
  const int cellHeight = tileHeight + kCaption;
  const int width = 2 * kMargin + columns * cellWidth + (columns - 1) * kGap;
  const int height = kHeader + kMargin + rowsOfCells * cellHeight + (rowsOfCells - 1) * kGap;

  // The sheet is drawn and written one row of cells at a time (the header with the first):
  // memory follows one band, not the sheet (10 000 layers make a sheet of 700 x 170 000).
  QuantizeOptions quantize;
  quantize.bits = options.bits;
  quantize.dither = true;
  DisplayImageStream sheet(options.output, width, height, quantize);
  const PartInfo& first = file->parts()[0];
  const std::string title =
      fmt::format("{}  |  {}x{} data window of {}x{}  |  {} layers",
                  printableText(std::filesystem::path(options.input).filename().string()),
                  first.dataWindow.width(), first.dataWindow.height(), first.displayWindow.width(),
                  first.displayWindow.height(), count);
  bool labeled = true;
  Labeler labeler;
  std::vector<float> band;
  for (int row = 0; row < rowsOfCells; ++row) {
    const int bandTop = row == 0 ? 0 : kHeader + row * (cellHeight + kGap);
    const int bandBottom =
        row + 1 == rowsOfCells ? height : kHeader + (row + 1) * (cellHeight + kGap);
    const int bandHeight = bandBottom - bandTop;
    band.resize(size_t(width) * size_t(bandHeight) * 4);
    for (size_t p = 0; p < band.size(); p += 4) {
      band[p] = band[p + 1] = band[p + 2] = 0.13f;
      band[p + 3] = 1.f;
    }
    labeler.target(band, width, bandHeight);
    if (row == 0)
      labeled = labeler.draw(kMargin, 24, title, 17, width - 2 * kMargin, {1.f, 1.f, 1.f, 1.f});
    for (int i = row * columns; i < std::min(count, (row + 1) * columns); ++i) {
      LayerTile& t = tiles[i];
      const int x0 = kMargin + (i % columns) * (cellWidth + kGap);
      const int y0 = kHeader + row * (cellHeight + kGap) - bandTop;
      const int w = t.thumbnail->width(), h = t.thumbnail->height();
      for (int y = 0; y < h; ++y)
        std::copy_n(&t.rgba[size_t(y) * w * 4], size_t(w) * 4,
                    &band[(size_t(y0 + y) * width + x0) * 4]);
      std::vector<float>().swap(t.rgba);  // drawn: its pixels are no longer needed
      // Names come from the file: escaped like every text passforge prints.
      if (labeled)
        labeled = labeler.draw(x0, y0 + h + 17, printableText(layerLabel(*t.layer)), kNameSize,
                               cellWidth, {1.f, 1.f, 1.f, 1.f}) &&
                  labeler.draw(x0, y0 + h + 33, printableText(t.caption), kTextSize, cellWidth,
                               {0.7f, 0.7f, 0.7f, 1.f});
    }
    sheet.writeRows(bandTop, bandBottom, band.data());
  }
  sheet.commit();
  SheetReport report{width, height, count, labeled, {}, describeReadFallbacks(*file)};
  for (int i = 0; i < count; ++i)
    report.tiles.push_back({layerLabel(*tiles[i].layer), tiles[i].caption,
                            kMargin + (i % columns) * (cellWidth + kGap),
                            kHeader + (i / columns) * (cellHeight + kGap),
                            tiles[i].thumbnail->width(), tiles[i].thumbnail->height()});
  return report;
}

}  // namespace pf
