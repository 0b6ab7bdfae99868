// Lists header attribute differences and fails those the thresholds name.
#include "diff/metadata_diff.h"

#include <fmt/core.h>
#include <fnmatch.h>

#include <map>

namespace pf {

namespace {

// Every attribute as printed text, so differently typed values also compare.
std::map<std::string, std::string> printed(const ImageMetadata& m) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : m.strings) out[k] = v;
  for (const auto& [k, v] : m.ints) out[k] = std::to_string(v);
  for (const auto& [k, v] : m.floats) out[k] = fmt::format("{:.9g}", v);
  for (const auto& [k, v] : m.rationals) out[k] = fmt::format("{}/{}", v[0], v[1]);
  for (const auto& [k, v] : m.matrices) {
    std::string s;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) s += fmt::format("{}{:.9g}", s.empty() ? "" : " ", v[r][c]);
    out[k] = s;
  }
  return out;
}

bool matchesAny(const std::vector<std::string>& patterns, const std::string& key) {
  for (const std::string& p : patterns)
    if (p == key || fnmatch(p.c_str(), key.c_str(), 0) == 0) return true;
  return false;
}

}  // namespace

std::vector<MetadataDifference> diffMetadata(const ImageMetadata& reference,
                                             const ImageMetadata& actual,
                                             const MetadataRules& rules) {
  const auto a = printed(reference), b = printed(actual);
  std::map<std::string, MetadataDifference> diffs;
  auto note = [&](const std::string& key) -> MetadataDifference& {
    MetadataDifference& d = diffs[key];
    d.key = key;
    d.failing = matchesAny(rules.failOn, key);
    return d;
  };
  for (const auto& [k, v] : a) {
    if (matchesAny(rules.ignore, k)) continue;
    auto it = b.find(k);
    if (it != b.end() && it->second == v) continue;
    MetadataDifference& d = note(k);
    d.reference = v;
    if (it != b.end()) d.actual = it->second;
  }
  for (const auto& [k, v] : b) {
    if (a.count(k) || matchesAny(rules.ignore, k)) continue;
    note(k).actual = v;
  }
  std::vector<MetadataDifference> out;
  for (auto& [k, d] : diffs) out.push_back(std::move(d));
  return out;
}

}  // namespace pf
