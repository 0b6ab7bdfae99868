// Windows, part layout and header attributes of the two files of a diff.
#include "diff/file_layout.h"

#include <fmt/core.h>

#include <algorithm>
#include <string>

#include "diff/metadata_diff.h"
#include "io/exr_window_read.h"

namespace pf {

namespace {

std::string boxText(const Box2i& b) {
  return fmt::format("{}x{} at ({}, {})", b.width(), b.height(), b.minX, b.minY);
}

std::string windowText(const DiffFrame& f) {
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

// The part layout as metadata lines.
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

}  // namespace

DiffFrame frameOf(const ExrFile& f) {
  return {unionOfDataWindows(f), f.parts()[0].displayWindow};
}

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

void compareFrames(const ExrFile& reference, const ExrFile& actual, LayoutReport& layout) {
  const DiffFrame window = frameOf(reference);
  if (!(window == frameOf(actual))) {
    layout.sizeMatch = false;
    layout.sizeMessage = fmt::format("reference has a {}, new a {}", windowText(window),
                                     windowText(frameOf(actual)));
  } else if (std::string p = partWindowProblem(reference); !p.empty()) {
    layout.sizeMatch = false;
    layout.sizeMessage = p;
  } else if (std::string q = partWindowProblem(actual); !q.empty()) {
    layout.sizeMatch = false;
    layout.sizeMessage = q;
  }
}

std::vector<MetadataDifference> compareFileMetadata(const ExrFile& reference, const ExrFile& actual,
                                                    const MetadataRules& rules) {
  std::vector<MetadataDifference> out =
      diffMetadata(reference.parts()[0].metadata, actual.parts()[0].metadata, rules);
  addLayoutMetadata(reference, actual, rules, out);
  return out;
}

}  // namespace pf
