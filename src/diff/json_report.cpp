// Writes the JSON report of a diff (schema passforge-diff/1).
#include "diff/json_report.h"

#include <cmath>

#include "core/atomic_text.h"

namespace pf {

using json = nlohmann::ordered_json;

namespace {

json number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  return v;
}

json numbers(const std::vector<float>& v) {
  json a = json::array();
  for (float x : v) a.push_back(number(x));
  return a;
}

json pixel(int x, int y) {
  if (x < 0) return nullptr;
  return {{"x", x}, {"y", y}};
}

json tolerance(const Tolerance& t) {
  return {{"abs", number(t.abs)},
          {"relative", number(t.relative)},
          {"percent", number(t.percent)},
          {"hard", number(t.hard)}};
}

json percentOf(uint64_t count, uint64_t total) {
  return number(total ? 100.0 * double(count) / double(total) : 0.0);
}

json channelJson(const ChannelResult& c, bool perChannelCounts) {
  json j = {{"name", c.name},
            {"identical", c.identical},
            {"compared", c.compared},
            {"maxAbs", number(c.maxAbs)},
            {"maxAt", pixel(c.maxX, c.maxY)},
            {"referenceAtMax", number(c.refAtMax)},
            {"newAtMax", number(c.newAtMax)},
            {"meanAbs", number(c.meanAbs)},
            {"rmse", number(c.rmse)},
            {"psnr", number(c.psnr)},
            {"smape", number(c.smape)},
            {"nan", {{"reference", c.nanRef}, {"new", c.nanNew}}},
            {"inf", {{"reference", c.infRef}, {"new", c.infNew}}},
            {"nonFiniteMismatches", c.nonFiniteMismatches},
            {"firstMismatch", nullptr}};
  // Angular layers are judged per pixel by angle; per-channel counts would mislead.
  j["overFail"] = perChannelCounts ? json(c.overFail) : json(nullptr);
  j["overWarn"] = perChannelCounts ? json(c.overWarn) : json(nullptr);
  if (c.nonFiniteMismatches > 0)
    j["firstMismatch"] = {{"x", c.mismatchX},
                          {"y", c.mismatchY},
                          {"reference", number(c.refAtMismatch)},
                          {"new", number(c.newAtMismatch)}};
  return j;
}

json layerJson(const LayerResult& l) {
  json j = {
      {"name", l.name},
      {"class", toString(l.passClass)},
      {"status", toString(l.status)},
      {"identical", l.status == DiffStatus::Skipped ? json(nullptr) : json(l.identical)},
      {"mode", toString(l.threshold.mode)},
      {"threshold", {{"fail", tolerance(l.threshold.fail)}, {"warn", tolerance(l.threshold.warn)}}},
      {"referenceType", l.refType},
      {"newType", l.newType},
      {"pixels", l.pixels},
      {"failPixels", l.failPixels},
      {"failPercent", percentOf(l.failPixels, l.pixels)},
      {"warnPixels", l.warnPixels},
      {"warnPercent", percentOf(l.warnPixels, l.pixels)},
      {"maxAngle", l.threshold.mode == CompareMode::Angular ? number(l.maxAngle) : json(nullptr)},
      {"worst", nullptr},
      {"reasons", l.reasons},
      {"notes", l.notes},
      {"channels", json::array()}};
  if (l.worst.x >= 0)
    j["worst"] = {{"x", l.worst.x},
                  {"y", l.worst.y},
                  {"channel", l.worst.channel},
                  {"reference", numbers(l.worst.reference)},
                  {"new", numbers(l.worst.actual)},
                  {"error", number(l.worst.error)}};
  for (const ChannelResult& c : l.channels)
    j["channels"].push_back(channelJson(c, l.threshold.mode != CompareMode::Angular));
  return j;
}

json fileJson(const FileSummary& f) {
  return {
      {"path", f.path},
      {"displayWindow", {{"width", f.displayWindow.width()}, {"height", f.displayWindow.height()}}},
      {"dataWindow",
       {{"x", f.dataWindow.minX},
        {"y", f.dataWindow.minY},
        {"width", f.dataWindow.width()},
        {"height", f.dataWindow.height()}}},
      {"parts", f.parts},
      {"layers", f.layers}};
}

json optionalString(const std::optional<std::string>& s) {
  return s ? json(*s) : json(nullptr);
}

}  // namespace

std::string overallStatus(const DiffResult& r) {
  if (!r.readable) return "unreadable";
  if (r.layout.mismatch(r.allowAddedLayers)) return "layout_mismatch";
  return toString(r.status == DiffStatus::Skipped ? DiffStatus::Pass : r.status);
}

json diffReportJson(const DiffResult& r, bool warnIsError) {
  json j;
  j["schema"] = "passforge-diff/1";
  j["software"] = "passforge " PASSFORGE_VERSION;
  j["status"] = overallStatus(r);
  j["exitCode"] = diffExitCode(r, warnIsError);
  j["warnIsError"] = warnIsError;
  j["error"] = r.readable ? json(nullptr) : json(r.error);
  j["thresholds"] = r.thresholdsSource;
  j["reference"] = fileJson(r.reference);
  j["new"] = fileJson(r.actual);

  json channelMismatches = json::array();
  for (const ChannelMismatch& m : r.layout.channelMismatches)
    channelMismatches.push_back(
        {{"layer", m.layer}, {"reference", m.reference}, {"new", m.actual}});
  j["layout"] = {{"match", !r.layout.mismatch(r.allowAddedLayers)},
                 {"sizeMatch", r.layout.sizeMatch},
                 {"sizeMessage", r.layout.sizeMessage},
                 {"missingLayers", r.layout.missingLayers},
                 {"addedLayers", r.layout.addedLayers},
                 {"allowAddedLayers", r.allowAddedLayers},
                 {"channelMismatches", channelMismatches}};

  json metadata = json::array();
  for (const MetadataDifference& d : r.metadata)
    metadata.push_back({{"key", d.key},
                        {"reference", optionalString(d.reference)},
                        {"new", optionalString(d.actual)},
                        {"failing", d.failing}});
  j["metadata"] = metadata;

  json layers = json::array();
  int passed = 0, warned = 0, failed = 0, skipped = 0, identical = 0;
  for (const LayerResult& l : r.layers) {
    layers.push_back(layerJson(l));
    passed += l.status == DiffStatus::Pass;
    warned += l.status == DiffStatus::Warn;
    failed += l.status == DiffStatus::Fail;
    skipped += l.status == DiffStatus::Skipped;
    identical += l.status != DiffStatus::Skipped && l.identical;
  }
  j["layers"] = layers;

  json recombination = json::array();
  for (const RecombinationResult& rc : r.recombination) {
    json e = {{"file", rc.file},
              {"checked", rc.checked},
              {"note", rc.note},
              {"lightingLayers", rc.lightingLayers},
              {"status", rc.checked ? json(toString(rc.residual.status)) : json(nullptr)},
              {"residual", nullptr}};
    if (rc.checked) {
      json residual = layerJson(rc.residual);
      // Here "reference" is the beauty value and "new" the sum of the lighting passes.
      for (const char* key : {"name", "class", "mode", "referenceType", "newType", "maxAngle"})
        residual.erase(key);
      e["residual"] = residual;
    }
    recombination.push_back(e);
  }
  j["recombination"] = recombination;
  j["summary"] = {{"layers", r.layers.size()}, {"passed", passed},   {"warned", warned},
                  {"failed", failed},          {"skipped", skipped}, {"identical", identical}};
  return j;
}

void writeDiffJson(const std::string& path, const DiffResult& r, bool warnIsError) {
  // Header strings of older tools may be Latin-1: invalid UTF-8 bytes are written as U+FFFD.
  writeTextAtomically(
      path, diffReportJson(r, warnIsError).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                "\n");
}

}  // namespace pf
