// Progress of long work: a terminal bar, or plain lines when not a terminal.
#include "render/progress.h"

#include <fmt/core.h>
#include <unistd.h>

namespace pf {
namespace {

std::string formatSeconds(double s) {
  int total = static_cast<int>(s + 0.5);
  return total >= 60 ? fmt::format("{}m{:02d}s", total / 60, total % 60)
                     : fmt::format("{}s", total);
}

}  // namespace

ProgressReporter::ProgressReporter(std::string label, size_t total, bool enabled, std::FILE* out)
    : label_(std::move(label)), total_(total), enabled_(enabled), out_(out) {
  tty_ = isatty(fileno(out));
  start_ = lastPrint_ = std::chrono::steady_clock::now();
}

void ProgressReporter::advance(size_t done) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += done;
  print(false);
}

void ProgressReporter::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  print(true);
}

void ProgressReporter::print(bool final) {
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (tty_) {
    if (!final && now - lastPrint_ < std::chrono::milliseconds(100)) return;
    lastPrint_ = now;
    const int width = 30;
    int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r{} [{}{}] {:3.0f}% {}/{} tiles, {} elapsed, ETA {}  ", label_,
               std::string(filled, '#'), std::string(width - filled, '.'), fraction * 100, done_,
               total_, formatSeconds(elapsed), formatSeconds(eta));
    if (final) fmt::print(out_, "\n");
  } else {
    int decile = static_cast<int>(fraction * 10);
    if (decile == lastDecile_ && !final) return;
    if (final && decile == lastDecile_) return;
    lastDecile_ = decile;
    fmt::print(out_, "{}: {:3.0f}% ({}/{} tiles, {} elapsed, ETA {})\n", label_, fraction * 100,
               done_, total_, formatSeconds(elapsed), formatSeconds(eta));
  }
  std::fflush(out_);
}

}  // namespace pf
