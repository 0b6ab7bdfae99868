// Reads the diff thresholds: per pass class, overridable per layer.
#include "diff/thresholds.h"
#include "core/enum_names.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <fnmatch.h>

#include <algorithm>
#include <optional>

#include "core/error.h"
#include "core/input_file.h"
#include "core/json_object_reader.h"
#include "core/json_source.h"

namespace pf {

namespace {

constexpr EnumName<CompareMode> kModeNames[] = {{CompareMode::Exact, "exact"},
                                                {CompareMode::Tolerance, "tolerance"},
                                                {CompareMode::Angular, "angular"}};

}  // namespace

const char* toString(CompareMode m) {
  return nameOf(kModeNames, m, "tolerance");
}

namespace {

bool isGlob(const std::string& s) {
  return s.find_first_of("*?[") != std::string::npos;
}

void applyTolerance(Tolerance& t, const ToleranceOverride& o) {
  if (o.abs) t.abs = *o.abs;
  if (o.relative) t.relative = *o.relative;
  if (o.percent) t.percent = *o.percent;
  if (o.hard) t.hard = *o.hard;
}

void applyOverride(LayerThreshold& t, const LayerOverride& o) {
  if (o.mode) t.mode = *o.mode;
  applyTolerance(t.fail, o.fail);
  applyTolerance(t.warn, o.warn);
  if (o.skip) t.skip = *o.skip;
}

Tolerance tol(double abs, double relative = 0, double percent = 0, double hard = kUnlimited) {
  return Tolerance{abs, relative, percent, hard};
}

// ---- parsing ---------------------------------------------------------------------------

class ConfigParser {
 public:
  explicit ConfigParser(const JsonSource& source) : source_(source) {}

  // The config calls the root "/" in messages.
  [[noreturn]] void error(const std::string& path, const std::string& message) const {
    SourceLocation where = source_.locate(path);
    if (where.jsonPath.empty()) where.jsonPath = "/";
    throw InputError(where, message);
  }
  [[noreturn]] void error(const JsonNode& j, const std::string& message) const {
    error(j.path(), message);
  }

  void expectObject(const JsonNode& j) const {
    if (!j.json().is_object())
      error(j, fmt::format("expected an object, got {}", j.json().type_name()));
  }

  // A config object's reader: "$comment" and other keys starting with '$' are comments.
  JsonObjectReader reader(const JsonNode& j, const std::string& what) const {
    expectObject(j);
    JsonObjectReader r(j, what);
    r.allowCommentKeys();
    return r;
  }

  double nonNegative(const JsonNode& j, bool nullIsUnlimited) const {
    if (nullIsUnlimited && j.json().is_null()) return kUnlimited;
    if (!j.json().is_number())
      error(j, fmt::format("expected a number{}, got {}", nullIsUnlimited ? " or null" : "",
                           j.json().type_name()));
    double v = j.json().get<double>();
    if (!(v >= 0)) error(j, fmt::format("expected a number >= 0, got {}", v));
    return v;
  }

  bool boolean(const JsonNode& j) const {
    if (!j.json().is_boolean())
      error(j, fmt::format("expected true or false, got {}", j.json().type_name()));
    return j.json().get<bool>();
  }

  std::vector<std::string> stringList(const JsonNode& j) const {
    if (!j.json().is_array())
      error(j, fmt::format("expected an array of strings, got {}", j.json().type_name()));
    std::vector<std::string> out;
    for (size_t i = 0; i < j.size(); ++i) {
      if (!j[i].json().is_string())
        error(j[i], fmt::format("expected a string, got {}", j[i].json().type_name()));
      out.push_back(j[i].json().get<std::string>());
    }
    return out;
  }

  // The tolerance keys shared by class, layer and recombination entries.
  void parseTolerances(JsonObjectReader& j, ToleranceOverride& fail,
                       ToleranceOverride& warn) const {
    struct Key {
      const char* name;
      ToleranceOverride* target;
      std::optional<double> ToleranceOverride::*field;
      bool nullIsUnlimited;
    };
    const Key keys[] = {
        {"fail", &fail, &ToleranceOverride::abs, false},
        {"failRelative", &fail, &ToleranceOverride::relative, false},
        {"failPercent", &fail, &ToleranceOverride::percent, false},
        {"hardFail", &fail, &ToleranceOverride::hard, true},
        {"warn", &warn, &ToleranceOverride::abs, false},
        {"warnRelative", &warn, &ToleranceOverride::relative, false},
        {"warnPercent", &warn, &ToleranceOverride::percent, false},
        {"hardWarn", &warn, &ToleranceOverride::hard, true},
    };
    for (const Key& k : keys) {
      const std::optional<JsonNode> value = j.find(k.name);
      if (!value) continue;
      double v = nonNegative(*value, k.nullIsUnlimited);
      if (std::string(k.name).find("Percent") != std::string::npos && v > 100)
        error(*value, fmt::format("a percentage must be at most 100, got {}", v));
      (k.target->*k.field) = v;
    }
  }

  LayerOverride parseEntry(const JsonNode& j, const std::string& what) const {
    JsonObjectReader r = reader(j, what);
    LayerOverride o;
    if (const std::optional<JsonNode> mode = r.find("mode")) {
      if (!mode->json().is_string())
        error(*mode, fmt::format("expected a string, got {}", mode->json().type_name()));
      const std::string m = mode->json().get<std::string>();
      const std::optional<CompareMode> named = valueNamed(kModeNames, m);
      if (!named)
        error(*mode, fmt::format("unknown mode '{}' (expected one of {})", m,
                                 fmt::join(allNames(kModeNames), ", ")));
      o.mode = *named;
    }
    parseTolerances(r, o.fail, o.warn);
    if (const std::optional<JsonNode> skip = r.find("skip")) o.skip = boolean(*skip);
    r.reportUnread();
    return o;
  }

  void apply(const JsonNode& node, DiffThresholds& t) const {
    JsonObjectReader root = reader(node, "the thresholds");
    const std::optional<JsonNode> classes = root.find("classes");
    const std::optional<JsonNode> layers = root.find("layers");
    const std::optional<JsonNode> layout = root.find("layout");
    const std::optional<JsonNode> metadata = root.find("metadata");
    const std::optional<JsonNode> recombination = root.find("recombination");
    root.reportUnread();

    if (classes) {
      expectObject(*classes);
      for (const std::string& name : classes->keys()) {  // in the file's order
        if (!name.empty() && name[0] == '$') continue;
        PassClass c;
        try {
          c = passClassFromString(name);
        } catch (const InputError& e) {
          error((*classes)[name], e.what());
        }
        applyOverride(t.classes[c], parseEntry((*classes)[name], "classes." + name));
      }
    }

    if (layers) {
      expectObject(*layers);
      for (const std::string& name : layers->keys()) {  // in the file's order: the last glob wins
        if (!name.empty() && name[0] == '$') continue;
        LayerOverride o = parseEntry((*layers)[name], "layers." + name);
        auto existing = std::find_if(t.layers.begin(), t.layers.end(),
                                     [&](const auto& e) { return e.first == name; });
        if (existing == t.layers.end()) {
          t.layers.emplace_back(name, o);
        } else {
          // Merge into the built-in entry of the same name, keeping its other fields.
          LayerOverride& m = existing->second;
          if (o.mode) m.mode = o.mode;
          if (o.skip) m.skip = o.skip;
          for (auto [dst, src] : {std::pair{&m.fail, &o.fail}, std::pair{&m.warn, &o.warn}}) {
            if (src->abs) dst->abs = src->abs;
            if (src->relative) dst->relative = src->relative;
            if (src->percent) dst->percent = src->percent;
            if (src->hard) dst->hard = src->hard;
          }
        }
      }
    }

    if (layout) {
      JsonObjectReader r = reader(*layout, "layout");
      if (const std::optional<JsonNode> allow = r.find("allowAddedLayers"))
        t.allowAddedLayers = boolean(*allow);
      r.reportUnread();
    }

    if (metadata) {
      JsonObjectReader r = reader(*metadata, "metadata");
      if (const std::optional<JsonNode> ignore = r.find("ignore"))
        t.metadata.ignore = stringList(*ignore);
      if (const std::optional<JsonNode> failOn = r.find("failOn"))
        t.metadata.failOn = stringList(*failOn);
      r.reportUnread();
    }

    if (recombination) {
      JsonObjectReader r = reader(*recombination, "recombination");
      if (const std::optional<JsonNode> enabled = r.find("enabled"))
        t.recombination.enabled = boolean(*enabled);
      ToleranceOverride fail, warn;
      parseTolerances(r, fail, warn);
      r.reportUnread();
      applyTolerance(t.recombination.fail, fail);
      applyTolerance(t.recombination.warn, warn);
    }
  }

 private:
  const JsonSource& source_;
};

}  // namespace

LayerThreshold DiffThresholds::forLayer(const std::string& name, PassClass passClass) const {
  LayerThreshold t;
  if (auto it = classes.find(passClass); it != classes.end()) t = it->second;
  const LayerOverride* exact = nullptr;
  const LayerOverride* glob = nullptr;
  for (const auto& [pattern, o] : layers) {
    if (pattern == name)
      exact = &o;
    else if (isGlob(pattern) && fnmatch(pattern.c_str(), name.c_str(), 0) == 0)
      glob = &o;
  }
  if (exact)
    applyOverride(t, *exact);
  else if (glob)
    applyOverride(t, *glob);
  if (t.mode == CompareMode::Exact) t.fail = t.warn = Tolerance{};
  return t;
}

DiffThresholds defaultDiffThresholds() {
  DiffThresholds t;
  // Lighting is noisy: allow small absolute+relative differences on 0.1% of the pixels.
  LayerThreshold lighting{CompareMode::Tolerance, tol(0.01, 0.02, 0.1), tol(1e-6), false};
  t.classes[PassClass::Lighting] = lighting;
  t.classes[PassClass::LightGroup] = lighting;
  t.classes[PassClass::Beauty] = lighting;
  t.classes[PassClass::Utility] = {CompareMode::Tolerance, tol(0.02, 0, 0.5), tol(1e-6), false};
  // Data passes are deterministic: any difference above float noise fails.
  t.classes[PassClass::Data] = {CompareMode::Tolerance, tol(1e-6), tol(0), false};

  LayerOverride exact;
  exact.mode = CompareMode::Exact;
  LayerOverride relative;  // depth and position: relative to the value, with a floor near 0
  relative.mode = CompareMode::Tolerance;
  relative.fail = {1e-5, 1e-4, 0.0, std::nullopt};
  relative.warn = {0.0, 0.0, 0.0, std::nullopt};
  LayerOverride angular;
  angular.mode = CompareMode::Angular;
  angular.fail = {0.5, 0.0, 0.0, std::nullopt};
  angular.warn = {0.01, 0.0, 0.0, std::nullopt};
  LayerOverride uv;
  uv.mode = CompareMode::Tolerance;
  uv.fail = {1e-4, 0.0, 0.0, std::nullopt};
  uv.warn = {0.0, 0.0, 0.0, std::nullopt};
  t.layers = {{"instance_id", exact}, {"material_id", exact}, {"depth", relative},
              {"P", relative},        {"N", angular},         {"uv", uv}};

  t.recombination = {true, tol(1e-4, 1e-3), tol(0)};
  // Timestamps differ on every render and say nothing about it.
  t.metadata.ignore = {"DateTime", "passforge/renderSeconds"};
  return t;
}

DiffThresholds applyDiffConfig(const std::string& jsonText, const std::string& file,
                               DiffThresholds base) {
  const JsonSource source(jsonText, file, "invalid JSON: ");
  ConfigParser(source).apply(JsonNode(source, source.root(), ""), base);
  return base;
}

DiffThresholds loadDiffThresholds(const std::string& path) {
  DiffThresholds t = defaultDiffThresholds();
  if (path.empty()) return t;
  return applyDiffConfig(readInputFile(path, "thresholds file", Limit::TextFile), path,
                         std::move(t));
}

}  // namespace pf
