// The console summary of a diff: a line per layer and the reasons.
#include "diff/text_report.h"

#include <fmt/core.h>
#include <cctype>

#include <algorithm>

#include "core/printable_text.h"
#include "diff/json_report.h"

namespace pf {

namespace {

// Names and header values come from the files: each is escaped on its own
// (core/printable_text.h), so a name cannot even start a new line of the report.
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + printableText(x);
  return s;
}

std::string shortened(const std::optional<std::string>& s) {
  if (!s) return "(absent)";
  if (s->size() <= 60) return "'" + printableText(*s) + "'";
  return "'" + printableText(s->substr(0, 57)) + "...'";
}

// PASS, WARN, FAIL, SKIP: four letters, so the columns line up.
std::string upper(DiffStatus s) {
  std::string word = std::string(toString(s)).substr(0, 4);
  for (char& ch : word) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return word;
}

std::string layerLine(const LayerResult& l, size_t nameWidth) {
  std::string head = fmt::format("  {} {:<{}} {:<11}", upper(l.status), printableText(l.name),
                                 nameWidth, toString(l.passClass));
  if (l.status == DiffStatus::Skipped) return head + " skipped by the thresholds config";
  if (l.identical) return head + " identical";
  double meanAbs = 0, rmse = 0;
  for (const ChannelResult& c : l.channels) {
    meanAbs = std::max(meanAbs, c.meanAbs);
    rmse = std::max(rmse, c.rmse);
  }
  const double failPercent = l.pixels ? 100.0 * double(l.failPixels) / double(l.pixels) : 0;
  std::string worst = l.worst.x >= 0
                          ? fmt::format("{:.4g} at ({}, {}) {}", l.worst.error, l.worst.x,
                                        l.worst.y, printableText(l.worst.channel))
                          : "0";
  return head + fmt::format(" max {}  mean {:.3g}  rmse {:.3g}  over fail {} px ({:.3g}%)", worst,
                            meanAbs, rmse, l.failPixels, failPercent);
}

}  // namespace

std::string diffTextReport(const DiffResult& r, bool warnIsError, bool verbose) {
  std::string s = fmt::format("passforge diff: {} (reference) vs {} (new); thresholds: {}\n",
                              r.reference.path, r.actual.path, r.thresholdsSource);
  if (!r.readable) {
    s += fmt::format("error: {}\n", r.error);
  } else {
    const LayoutReport& lay = r.layout;
    if (!lay.sizeMatch) s += fmt::format("  size mismatch: {}\n", lay.sizeMessage);
    if (!lay.missingLayers.empty())
      s += fmt::format("  missing in new: {}\n", joined(lay.missingLayers));
    if (!lay.addedLayers.empty())
      s += fmt::format("  added in new: {}{}\n", joined(lay.addedLayers),
                       r.allowAddedLayers ? " (allowed)" : "");
    for (const ChannelMismatch& m : lay.channelMismatches)
      s += fmt::format("  channel mismatch in {}: reference [{}], new [{}]\n",
                       printableText(m.layer), joined(m.reference), joined(m.actual));
    for (const MetadataDifference& d : r.metadata)
      s += fmt::format("  metadata {}{}: {} -> {}\n", printableText(d.key),
                       d.failing ? " (FAIL)" : "", shortened(d.reference), shortened(d.actual));

    size_t nameWidth = 8;
    for (const LayerResult& l : r.layers)
      nameWidth = std::max(nameWidth, printableText(l.name).size());
    for (const LayerResult& l : r.layers) {
      s += layerLine(l, nameWidth) + "\n";
      const bool show = verbose || l.status == DiffStatus::Fail || l.status == DiffStatus::Warn;
      if (show)
        for (const std::string& reason : l.reasons)
          s += fmt::format("      {} {}: {}\n", upper(l.status), printableText(l.name), reason);
      if (verbose)
        for (const std::string& note : l.notes) s += fmt::format("      note: {}\n", note);
    }
    for (const RecombinationResult& rc : r.recombination) {
      if (!rc.checked) {
        s += fmt::format("  recombination ({}): not checked: {}\n", rc.file, rc.note);
        continue;
      }
      const LayerResult& res = rc.residual;
      s += fmt::format("  {} recombination ({}): beauty - sum of {} lighting passes: max {:.4g}\n",
                       upper(res.status), rc.file, rc.lightingLayers.size(), res.worst.error);
      if (verbose || res.status != DiffStatus::Pass) {
        for (const std::string& reason : res.reasons)
          s += fmt::format("      {} recombination ({}): {}\n", upper(res.status), rc.file, reason);
        for (const std::string& note : res.notes)
          s += fmt::format("      note: recombination ({}): {}\n", rc.file, note);
      }
    }
  }
  if (verbose) {
    for (const std::string& note : r.fastPathNotes) s += fmt::format("  note: {}\n", note);
    if (!r.storedChunkNote.empty()) s += fmt::format("  note: {}\n", r.storedChunkNote);
  }
  s += fmt::format("result: {} (exit {})\n", overallStatus(r), diffExitCode(r, warnIsError));
  return s;
}

}  // namespace pf
