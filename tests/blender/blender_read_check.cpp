// Compares every pass of passforge EXRs as Blender's compositor read them (read_passes.py)
// with passforge's own reader: each pass must reach Blender as a socket of the right type,
// and each channel's min, max and mean there must be the file's.
// Usage: blender_read_check MANIFEST.json. Prints a line per pass; exits 1 when one fails.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/exr_reader.h"

namespace {

using nlohmann::json;

// Blender copies the floats: min and max must be equal, the mean (a double sum of the
// same floats in the same order) equal up to this relative tolerance.
constexpr double kMeanTolerance = 1e-6;

int failures = 0;

void check(bool ok, const std::string& what) {
  fmt::print("{} {}\n", ok ? "PASS" : "FAIL", what);
  if (!ok) ++failures;
}

struct Stats {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double mean = 0;
};

std::string shown(const Stats& s) {
  return fmt::format("{:.6g}/{:.6g}/{:.6g}", s.min, s.max, s.mean);
}

// Per channel over the whole data window.
std::vector<Stats> channelStats(const pf::ExrFile& file,
                                const std::vector<const pf::ChannelInfo*>& channels) {
  const pf::Box2i window = file.parts().at(size_t(channels.front()->part)).dataWindow;
  std::vector<float> pixels;
  file.readChannels(channels, 0, window.height(), pixels);
  std::vector<Stats> stats(channels.size());
  std::vector<double> sums(channels.size(), 0.0);
  const size_t n = channels.size(), count = pixels.size() / n;
  for (size_t p = 0; p < count; ++p)
    for (size_t c = 0; c < n; ++c) {
      const double v = pixels[p * n + c];
      stats[c].min = std::min(stats[c].min, v);
      stats[c].max = std::max(stats[c].max, v);
      sums[c] += v;
    }
  for (size_t c = 0; c < n; ++c) stats[c].mean = count ? sums[c] / double(count) : 0.0;
  return stats;
}

bool sameStats(const Stats& a, const Stats& b) {
  return a.min == b.min && a.max == b.max &&
         std::abs(a.mean - b.mean) <= kMeanTolerance * std::max(1.0, std::abs(a.mean));
}

// Where Blender puts a channel of a 3- or 4-channel pass: it sorts by the channel letter
// (openexr_api.cpp: RGBA if a channel is B, else XYZW if one is Y, else UVA); -1: no place.
int blenderIndex(const pf::LayerInfo& layer, const std::string& channel) {
  auto has = [&](const char* name) {
    return std::any_of(layer.channels.begin(), layer.channels.end(),
                       [&](const pf::ChannelInfo& c) { return c.shortName == name; });
  };
  const std::string order = has("B") ? "RGBA" : has("Y") ? "XYZW" : "UVA";
  const size_t at = channel.size() == 1 ? order.find(channel[0]) : std::string::npos;
  return at == std::string::npos ? -1 : int(at);
}

const pf::ChannelInfo* channelOf(const pf::LayerInfo* layer, const std::string& name) {
  if (!layer) return nullptr;
  for (const pf::ChannelInfo& c : layer->channels)
    if (c.shortName == name) return &c;
  return nullptr;
}

void checkFile(const json& entry) {
  const std::string source = entry.at("source").get<std::string>();
  const std::string output = entry.at("output").get<std::string>();
  check(entry.at("imageType") == "MULTILAYER", source + ": Blender loads it as a MultiLayer image");
  auto ours = pf::ExrFile::open(source);
  auto blender = pf::ExrFile::open(output);
  const pf::Box2i window = ours->parts().front().dataWindow;
  const pf::Box2i read = blender->parts().front().dataWindow;
  check(read.width() == window.width() && read.height() == window.height(),
        fmt::format("{}: Blender's image is {}x{} (file {}x{})", source, read.width(),
                    read.height(), window.width(), window.height()));
  std::map<std::string, json> sockets;
  for (const json& s : entry.at("sockets")) sockets[s.at("socket").get<std::string>()] = s;

  for (const pf::LayerInfo& layer : ours->layers()) {
    const bool beauty = layer.passClass == pf::PassClass::Beauty;
    const std::string name = beauty ? "Combined" : layer.name;
    const std::string what = fmt::format("{}: pass {}", source, layer.name);
    auto socket = sockets.find(name);
    if (socket == sockets.end()) {
      check(false, what + " is missing in Blender (dropped)");
      continue;
    }
    const bool value = layer.channels.size() == 1;
    const std::string type = socket->second.at("type").get<std::string>();
    if (type != (value ? "VALUE" : "RGBA")) {
      check(false, fmt::format("{} arrives as a {} socket, expected {}", what, type,
                               value ? "VALUE" : "RGBA"));
      continue;
    }
    const pf::LayerInfo* read = blender->findLayer(socket->second.at("layer").get<std::string>());
    std::vector<const pf::ChannelInfo*> mine, theirs;
    std::string problem;
    for (const pf::ChannelInfo& c : layer.channels) {
      std::string readName = "V";
      if (!value) {
        const int index = layer.channels.size() <= 4 ? blenderIndex(layer, c.shortName) : -1;
        readName = index < 0 ? "" : std::string(1, "RGBA"[index]);
      }
      const pf::ChannelInfo* r = readName.empty() ? nullptr : channelOf(read, readName);
      if (!r) {
        problem += " " + c.shortName + " has no place";
        continue;
      }
      mine.push_back(&c);
      theirs.push_back(r);
    }
    if (!problem.empty() || mine.empty()) {
      check(false, what + ":" + problem);
      continue;
    }
    const std::vector<Stats> a = channelStats(*ours, mine), b = channelStats(*blender, theirs);
    bool same = true;
    std::string detail;
    for (size_t c = 0; c < a.size(); ++c) {
      same = same && sameStats(a[c], b[c]);
      detail += fmt::format(" {}={}", mine[c]->shortName, shown(a[c]));
      if (!sameStats(a[c], b[c])) {
        const bool black = b[c].min == 0 && b[c].max == 0 && a[c].max != 0;
        detail += fmt::format(" (Blender {}{})", shown(b[c]), black ? ", black" : "");
      }
    }
    check(same, fmt::format("{} ({} socket) min/max/mean{}", what, type, detail));
    // Blender gives the beauty's alpha its own socket too.
    if (beauty && sockets.count("Alpha")) {
      const pf::ChannelInfo* alpha = channelOf(&layer, "A");
      const pf::LayerInfo* alphaRead =
          blender->findLayer(sockets["Alpha"].at("layer").get<std::string>());
      const pf::ChannelInfo* alphaValue = channelOf(alphaRead, "V");
      if (alpha && alphaValue) {
        const Stats x = channelStats(*ours, {alpha})[0],
                    y = channelStats(*blender, {alphaValue})[0];
        check(sameStats(x, y),
              fmt::format("{}: Alpha socket {} (file {})", source, shown(y), shown(x)));
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: blender_read_check MANIFEST.json\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw pf::InputError(fmt::format("cannot open '{}'", argv[1]));
    const json manifest = json::parse(in);
    check(!manifest.empty(), "the manifest lists files");
    for (const json& entry : manifest) checkFile(entry);
  } catch (const std::exception& e) {
    fmt::print("FAIL {}\n", e.what());
    return 1;
  }
  fmt::print("{} failed\n", failures);
  return failures ? 1 : 0;
}
