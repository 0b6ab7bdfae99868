// `passforge comp`: runs a compiled recipe strip by strip over the input EXRs.
#include "comp/comp_runner.h"

#include <fmt/core.h>
#include <fmt/format.h>
#include <tbb/concurrent_queue.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>

#include "comp/comp_output.h"
#include "comp/comp_program.h"
#include "comp/recipe_parse.h"
#include "comp/recipe_source.h"
#include "core/error.h"
#include "core/progress.h"
#include "io/color_manager.h"
#include "io/exr_compression.h"
#include "io/exr_reader.h"
#include "io/exr_window_read.h"
#include "passes/pass_manifest.h"

namespace pf {
namespace {

// Bad input files are the user's to fix: exit 2, not 1.
std::unique_ptr<ExrFile> openInputExr(const std::string& path) {
  try {
    return ExrFile::open(path);
  } catch (const RuntimeError& e) {
    throw InputError(e.what());
  }
}

std::string describeLayer(const LayerInfo& layer) {
  std::vector<std::string> channels;
  for (const ChannelInfo& c : layer.channels) channels.push_back(c.shortName);
  return fmt::format("{} ({})", layerLabel(layer), fmt::join(channels, ","));
}

// The layer a recipe names: by label ("diffuse (right)", io/exr_reader.h), or by name in the
// default view.
const LayerInfo* layerByKey(const ExrFile& file, const std::string& key) {
  for (const LayerInfo& layer : file.layers())
    if (!layer.view.empty() && layerLabel(layer) == key) return &layer;
  return file.findLayer(key);
}

// The layers of the input and of any plate files the recipe names, opened on first use.
class ExrCatalog final : public LayerCatalog {
 public:
  explicit ExrCatalog(const std::string& input) { files_[""] = open(input); }

  const ExrFile& file(const std::string& name) const {
    auto it = files_.find(name);
    if (it == files_.end()) it = files_.emplace(name, open(name)).first;
    return *it->second.file;
  }

  const std::vector<std::string>* findLayer(const std::string& file,
                                            const std::string& layer) const override {
    const Entry& entry = entryOf(file);
    auto it = entry.channels.find(layer);
    return it == entry.channels.end() ? nullptr : &it->second;
  }

  std::vector<std::string> describeLayers(const std::string& name) const override {
    std::vector<std::string> out;
    for (const LayerInfo& layer : file(name).layers()) out.push_back(describeLayer(layer));
    return out;
  }

  std::vector<std::string> fastPathNotes() const {
    std::vector<std::string> notes;
    for (const auto& [name, entry] : files_)
      for (std::string& note : describeReadFallbacks(*entry.file)) notes.push_back(std::move(note));
    return notes;
  }

  std::string displayName(const std::string& name) const override {
    return "'" + file(name).path() + "'";
  }

 private:
  struct Entry {
    std::unique_ptr<ExrFile> file;
    std::map<std::string, std::vector<std::string>> channels;  // layer -> short names
  };

  static Entry open(const std::string& path) {
    Entry entry;
    entry.file = openInputExr(path);
    for (const LayerInfo& layer : entry.file->layers()) {
      std::vector<std::string>& names = entry.channels[layerLabel(layer)];
      for (const ChannelInfo& c : layer.channels) names.push_back(c.shortName);
    }
    // A multi-view file's default view answers to the bare layer names too.
    for (const LayerInfo& layer : entry.file->layers())
      if (!layer.view.empty() && entry.file->findLayer(layer.name) == &layer)
        entry.channels.emplace(layer.name, entry.channels[layerLabel(layer)]);
    return entry;
  }

  const Entry& entryOf(const std::string& name) const {
    file(name);
    return files_.at(name);
  }

  mutable std::map<std::string, Entry> files_;
};

const ChannelInfo* channelInfo(const ExrFile& file, const ChannelRef& ref) {
  const LayerInfo* layer = layerByKey(file, ref.layer);
  if (!layer) return nullptr;
  for (const ChannelInfo& c : layer->channels)
    if (c.shortName == ref.channel) return &c;
  return nullptr;  // compileRecipe only names channels the catalog listed
}

// What to read from one file for every strip, placed in the output's frame.
struct FileReader {
  const ExrFile* file = nullptr;
  std::vector<const ChannelInfo*> channels;
  Box2i window;  // the union of the data windows of `channels`' parts

  // Rows [y0, y1) of `frame` into `out`: each channel in its own part's data window, 0
  // where it has no pixels.
  void read(const Box2i& frame, int y0, int y1, std::vector<float>& out) const {
    try {
      readChannelsInWindow(*file, channels, frame, y0, y1, out);
    } catch (const RuntimeError& e) {
      throw InputError(e.what());  // a truncated or damaged input
    }
  }
};

int chooseStripRows(int requested, int width, size_t channelsPerPixel, int chunk, int alignment) {
  int unit = std::lcm(std::max(chunk, 1), std::max(alignment, 1));
  if (requested > 0) return (requested + unit - 1) / unit * unit;
  // About 8 MiB of input per strip: a few strips in flight stay far below one layer of 4K.
  const size_t bytesPerRow = std::max<size_t>(1, size_t(width) * channelsPerPixel * sizeof(float));
  int rows = int(std::clamp<size_t>((8u << 20) / bytesPerRow, 16, 512));
  return std::max(unit, rows / unit * unit);
}

PixelType outputType(const ExrFile& input, const std::string& channel,
                     const std::vector<const ChannelInfo*>& read) {
  if (const LayerInfo* beauty = input.findLayer("beauty"))
    for (const ChannelInfo& c : beauty->channels)
      if (c.shortName == channel) return c.type;
  for (const ChannelInfo* c : read)
    if (c->type == PixelType::Float) return PixelType::Float;
  return read.empty() ? PixelType::Float : PixelType::Half;
}

// The input's header, minus what no longer describes the output, plus what comp did.
void describeOutput(const CompOptions& options, const ChosenRecipe& recipe,
                    const std::vector<std::string>& channels, const std::vector<PixelType>& types,
                    const PartInfo& source, ExrStripSpec& spec) {
  spec.metadata = source.metadata;
  spec.otherAttributes = source.otherAttributes;
  for (const char* stale : {"name", "passforge/recipe", kPassManifestAttribute, "chunkCount",
                            "openexr:chunkCount", "type", "version"}) {
    spec.metadata.strings.erase(stale);
    spec.metadata.ints.erase(stale);
    spec.otherAttributes.erase(stale);
  }
  bool allFloat =
      std::all_of(types.begin(), types.end(), [](PixelType t) { return t == PixelType::Float; });
  PassManifest manifest;
  manifest.entries.push_back(
      {"beauty", PassClass::Beauty, channels, allFloat ? PixelType::Float : PixelType::Half});
  spec.metadata.strings[kPassManifestAttribute] = writePassManifest(manifest);
  spec.metadata.strings["passforge/comp/input"] = options.input;
  spec.metadata.strings["passforge/comp/recipeOrigin"] = recipe.recipe.origin;
  spec.metadata.strings["passforge/comp/recipe"] = recipe.json;
  if (!options.gains.empty())
    spec.metadata.strings["passforge/comp/gains"] =
        fmt::format("{}", fmt::join(options.gains, " "));
  spec.metadata.strings["passforge/comp/software"] = "passforge " PASSFORGE_VERSION;
}

struct Strip {
  int y0 = 0, y1 = 0;
  std::vector<std::vector<float>> fileData;   // per file: its channels for rows [y0, y1)
  std::unique_ptr<StripEvaluator> evaluator;  // per strip, so strips compute in parallel
  const float* result = nullptr;
};

// One reader per file of the program. The output's data window is the union of the
// windows of the input's layers the recipe reads (Nuke's bbox union); plates are placed in it.
std::vector<FileReader> makeReaders(const CompProgram& program, const ExrCatalog& catalog) {
  std::vector<FileReader> readers(program.files.size());
  for (size_t f = 0; f < program.files.size(); ++f) {
    FileReader& r = readers[f];
    r.file = &catalog.file(program.files[f]);
    for (const ChannelRef& ref : program.fileChannels[f]) {
      const ChannelInfo* c = channelInfo(*r.file, ref);
      if (!c)
        throw InputError(fmt::format("'{}' has no channel '{}' in layer '{}'", r.file->path(),
                                     ref.channel, ref.layer));
      r.channels.push_back(c);
    }
    r.window =
        r.channels.empty() ? r.file->parts()[0].dataWindow : unionOfWindows(*r.file, r.channels);
  }
  return readers;
}

std::unique_ptr<CompOutput> openOutput(const CompOptions& options, int bits,
                                       const ChosenRecipe& recipe, const CompProgram& program,
                                       const FileReader& input) {
  const std::vector<std::string>& channels = program.outputChannels();
  const Box2i& window = input.window;
  if (isExrPath(options.output)) {
    const PartInfo& part =
        input.file->parts()[input.channels.empty() ? 0 : input.channels.front()->part];
    ExrStripSpec spec;
    spec.dataWindow = window;
    spec.displayWindow = part.displayWindow;
    spec.channelNames = channels;
    for (const std::string& c : channels)
      spec.channelTypes.push_back(outputType(*input.file, c, input.channels));
    spec.compression = part.compression.empty() ? "zip" : part.compression;
    describeOutput(options, recipe, channels, spec.channelTypes, part, spec);
    return openExrOutput(options.output, spec);
  }
  std::unique_ptr<ColorManager> cm = ColorManager::load(
      ColorSettings::forDisplay(options.colorConfig, options.display, options.view));
  DisplayOutputSettings display;
  display.width = window.width();
  display.height = window.height();
  display.channels = channels;
  display.bits = bits;
  display.displayView = cm->displayView(options.display, options.view);
  return openDisplayOutput(options.output, display);
}

// comp reads its inputs while it writes, and renames the result over the output at the end:
// an output that is an input would replace it (a 39-channel render with a 4-channel comp).
// With --force that is what the user asked for, and safe: the inputs stay open until then.
void checkOutputIsNoInput(const CompOptions& options, const CompProgram& program,
                          const ExrCatalog& catalog) {
  if (options.force) return;
  std::error_code ec;
  if (!std::filesystem::exists(options.output, ec)) return;
  for (const std::string& name : program.files) {
    const std::string& input = catalog.file(name).path();
    if (std::filesystem::equivalent(options.output, input, ec))
      throw InputError(fmt::format(
          "the output '{}' is the {} '{}': comp would replace a file it reads (choose another "
          "-o, or give --force to replace it)",
          options.output, name.empty() ? "input" : "plate", input));
  }
}

int stripRowsFor(const CompOptions& options, const CompProgram& program,
                 const std::vector<FileReader>& readers, const CompOutput& output) {
  size_t channelsPerPixel = program.outputChannels().size();
  for (const auto& refs : program.fileChannels) channelsPerPixel += refs.size();
  // Results share buffers once dead (result_slots.h): count the buffers, not the results.
  for (int channels : assignResultSlots(program).slotChannels) channelsPerPixel += size_t(channels);
  int chunk = 1;  // chunk heights are 1, 16, 32 or 256: the largest is a multiple of the others
  for (const FileReader& r : readers)
    for (const ChannelInfo* c : r.channels)
      chunk = std::max(chunk, chunkRows(r.file->parts()[c->part].compression));
  return chooseStripRows(options.stripRows, readers[0].window.width(), channelsPerPixel, chunk,
                         output.rowAlignment());
}

// Reads, computes and writes every strip; returns the number of strips. Strips are handed
// out in order, read (decoded) and computed in parallel, and written in order.
int runStrips(const CompProgram& program, const std::vector<FileReader>& readers, int rows,
              int threads, CompOutput& output, ProgressReporter& progress) {
  const Box2i& window = readers[0].window;
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  const int tokens = arena.max_concurrency() + 1;
  std::vector<Strip> pool(tokens);
  tbb::concurrent_queue<Strip*> idle;
  for (Strip& s : pool) {
    s.fileData.resize(program.files.size());
    s.evaluator = std::make_unique<StripEvaluator>(program);
    idle.push(&s);
  }

  int nextRow = 0;
  int strips = 0;
  auto nextStrip = [&](tbb::flow_control& fc) -> Strip* {
    if (nextRow >= window.height()) {
      fc.stop();
      return nullptr;
    }
    Strip* s = nullptr;
    idle.try_pop(s);  // never empty: the pipeline keeps at most `tokens` strips in flight
    s->y0 = nextRow;
    s->y1 = nextRow = std::min(nextRow + rows, window.height());
    ++strips;
    return s;
  };
  auto readAndCompute = [&](Strip* s) {
    for (size_t f = 0; f < readers.size(); ++f)
      readers[f].read(window, s->y0, s->y1, s->fileData[f]);
    std::vector<float*> pointers;
    for (std::vector<float>& data : s->fileData) pointers.push_back(data.data());
    s->result = s->evaluator->run(pointers, size_t(window.width()) * size_t(s->y1 - s->y0));
    return s;
  };
  auto write = [&](Strip* s) {
    output.writeRows(s->y0, s->y1, s->result);
    progress.advance(size_t(s->y1 - s->y0));
    idle.push(s);
  };
  arena.execute([&] {
    using tbb::filter_mode;
    tbb::parallel_pipeline(
        tokens, tbb::make_filter<void, Strip*>(filter_mode::serial_in_order, nextStrip) &
                    tbb::make_filter<Strip*, Strip*>(filter_mode::parallel, readAndCompute) &
                    tbb::make_filter<Strip*, void>(filter_mode::serial_in_order, write));
  });
  return strips;
}

}  // namespace

CompReport runComp(const CompOptions& options) {
  // Everything that can be wrong with the input is found before the output is created.
  const int bits = checkCompOutputPath(options.output, options.bits);
  std::vector<PassGain> gains;
  for (const std::string& g : options.gains) gains.push_back(parsePassGain(g));
  ExrCatalog catalog(options.input);
  const ChosenRecipe recipe =
      options.recipeText.empty()
          ? chooseRecipe(catalog.file(""), options.recipeFile)
          : ChosenRecipe{parseRecipe(options.recipeText, options.recipeName), options.recipeText};
  const CompProgram program = compileRecipe(recipe.recipe, catalog, gains);
  const std::vector<FileReader> readers = makeReaders(program, catalog);
  checkOutputIsNoInput(options, program, catalog);

  std::unique_ptr<CompOutput> output = openOutput(options, bits, recipe, program, readers[0]);
  const int rows = stripRowsFor(options, program, readers, *output);
  ProgressReporter progress("comp", size_t(readers[0].window.height()), options.progress, "rows");
  progress.setCallback(options.onProgress);
  const int strips = runStrips(program, readers, rows, options.threads, *output, progress);
  progress.finish();
  output->commit();

  CompReport report;
  report.width = readers[0].window.width();
  report.height = readers[0].window.height();
  report.channels = program.outputChannels();
  report.recipeOrigin = recipe.recipe.origin;
  report.strips = strips;
  report.fastPathNotes = catalog.fastPathNotes();
  if (const std::string why = output->fastPathNote(); !why.empty())
    report.fastPathNotes.push_back(
        fmt::format("wrote '{}' through OpenImageIO, not the fast path: {}", options.output, why));
  for (const SourceRead& s : program.sources)
    report.layersRead.push_back(fmt::format("{}{} ({})", s.file ? program.files[s.file] + ":" : "",
                                            s.layer, fmt::join(s.channels, ",")));
  return report;
}

}  // namespace pf
