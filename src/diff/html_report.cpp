// Writes the HTML report of a diff: a row per layer with thumbnails.
#include "diff/html_report.h"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "core/atomic_output.h"
#include "core/atomic_text.h"
#include "diff/json_report.h"
#include "diff/verdict.h"
#include "io/display_image.h"

namespace pf {

namespace fs = std::filesystem;

std::string htmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

constexpr const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.5em; }
table { border-collapse: collapse; }
td, th { border: 1px solid #ccc; padding: 4px 6px; vertical-align: top; text-align: left; }
th { background: #f2f2f2; }
table.metrics td, table.metrics th { border: none; padding: 1px 6px; font-size: 12px;
  font-variant-numeric: tabular-nums; text-align: right; }
table.metrics th { background: none; color: #666; font-weight: normal; }
img { image-rendering: pixelated; display: block; }
.status { font-weight: bold; padding: 2px 6px; border-radius: 3px; color: #fff; }
.pass { background: #2e7d32; } .warn { background: #ef8f00; } .fail { background: #c62828; }
.skipped { background: #777; } .layout_mismatch { background: #6a1b9a; }
.unreadable { background: #000; }
.reasons { margin: 4px 0 0 0; padding-left: 1.2em; font-size: 12px; max-width: 40em; }
.note { color: #666; font-size: 12px; }
.legend span { display: inline-block; width: 1.2em; height: 0.9em; vertical-align: middle; }
)";

std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "&infin;" : "-&infin;";
  return fmt::format("{:.4g}", v);
}

std::string statusBadge(const std::string& status) {
  return fmt::format("<span class=\"status {}\">{}</span>", status, htmlEscape(status));
}

std::string safeName(const std::string& s) {
  std::string out;
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return out;
}

std::string channelTable(const LayerResult& l) {
  if (l.identical) {
    uint64_t nan = 0, inf = 0;
    for (const ChannelResult& c : l.channels) nan += c.nanRef, inf += c.infRef;
    return fmt::format("<div>bit-identical{}</div>",
                       nan + inf ? fmt::format(" ({} NaN, {} Inf in each file)", nan, inf) : "");
  }
  const bool angular = l.threshold.mode == CompareMode::Angular;
  std::string s =
      "<table class=\"metrics\"><tr><th>ch</th><th>max abs</th><th>mean abs</th><th>RMSE</th>"
      "<th>PSNR</th><th>SMAPE</th><th>over fail</th><th>NaN ref/new</th><th>Inf ref/new</th></tr>";
  for (const ChannelResult& c : l.channels) {
    const double pct = l.pixels ? 100.0 * double(c.overFail) / double(l.pixels) : 0;
    s += fmt::format(
        "<tr><th>{}</th><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}/{}</td><td>{}/{}</td></tr>",
        htmlEscape(c.name), num(c.maxAbs), num(c.meanAbs), num(c.rmse), num(c.psnr), num(c.smape),
        angular ? std::string("&ndash;") : fmt::format("{} ({}%)", c.overFail, num(pct)), c.nanRef,
        c.nanNew, c.infRef, c.infNew);
  }
  s += "</table>";
  if (angular) s += fmt::format("<div>max angle {}&deg;</div>", num(l.maxAngle));
  return s;
}

std::string thresholdText(const LayerThreshold& t) {
  if (t.mode == CompareMode::Exact) return "exact";
  const char* unit = t.mode == CompareMode::Angular ? "&deg;" : "";
  std::string s = fmt::format("{} fail {}{}", toString(t.mode), num(t.fail.abs), unit);
  if (t.fail.relative > 0) s += fmt::format(", rel {}", num(t.fail.relative));
  if (t.fail.percent > 0) s += fmt::format(", {}% allowed", num(t.fail.percent));
  if (std::isfinite(t.fail.hard)) s += fmt::format(", hard {}", num(t.fail.hard));
  return s;
}

std::string listItems(const std::vector<std::string>& items, const char* cssClass) {
  if (items.empty()) return "";
  std::string s = fmt::format("<ul class=\"{}\">", cssClass);
  for (const std::string& i : items) s += "<li>" + htmlEscape(i) + "</li>";
  return s + "</ul>";
}

}  // namespace

void writeDiffHtml(const std::string& dir, const HtmlReportInputs& in) {
  const DiffResult& r = *in.result;
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root / "thumbs", ec);
  // Three thumbnails a layer: one sweep of the folder for what killed runs left, not one
  // per file (quadratic: 30 000 thumbnails took 8 minutes).
  removeStaleTempFilesIn((root / "thumbs").string());

  std::map<std::string, const LayerThumbnail*> thumbs;
  if (in.thumbnails)
    for (const LayerThumbnail& t : *in.thumbnails) thumbs[t.layer] = &t;

  const std::string status = overallStatus(r);
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  h += fmt::format("<title>passforge diff: {}</title><style>{}</style></head><body>\n",
                   htmlEscape(status), kStyle);
  h += fmt::format("<h1>passforge diff {}</h1>\n", statusBadge(status));
  h += "<table>";
  h += fmt::format("<tr><th>reference</th><td>{}</td></tr>", htmlEscape(r.reference.path));
  h += fmt::format("<tr><th>new</th><td>{}</td></tr>", htmlEscape(r.actual.path));
  h += fmt::format("<tr><th>size</th><td>{}x{} (data window {}x{} at {}, {})</td></tr>",
                   r.reference.displayWindow.width(), r.reference.displayWindow.height(),
                   r.reference.dataWindow.width(), r.reference.dataWindow.height(),
                   r.reference.dataWindow.minX, r.reference.dataWindow.minY);
  h += fmt::format("<tr><th>thresholds</th><td>{}</td></tr>", htmlEscape(r.thresholdsSource));
  h += fmt::format("<tr><th>exit code</th><td>{}</td></tr>", diffExitCode(r, in.warnIsError));
  h += "</table>\n";

  if (!r.readable) h += "<p>" + htmlEscape(r.error) + "</p>";

  const LayoutReport& lay = r.layout;
  std::vector<std::string> layoutItems;
  if (!lay.sizeMatch) layoutItems.push_back("size mismatch: " + lay.sizeMessage);
  for (const std::string& m : lay.missingLayers) layoutItems.push_back("missing in new: " + m);
  for (const std::string& a : lay.addedLayers)
    layoutItems.push_back("added in new: " + a + (r.allowAddedLayers ? " (allowed)" : ""));
  for (const ChannelMismatch& m : lay.channelMismatches) {
    std::string ref, act;
    for (const std::string& c : m.reference) ref += (ref.empty() ? "" : ",") + c;
    for (const std::string& c : m.actual) act += (act.empty() ? "" : ",") + c;
    layoutItems.push_back(fmt::format("channel mismatch in {}: [{}] vs [{}]", m.layer, ref, act));
  }
  if (!layoutItems.empty()) h += "<h2>Layout</h2>" + listItems(layoutItems, "");

  if (!r.layers.empty()) {
    h += fmt::format(
        "<h2>Layers</h2><p class=\"legend\">Thumbnails: lighting layers through {}; data "
        "layers normalized. Heat map of the error relative to the fail level: "
        "<span style=\"background:#000\"></span> none "
        "<span style=\"background:#0080ff\"></span> below "
        "<span style=\"background:#f00\"></span> at the level "
        "<span style=\"background:#ff0\"></span> 10&times; "
        "<span style=\"background:#fff;border:1px solid #ccc\"></span> 100&times; "
        "<span style=\"background:#f0f\"></span> NaN/Inf mismatch</p>\n",
        htmlEscape(in.viewDescription));
    h += "<table><tr><th>layer</th><th>reference</th><th>new</th><th>difference</th>"
         "<th>metrics</th><th>worst pixel</th></tr>\n";
    int index = 0;
    for (const LayerResult& l : r.layers) {
      std::string images[3];
      auto it = thumbs.find(l.name);
      if (it != thumbs.end() && in.geometry.width > 0) {
        const LayerThumbnail& t = *it->second;
        const std::string base = fmt::format("thumbs/{:02}-{}", index, safeName(l.name));
        const char* suffix[3] = {"ref", "new", "diff"};
        for (int k = 0; k < 3; ++k) {
          const std::string rel = fmt::format("{}-{}.png", base, suffix[k]);
          DisplayImage image = k == 2 ? renderHeatMap(t, in.geometry)
                                      : renderThumbnail(t, in.geometry, k == 0, *in.displayView);
          writeDisplayImage((root / rel).string(), image, StaleTemporaries::AlreadyRemoved);
          images[k] =
              fmt::format("<img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{} {}\">", rel,
                          in.geometry.width, in.geometry.height, htmlEscape(l.name), suffix[k]);
        }
      }
      ++index;
      const std::string worst = l.worst.x >= 0 ? htmlEscape(describeWorstPixel(l.worst)) +
                                                     fmt::format("<br>error {}", num(l.worst.error))
                                               : (l.identical ? "identical" : "&ndash;");
      h += fmt::format(
          "<tr><td><b>{}</b><br>{}<br>{}<br><span class=\"note\">{}</span>{}{}</td>"
          "<td>{}</td><td>{}</td><td>{}</td><td>{}<div class=\"note\">{} of {} pixels over "
          "fail</div></td><td>{}</td></tr>\n",
          htmlEscape(l.name), htmlEscape(toString(l.passClass)), statusBadge(toString(l.status)),
          thresholdText(l.threshold), listItems(l.reasons, "reasons"),
          listItems(l.notes, "reasons note"), images[0], images[1], images[2],
          l.status == DiffStatus::Skipped ? "" : channelTable(l), l.failPixels, l.pixels, worst);
    }
    h += "</table>\n";
  }

  if (!r.recombination.empty()) {
    h += "<h2>Recombination: beauty &minus; sum of the lighting passes</h2><table>"
         "<tr><th>file</th><th>status</th><th>lighting passes</th><th>residual</th>"
         "<th>worst pixel</th></tr>\n";
    for (const RecombinationResult& rc : r.recombination) {
      if (!rc.checked) {
        h += fmt::format("<tr><td>{}</td><td>not checked</td><td colspan=\"3\">{}</td></tr>\n",
                         rc.file, htmlEscape(rc.note));
        continue;
      }
      std::string terms;
      for (const std::string& t : rc.lightingLayers) terms += (terms.empty() ? "" : " + ") + t;
      h += fmt::format("<tr><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       rc.file, statusBadge(toString(rc.residual.status)),
                       listItems(rc.residual.reasons, "reasons"), htmlEscape(terms),
                       channelTable(rc.residual),
                       rc.residual.worst.x >= 0
                           ? htmlEscape(describeWorstPixel(rc.residual.worst, "beauty", "sum"))
                           : "exact");
    }
    h += "</table>\n";
  }

  if (!r.metadata.empty()) {
    h += "<h2>Metadata differences</h2><table><tr><th>key</th><th>reference</th><th>new</th>"
         "</tr>\n";
    for (const MetadataDifference& d : r.metadata)
      h += fmt::format("<tr><td>{}{}</td><td>{}</td><td>{}</td></tr>\n", htmlEscape(d.key),
                       d.failing ? " " + statusBadge("fail") : "",
                       d.reference ? htmlEscape(*d.reference) : "<i>absent</i>",
                       d.actual ? htmlEscape(*d.actual) : "<i>absent</i>");
    h += "</table>\n";
  }
  h += "</body></html>\n";
  writeTextAtomically((root / "index.html").string(), h);
}

}  // namespace pf
