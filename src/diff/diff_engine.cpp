// Opens two EXRs, matches their layers and streams both through the metrics.
#include "diff/diff_engine.h"

#include <fmt/core.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>

#include "core/error.h"
#include "core/progress.h"
#include "diff/cryptomatte_diff.h"
#include "diff/layer_match.h"
#include "diff/metadata_diff.h"
#include "diff/metrics.h"
#include "diff/recombination.h"
#include "diff/strip_pair_reader.h"
#include "diff/verdict.h"
#include "io/exr_compression.h"
#include "io/exr_reader.h"
#include "io/exr_window_read.h"

namespace pf {

namespace {

FileSummary summarize(const ExrFile& f) {
  FileSummary s;
  s.path = f.path();
  s.parts = int(f.parts().size());
  s.layers = int(f.layers().size());
  if (!f.parts().empty()) {
    s.displayWindow = f.parts()[0].displayWindow;
    s.dataWindow = unionOfDataWindows(f);  // part 0's in a file of one data window
  }
  return s;
}

// The frame a file is compared in: the union of its parts' data windows (each layer is 0
// outside its own), in part 0's display window.
struct Frame {
  Box2i dataWindow, displayWindow;
  bool operator==(const Frame&) const = default;
};

Frame frameOf(const ExrFile& f) {
  return {unionOfDataWindows(f), f.parts()[0].displayWindow};
}

std::string boxText(const Box2i& b) {
  return fmt::format("{}x{} at ({}, {})", b.width(), b.height(), b.minX, b.minY);
}

std::string windowText(const Frame& f) {
  return fmt::format("data window {} in a {}x{} display window", boxText(f.dataWindow),
                     f.displayWindow.width(), f.displayWindow.height());
}

// "" when every part has the first part's display window.
std::string partWindowProblem(const ExrFile& f) {
  for (size_t p = 1; p < f.parts().size(); ++p)
    if (f.parts()[p].displayWindow != f.parts()[0].displayWindow)
      return fmt::format("{}: part {} ('{}') has a {}x{} display window, part 0 a {}x{}", f.path(),
                         p, f.parts()[p].name, f.parts()[p].displayWindow.width(),
                         f.parts()[p].displayWindow.height(), f.parts()[0].displayWindow.width(),
                         f.parts()[0].displayWindow.height());
  return "";
}

// The part layout as metadata lines, so single- vs multi-part shows up in the listing.
void addLayoutMetadata(const ExrFile& ref, const ExrFile& act, const MetadataRules& rules,
                       std::vector<MetadataDifference>& out) {
  auto describe = [](const ExrFile& f, bool compression) {
    std::string s;
    for (const PartInfo& p : f.parts())
      s += (s.empty() ? "" : ", ") + (compression ? p.compression : p.name);
    return compression ? s
                       : fmt::format("{} part{}{}{}", f.parts().size(),
                                     f.parts().size() == 1 ? "" : "s", s.empty() ? "" : ": ", s);
  };
  for (auto [key, compression] : {std::pair{"compression", true}, std::pair{"parts", false}}) {
    if (std::find(rules.ignore.begin(), rules.ignore.end(), key) != rules.ignore.end()) continue;
    std::string a = describe(ref, compression), b = describe(act, compression);
    if (a == b) continue;
    MetadataDifference d;
    d.key = key;
    d.reference = a;
    d.actual = b;
    d.failing = std::find(rules.failOn.begin(), rules.failOn.end(), key) != rules.failOn.end();
    out.push_back(std::move(d));
  }
}

// The channels read from one file per strip; a channel needed twice is read once.
struct ReadList {
  std::vector<const ChannelInfo*> channels;
  std::map<const ChannelInfo*, size_t> slots;
  size_t add(const ChannelInfo* c) {
    auto [it, inserted] = slots.emplace(c, channels.size());
    if (inserted) channels.push_back(c);
    return it->second;
  }
};

StripChannels view(const std::vector<float>& buffer, size_t slotCount,
                   const std::vector<size_t>& slots) {
  StripChannels v;
  for (size_t s : slots) {
    v.channel.push_back(buffer.data() + s);
    v.stride.push_back(slotCount);
  }
  return v;
}

struct LayerJob {
  size_t result = 0;  // index in DiffResult::layers
  LayerThreshold threshold;
  std::vector<std::string> channelNames;
  std::vector<size_t> refSlots, newSlots;
  Box2i region;            // where either file's layer has pixels (its windows' union)
  bool wholeFrame = true;  // region is the frame: whole strips go to the metrics
  int thumbnail = -1;   // index in DiffOutputs::thumbnails
  int difference = -1;  // layer index in DiffOutputs::difference
};

struct CryptomatteJob {
  size_t result = 0;  // index in DiffResult::layers
  size_t plan = 0;    // index in the Cryptomatte plans
  LayerThreshold threshold;
  std::vector<size_t> refSlots, newSlots;
};

struct RecombinationJob {
  size_t result = 0;  // index in DiffResult::recombination
  bool onReference = true;
  LayerThreshold threshold;  // the configured one, widened for lossy storage
  std::vector<size_t> beautySlots;
  std::vector<std::vector<size_t>> termSlots;
};

const char* typeName(const LayerInfo& l) {
  return l.channels.empty() ? "" : toString(l.channels.front().type);
}

// Rows per strip: whole chunks of every part (a strip never decodes a chunk another strip
// also needs), about 4 MiB of floats for both files together so strips stay in cache.
int autoStripRows(const ExrFile& ref, const ExrFile& act, int width, size_t channels) {
  int chunk = 1;
  for (const ExrFile* f : {&ref, &act})
    for (const PartInfo& p : f->parts())
      chunk = std::max(chunk, p.tiled ? 64 : chunkRows(p.compression));
  const size_t rowBytes = std::max<size_t>(1, size_t(width) * channels * sizeof(float));
  const int fit = int(std::min<size_t>(256, (size_t(4) << 20) / rowBytes));
  return std::max(chunk, fit / chunk * chunk);
}

// The metrics of a layer over the rows of one strip that cross its region, row by row: the
// pixels outside the region (0 in both files) count for nothing.
void addRegionRows(LayerAccumulator& acc, const StripChannels& ref, const StripChannels& actual,
                   const StripGeometry& strip, const Box2i& region, float* pixelError) {
  if (pixelError) std::fill_n(pixelError, size_t(strip.width) * size_t(strip.rows), 0.f);
  const int y0 = std::max(strip.y0, region.minY), y1 = std::min(strip.y0 + strip.rows, region.maxY);
  if (region.empty() || y0 >= y1) return;
  for (int y = y0; y < y1; ++y) {
    const size_t first =
        size_t(y - strip.y0) * size_t(strip.width) + size_t(region.minX - strip.x0);
    StripChannels r = ref, a = actual;
    for (size_t c = 0; c < r.channel.size(); ++c) {
      r.channel[c] += first * r.stride[c];
      a.channel[c] += first * a.stride[c];
    }
    acc.add(r, a, StripGeometry{region.minX, y, region.width(), 1},
            pixelError ? pixelError + first : nullptr);
  }
}

DiffStatus worse(DiffStatus a, DiffStatus b) {
  auto rank = [](DiffStatus s) {
    return s == DiffStatus::Fail ? 2 : s == DiffStatus::Warn ? 1 : 0;
  };
  return rank(b) > rank(a) ? b : a;
}

}  // namespace

DiffOutputs runDiff(const DiffOptions& options, const DiffThresholds& thresholds) {
  DiffOutputs out;
  DiffResult& result = out.result;
  result.thresholdsSource = options.thresholdsSource;
  result.allowAddedLayers = thresholds.allowAddedLayers;
  result.reference.path = options.referencePath;
  result.actual.path = options.newPath;

  std::unique_ptr<ExrFile> ref, act;
  try {
    ref = ExrFile::open(options.referencePath);
    act = ExrFile::open(options.newPath);
  } catch (const RuntimeError& e) {
    result.readable = false;
    result.error = e.what();
    return out;
  }
  result.reference = summarize(*ref);
  result.actual = summarize(*act);
  if (ref->parts().empty() || act->parts().empty()) {
    result.readable = false;
    result.error = fmt::format("{} has no parts", ref->parts().empty() ? ref->path() : act->path());
    return out;
  }
  const Frame window = frameOf(*ref);

  // Layout: windows, then layers by name.
  LayoutReport& layout = result.layout;
  if (!(window == frameOf(*act))) {
    layout.sizeMatch = false;
    layout.sizeMessage =
        fmt::format("reference has a {}, new a {}", windowText(window), windowText(frameOf(*act)));
  } else if (std::string p = partWindowProblem(*ref); !p.empty()) {
    layout.sizeMatch = false;
    layout.sizeMessage = p;
  } else if (std::string q = partWindowProblem(*act); !q.empty()) {
    layout.sizeMatch = false;
    layout.sizeMessage = q;
  }
  LayerMatching matching = matchLayers(ref->layers(), act->layers());
  layout.missingLayers = matching.missing;
  layout.addedLayers = matching.added;
  layout.channelMismatches = matching.channelMismatches;

  result.metadata =
      diffMetadata(ref->parts()[0].metadata, act->parts()[0].metadata, thresholds.metadata);
  addLayoutMetadata(*ref, *act, thresholds.metadata, result.metadata);
  for (const MetadataDifference& d : result.metadata)
    if (d.failing) result.status = DiffStatus::Fail;
  if (!layout.sizeMatch) return out;

  const int width = window.dataWindow.width(), height = window.dataWindow.height();
  if (options.thumbnails)
    out.thumbnailGeometry = thumbnailGeometry(width, height, options.thumbnailSize);
  if (options.differenceImage) {
    RenderImage& d = out.difference.emplace();
    // The writer's display window starts at (0, 0), as the difference image always did.
    d.displayWindow =
        Box2i::fromOriginSize(0, 0, window.displayWindow.width(), window.displayWindow.height());
    d.dataWindow = window.dataWindow;
    d.metadata.strings["software"] = "passforge " PASSFORGE_VERSION " diff";
    d.metadata.strings["passforge/diff/reference"] = ref->path();
    d.metadata.strings["passforge/diff/new"] = act->path();
  }

  // What to read and compare.
  ReadList refList, newList;
  std::vector<LayerJob> jobs;
  // Cryptomatte rank layers are compared by name below, not value by value.
  const std::vector<CryptomattePlan> cryptomattes = planCryptomatteComparisons(*ref, *act);
  auto comparedByName = [&](const std::string& layerName) {
    return std::any_of(cryptomattes.begin(), cryptomattes.end(), [&](const CryptomattePlan& c) {
      return std::find(c.layers.begin(), c.layers.end(), layerName) != c.layers.end();
    });
  };
  for (const LayerPair& pair : matching.pairs) {
    if (comparedByName(pair.reference->name)) continue;
    LayerResult layer;
    layer.name = pair.name;
    layer.passClass = pair.reference->passClass;
    layer.refType = typeName(*pair.reference);
    layer.newType = typeName(*pair.actual);
    layer.threshold = thresholds.forLayer(pair.configName, layer.passClass);
    if (pair.reference->dataWindow != pair.actual->dataWindow)
      layer.notes.push_back(fmt::format(
          "data window {} in the reference, {} in the new file: compared over both, 0 outside "
          "each",
          boxText(pair.reference->dataWindow), boxText(pair.actual->dataWindow)));
    if (layer.refType != layer.newType)
      layer.notes.push_back(fmt::format("stored as {} in the reference, {} in the new file",
                                        layer.refType, layer.newType));
    if (pair.actual->passClass != pair.reference->passClass)
      layer.notes.push_back(fmt::format("class {} in the reference, {} in the new file",
                                        toString(pair.reference->passClass),
                                        toString(pair.actual->passClass)));
    const size_t index = result.layers.size();
    if (layer.threshold.skip) {
      layer.status = DiffStatus::Skipped;
      result.layers.push_back(std::move(layer));
      continue;
    }
    LayerJob job;
    job.result = index;
    job.threshold = layer.threshold;
    job.region =
        intersect(unite(pair.reference->dataWindow, pair.actual->dataWindow), window.dataWindow);
    job.wholeFrame = job.region == window.dataWindow;
    for (auto [rc, ac] : pair.channels) {
      job.channelNames.push_back(rc->shortName);
      job.refSlots.push_back(refList.add(rc));
      job.newSlots.push_back(newList.add(ac));
    }
    if (options.thumbnails) {
      job.thumbnail = int(out.thumbnails.size());
      out.thumbnails.push_back(
          makeLayerThumbnail(pair.name, layer.passClass, job.channelNames, out.thumbnailGeometry));
    }
    if (out.difference) {
      job.difference = int(out.difference->layers.size());
      ImageLayer d;
      d.name = pair.name;
      d.channels = job.channelNames;
      d.type = PixelType::Float;
      d.passClass = layer.passClass;
      d.pixels.assign(size_t(width) * size_t(height) * job.channelNames.size(), 0.f);
      out.difference->layers.push_back(std::move(d));
    }
    jobs.push_back(std::move(job));
    result.layers.push_back(std::move(layer));
  }
  std::vector<CryptomatteJob> cryptomatteJobs;
  for (size_t k = 0; k < cryptomattes.size(); ++k) {
    const CryptomattePlan& plan = cryptomattes[k];
    LayerResult layer;
    layer.name = plan.name;
    layer.passClass = PassClass::Data;
    layer.refType = layer.newType = "float";
    layer.threshold = thresholds.forLayer(plan.name, PassClass::Data);
    if (layer.threshold.mode == CompareMode::Angular) layer.threshold.mode = CompareMode::Tolerance;
    layer.notes.push_back(fmt::format(
        "Cryptomatte: coverage per name ({} ranks in the reference, {} in the new file)",
        plan.referenceChannels.size() / 2, plan.actualChannels.size() / 2));
    for (const CryptomatteType* t : {&plan.reference, &plan.actual})
      if (!t->manifestError.empty())
        layer.notes.push_back(
            fmt::format("{} manifest of {}: {}; ids without a name are "
                        "compared as [hex]",
                        t == &plan.reference ? "reference" : "new", t->name, t->manifestError));
    const size_t index = result.layers.size();
    if (layer.threshold.skip) {
      layer.status = DiffStatus::Skipped;
      result.layers.push_back(std::move(layer));
      continue;
    }
    CryptomatteJob job;
    job.result = index;
    job.plan = k;
    job.threshold = layer.threshold;
    for (const ChannelInfo* c : plan.referenceChannels) job.refSlots.push_back(refList.add(c));
    for (const ChannelInfo* c : plan.actualChannels) job.newSlots.push_back(newList.add(c));
    cryptomatteJobs.push_back(std::move(job));
    result.layers.push_back(std::move(layer));
  }
  // Both lists hold the same channels in the same order so far: whole strips can be
  // scanned slot by slot unless the recombination check adds channels below.
  const bool slotsCorrespond = refList.channels.size() == newList.channels.size();

  std::vector<RecombinationJob> recombinationJobs;
  if (thresholds.recombination.enabled) {
    for (bool onReference : {true, false}) {
      const ExrFile& file = onReference ? *ref : *act;
      ReadList& list = onReference ? refList : newList;
      RecombinationResult r;
      r.file = onReference ? "reference" : "new";
      RecombinationPlan plan = planRecombination(file);
      r.note = plan.note;
      r.residual.name = "recombination";
      r.residual.passClass = PassClass::Beauty;
      r.residual.threshold = recombinationThreshold(thresholds.recombination.fail,
                                                    thresholds.recombination.warn, plan);
      if (plan.possible && !plan.lossyCompression.empty())
        r.residual.notes.push_back(fmt::format(
            "stored with lossy {} compression: checked against a relative error of {:g} (and "
            "{:g} absolute), what it may leave",
            plan.lossyCompression, r.residual.threshold.fail.relative,
            r.residual.threshold.fail.abs));
      r.residual.referenceLabel = "beauty";
      r.residual.actualLabel = "sum";
      if (plan.possible) {
        r.checked = true;
        r.lightingLayers = plan.terms;
        RecombinationJob job;
        job.result = result.recombination.size();
        job.onReference = onReference;
        job.threshold = r.residual.threshold;
        for (const ChannelInfo* c : plan.beauty) job.beautySlots.push_back(list.add(c));
        for (const auto& term : plan.termChannels) {
          job.termSlots.emplace_back();
          for (const ChannelInfo* c : term) job.termSlots.back().push_back(list.add(c));
        }
        recombinationJobs.push_back(std::move(job));
      }
      result.recombination.push_back(std::move(r));
    }
  }
  const bool wholeStripShortcut =
      slotsCorrespond && refList.channels.size() == newList.channels.size();

  // Strips: each box of a thumbnail must lie in one strip.
  int stripRows =
      options.stripRows > 0
          ? options.stripRows
          : autoStripRows(*ref, *act, width, refList.channels.size() + newList.channels.size());
  if (options.thumbnails) {
    const int f = out.thumbnailGeometry.factor;
    stripRows = std::lcm(stripRows, f);  // whole chunks and whole thumbnail boxes
  }
  const int stripCount = height > 0 ? (height + stripRows - 1) / stripRows : 0;
  std::vector<std::vector<LayerAccumulator>> layerStrips(static_cast<size_t>(stripCount));
  std::vector<std::vector<LayerAccumulator>> residualStrips(static_cast<size_t>(stripCount));
  std::vector<std::vector<CryptomatteAccumulator>> cryptomatteStrips(
      static_cast<size_t>(stripCount));
  const bool anythingToRead = !refList.channels.empty() || !newList.channels.empty();

  // Per-thread buffers, reused from strip to strip.
  struct Scratch {
    std::vector<float> ref, actual, sum, pixelError;
    std::vector<IdenticalStats> stats;
    std::vector<uint8_t> same;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;

  const StripPairReader reader(*ref, *act, refList.channels, newList.channels, window.dataWindow,
                               options.compareStoredChunks);

  ProgressReporter progress("diff", size_t(std::max(height, 0)), options.progress, "rows");
  progress.setCallback(options.onProgress);
  auto processStrip = [&](int s) {
    const int y0 = s * stripRows, y1 = std::min(height, y0 + stripRows);
    struct Advance {  // however the strip ends
      ProgressReporter& p;
      size_t rows;
      ~Advance() { p.advance(rows); }
    } advance{progress, size_t(y1 - y0)};
    const int rows = y1 - y0;
    const size_t pixelCount = size_t(width) * size_t(rows);
    Scratch& local = scratch.local();
    std::vector<float>& refBuffer = local.ref;
    std::vector<float>& newBuffer = local.actual;
    reader.read(y0, y1, refBuffer, newBuffer);
    // One pass finds the channels that are bit-identical in this strip (the usual case
    // in a regression run): their layers skip the metrics.
    const bool scanned = wholeStripShortcut && refBuffer.size() == newBuffer.size();
    if (scanned)
      scanStrip(refBuffer.data(), newBuffer.data(), pixelCount, refList.channels.size(),
                local.stats, local.same);
    const bool identical =
        scanned && std::all_of(local.same.begin(), local.same.end(), [](uint8_t v) { return v; });
    const StripGeometry g{window.dataWindow.minX, window.dataWindow.minY + y0, width, rows};
    local.pixelError.resize(options.thumbnails ? pixelCount : 0);
    float* errorOut = options.thumbnails ? local.pixelError.data() : nullptr;

    std::vector<LayerAccumulator>& accumulators = layerStrips[size_t(s)];
    for (const LayerJob& job : jobs) {
      LayerAccumulator acc(job.threshold, job.channelNames.size());
      const StripChannels r = view(refBuffer, refList.channels.size(), job.refSlots);
      const StripChannels a = view(newBuffer, newList.channels.size(), job.newSlots);
      const bool layerIdentical =
          scanned && std::all_of(job.refSlots.begin(), job.refSlots.end(),
                                 [&](size_t slot) { return local.same[slot] != 0; });
      if (!job.wholeFrame) {
        addRegionRows(acc, r, a, g, job.region, errorOut);
      } else if (layerIdentical) {
        std::vector<const IdenticalStats*> stats;
        for (size_t slot : job.refSlots) stats.push_back(&local.stats[slot]);
        acc.addIdentical(stats, g, errorOut);
      } else {
        acc.add(r, a, g, errorOut);
      }
      if (job.thumbnail >= 0)
        accumulateThumbnail(out.thumbnails[size_t(job.thumbnail)], out.thumbnailGeometry, r, a,
                            errorOut, y0, rows, width);
      if (job.difference >= 0) {
        ImageLayer& d = out.difference->layers[size_t(job.difference)];
        const size_t nc = job.channelNames.size();
        float* dst = d.pixels.data() + size_t(y0) * size_t(width) * nc;
        for (size_t i = 0; i < pixelCount; ++i)
          for (size_t c = 0; c < nc; ++c)
            dst[i * nc + c] = a.channel[c][i * a.stride[c]] - r.channel[c][i * r.stride[c]];
      }
      accumulators.push_back(std::move(acc));
    }

    for (size_t j = 0; j < cryptomatteJobs.size(); ++j) {
      const CryptomatteJob& job = cryptomatteJobs[j];
      CryptomatteAccumulator acc(cryptomattes[job.plan], job.threshold);
      acc.add(view(refBuffer, refList.channels.size(), job.refSlots),
              view(newBuffer, newList.channels.size(), job.newSlots), g);
      cryptomatteStrips[size_t(s)].push_back(std::move(acc));
    }

    std::vector<float>& sum = local.sum;
    sum.resize(pixelCount * 3);
    std::vector<LayerAccumulator>& residuals = residualStrips[size_t(s)];
    for (const RecombinationJob& job : recombinationJobs) {
      // In identical strips the new file's residual is the reference's when both read
      // the same channels (under the same threshold).
      if (identical && !job.onReference && !residuals.empty() &&
          recombinationJobs.front().beautySlots == job.beautySlots &&
          recombinationJobs.front().termSlots == job.termSlots &&
          recombinationJobs.front().threshold == job.threshold) {
        residuals.push_back(residuals.front());
        continue;
      }
      const std::vector<float>& buffer = job.onReference ? refBuffer : newBuffer;
      const size_t slotCount = job.onReference ? refList.channels.size() : newList.channels.size();
      std::vector<StripChannels> terms;
      for (const auto& slots : job.termSlots) terms.push_back(view(buffer, slotCount, slots));
      sumTerms(terms, pixelCount, sum.data());
      StripChannels summed;
      for (int c = 0; c < 3; ++c) {
        summed.channel.push_back(sum.data() + c);
        summed.stride.push_back(3);
      }
      LayerAccumulator acc(job.threshold, 3);
      acc.add(view(buffer, slotCount, job.beautySlots), summed, g, nullptr);
      residuals.push_back(std::move(acc));
    }
  };

  try {
    if (anythingToRead) tbb::parallel_for(0, stripCount, processStrip);
    progress.finish();
  } catch (const RuntimeError& e) {
    result.readable = false;
    result.error = e.what();
    return out;
  }

  // Merge strips in order, so the figures do not depend on thread scheduling.
  for (size_t j = 0; j < jobs.size(); ++j) {
    const LayerJob& job = jobs[j];
    LayerAccumulator total(job.threshold, job.channelNames.size());
    for (const auto& strip : layerStrips) total.merge(strip[j]);
    LayerResult& layer = result.layers[job.result];
    total.finish(job.channelNames, layer);
    if (total.angularFallback())
      layer.notes.push_back(
          fmt::format("angular mode needs 3 channels, not {}; compared in "
                      "tolerance mode",
                      job.channelNames.size()));
    evaluateLayer(layer);
  }
  for (size_t j = 0; j < cryptomatteJobs.size(); ++j) {
    const CryptomatteJob& job = cryptomatteJobs[j];
    CryptomatteAccumulator total(cryptomattes[job.plan], job.threshold);
    for (const auto& strip : cryptomatteStrips) total.merge(strip[j]);
    LayerResult& layer = result.layers[job.result];
    total.finish(layer);
    evaluateLayer(layer);
  }
  for (size_t j = 0; j < recombinationJobs.size(); ++j) {
    const RecombinationJob& job = recombinationJobs[j];
    LayerAccumulator total(job.threshold, 3);
    for (const auto& strip : residualStrips) total.merge(strip[j]);
    LayerResult& residual = result.recombination[job.result].residual;
    total.finish({"R", "G", "B"}, residual);
    evaluateLayer(residual);
  }

  for (const LayerResult& l : result.layers) result.status = worse(result.status, l.status);
  for (const RecombinationResult& r : result.recombination)
    if (r.checked) result.status = worse(result.status, r.residual.status);
  out.storedChunks = reader.counts();
  if (out.storedChunks.compared > 0)
    result.storedChunkNote =
        fmt::format("{} of {} part strips stored byte-identically in both files: decoded once",
                    out.storedChunks.identical, out.storedChunks.compared);
  for (const ExrFile* file : {ref.get(), act.get()})
    for (std::string& note : describeReadFallbacks(*file))
      result.fastPathNotes.push_back(std::move(note));
  return out;
}

}  // namespace pf
