#include "diff/thresholds.h"

#include <fmt/core.h>
#include <fnmatch.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"

namespace pf {

// ordered_json keeps the config's key order: among layer globs the last one wins.
using json = nlohmann::ordered_json;

const char* toString(CompareMode m) {
  switch (m) {
    case CompareMode::Exact:
      return "exact";
    case CompareMode::Tolerance:
      return "tolerance";
    case CompareMode::Angular:
      return "angular";
  }
  return "tolerance";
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
  explicit ConfigParser(const std::string& file) : file_(file) {}

  [[noreturn]] void error(const std::string& path, const std::string& message) const {
    SourceLocation where;
    where.file = file_;
    where.jsonPath = path.empty() ? "/" : path;
    throw InputError(where, message);
  }

  void expectObject(const json& j, const std::string& path) const {
    if (!j.is_object()) error(path, fmt::format("expected an object, got {}", j.type_name()));
  }

  void checkKeys(const json& j, const std::string& path,
                 const std::vector<std::string>& allowed) const {
    for (const auto& [key, value] : j.items()) {
      if (!key.empty() && key[0] == '$') continue;  // "$comment" etc.
      bool known = false;
      for (const std::string& a : allowed) known = known || a == key;
      if (!known) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(path + "/" + key, fmt::format("unknown key '{}' (expected one of: {})", key, list));
      }
    }
  }

  double nonNegative(const json& j, const std::string& path, bool nullIsUnlimited) const {
    if (nullIsUnlimited && j.is_null()) return kUnlimited;
    if (!j.is_number())
      error(path, fmt::format("expected a number{}, got {}", nullIsUnlimited ? " or null" : "",
                              j.type_name()));
    double v = j.get<double>();
    if (!(v >= 0)) error(path, fmt::format("expected a number >= 0, got {}", v));
    return v;
  }

  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) error(path, fmt::format("expected true or false, got {}", j.type_name()));
    return j.get<bool>();
  }

  std::vector<std::string> stringList(const json& j, const std::string& path) const {
    if (!j.is_array())
      error(path, fmt::format("expected an array of strings, got {}", j.type_name()));
    std::vector<std::string> out;
    for (size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string())
        error(path + "/" + std::to_string(i),
              fmt::format("expected a string, got {}", j[i].type_name()));
      out.push_back(j[i].get<std::string>());
    }
    return out;
  }

  // The tolerance keys shared by class, layer and recombination entries.
  void parseTolerances(const json& j, const std::string& path, ToleranceOverride& fail,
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
      auto it = j.find(k.name);
      if (it == j.end()) continue;
      std::string p = path + "/" + k.name;
      double v = nonNegative(*it, p, k.nullIsUnlimited);
      if (std::string(k.name).find("Percent") != std::string::npos && v > 100)
        error(p, fmt::format("a percentage must be at most 100, got {}", v));
      (k.target->*k.field) = v;
    }
  }

  LayerOverride parseEntry(const json& j, const std::string& path) const {
    expectObject(j, path);
    checkKeys(j, path,
              {"mode", "fail", "failRelative", "failPercent", "hardFail", "warn", "warnRelative",
               "warnPercent", "hardWarn", "skip"});
    LayerOverride o;
    if (auto it = j.find("mode"); it != j.end()) {
      std::string p = path + "/mode";
      if (!it->is_string()) error(p, fmt::format("expected a string, got {}", it->type_name()));
      std::string m = it->get<std::string>();
      if (m == "exact")
        o.mode = CompareMode::Exact;
      else if (m == "tolerance")
        o.mode = CompareMode::Tolerance;
      else if (m == "angular")
        o.mode = CompareMode::Angular;
      else
        error(p, fmt::format("unknown mode '{}' (expected exact, tolerance or angular)", m));
    }
    parseTolerances(j, path, o.fail, o.warn);
    if (auto it = j.find("skip"); it != j.end()) o.skip = boolean(*it, path + "/skip");
    return o;
  }

  void apply(const json& root, DiffThresholds& t) const {
    expectObject(root, "");
    checkKeys(root, "", {"classes", "layers", "layout", "metadata", "recombination"});

    if (auto it = root.find("classes"); it != root.end()) {
      expectObject(*it, "/classes");
      for (const auto& [name, entry] : it->items()) {
        if (!name.empty() && name[0] == '$') continue;
        std::string path = "/classes/" + name;
        PassClass c;
        try {
          c = passClassFromString(name);
        } catch (const InputError& e) {
          error(path, e.what());
        }
        applyOverride(t.classes[c], parseEntry(entry, path));
      }
    }

    if (auto it = root.find("layers"); it != root.end()) {
      expectObject(*it, "/layers");
      for (const auto& [name, entry] : it->items()) {
        if (!name.empty() && name[0] == '$') continue;
        LayerOverride o = parseEntry(entry, "/layers/" + name);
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

    if (auto it = root.find("layout"); it != root.end()) {
      expectObject(*it, "/layout");
      checkKeys(*it, "/layout", {"allowAddedLayers"});
      if (auto a = it->find("allowAddedLayers"); a != it->end())
        t.allowAddedLayers = boolean(*a, "/layout/allowAddedLayers");
    }

    if (auto it = root.find("metadata"); it != root.end()) {
      expectObject(*it, "/metadata");
      checkKeys(*it, "/metadata", {"ignore", "failOn"});
      if (auto a = it->find("ignore"); a != it->end())
        t.metadata.ignore = stringList(*a, "/metadata/ignore");
      if (auto a = it->find("failOn"); a != it->end())
        t.metadata.failOn = stringList(*a, "/metadata/failOn");
    }

    if (auto it = root.find("recombination"); it != root.end()) {
      expectObject(*it, "/recombination");
      checkKeys(*it, "/recombination",
                {"enabled", "fail", "failRelative", "failPercent", "hardFail", "warn",
                 "warnRelative", "warnPercent", "hardWarn"});
      if (auto a = it->find("enabled"); a != it->end())
        t.recombination.enabled = boolean(*a, "/recombination/enabled");
      ToleranceOverride fail, warn;
      parseTolerances(*it, "/recombination", fail, warn);
      applyTolerance(t.recombination.fail, fail);
      applyTolerance(t.recombination.warn, warn);
    }
  }

 private:
  const std::string& file_;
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
  json root;
  try {
    root = json::parse(jsonText, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    SourceLocation where;
    where.file = file;
    // Turn the byte offset into line:column for the message.
    size_t end = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, jsonText.size());
    where.line = 1;
    where.column = 1;
    for (size_t i = 0; i < end; ++i) {
      if (jsonText[i] == '\n') {
        ++where.line;
        where.column = 1;
      } else {
        ++where.column;
      }
    }
    std::string what = e.what();
    if (auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
    throw InputError(where, "invalid JSON: " + what);
  }
  ConfigParser(file).apply(root, base);
  return base;
}

DiffThresholds loadDiffThresholds(const std::string& path) {
  DiffThresholds t = defaultDiffThresholds();
  if (path.empty()) return t;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open thresholds config '{}'", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return applyDiffConfig(ss.str(), path, std::move(t));
}

}  // namespace pf
