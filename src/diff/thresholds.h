// Pass/fail thresholds of `passforge diff`: per pass class, overridable per layer
// (exact name or glob), parsed from JSON into plain structs (docs/diff.md).
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/image_types.h"

namespace pf {

// How the values of a layer are compared.
enum class CompareMode {
  Exact,      // any difference fails (ids)
  Tolerance,  // idiff's rule: |a-b| > abs and |a-b| / mean(|a|,|b|) > relative
  Angular,    // 3-channel vectors: angle between them in degrees (normals)
};

const char* toString(CompareMode m);

constexpr double kUnlimited = std::numeric_limits<double>::infinity();

// One level (fail or warn). A pixel is "over" when any of its channels is over
// (Tolerance) or its angle is over (Angular). The level is reached when more than
// `percent` % of the pixels are over, or any pixel's error exceeds `hard`.
struct Tolerance {
  double abs = 0;            // "fail" / "warn"; degrees in Angular mode
  double relative = 0;       // "failRelative" / "warnRelative"; 0 = no relative criterion
  double percent = 0;        // "failPercent" / "warnPercent": allowed % of pixels over
  double hard = kUnlimited;  // "hardFail" / "hardWarn"

  bool operator==(const Tolerance&) const = default;
};

struct LayerThreshold {
  CompareMode mode = CompareMode::Tolerance;
  Tolerance fail;
  Tolerance warn;
  bool skip = false;  // not compared (reported as skipped)

  bool operator==(const LayerThreshold&) const = default;
};

// A layer entry of the config: only the fields it names replace the class's values.
struct ToleranceOverride {
  std::optional<double> abs, relative, percent, hard;
  bool operator==(const ToleranceOverride&) const = default;
};
struct LayerOverride {
  std::optional<CompareMode> mode;
  ToleranceOverride fail, warn;
  std::optional<bool> skip;
  bool operator==(const LayerOverride&) const = default;
};

struct MetadataRules {
  std::vector<std::string> ignore;  // attribute names (globs) left out of the listing
  std::vector<std::string> failOn;  // attribute names (globs) whose difference fails
  bool operator==(const MetadataRules&) const = default;
};

// beauty RGB minus the sum of the lighting passes, thresholded like a Tolerance layer.
struct RecombinationRule {
  bool enabled = true;
  Tolerance fail;
  Tolerance warn;
  bool operator==(const RecombinationRule&) const = default;
};

struct DiffThresholds {
  std::map<PassClass, LayerThreshold> classes;
  // Name or glob (fnmatch) -> override, in config order: the built-in entries first,
  // then those of --config. An exact name wins over globs; among globs the last wins.
  std::vector<std::pair<std::string, LayerOverride>> layers;
  bool allowAddedLayers = false;  // a layer only in the new file is a layout mismatch unless set
  MetadataRules metadata;
  RecombinationRule recombination;

  // The resolved threshold of one layer (`name` is "beauty" for the bare R,G,B,A layer).
  LayerThreshold forLayer(const std::string& name, PassClass passClass) const;

  bool operator==(const DiffThresholds&) const = default;
};

// The built-in defaults; config/diff-thresholds.json documents the same values.
DiffThresholds defaultDiffThresholds();

// Applies a config document over `base`. Throws InputError naming `file`, line:column and
// the JSON path of the offending value (unknown key, wrong type, negative number, ...).
DiffThresholds applyDiffConfig(const std::string& jsonText, const std::string& file,
                               DiffThresholds base);

// The defaults with the config file at `path` applied; "" = the defaults alone.
DiffThresholds loadDiffThresholds(const std::string& path);

}  // namespace pf
