// Progress of long work: a terminal bar, or plain lines when not a terminal; a heartbeat
// thread keeps either alive while no unit of work completes.
#include "core/progress.h"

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

ProgressReporter::ProgressReporter(std::string label, size_t total, bool enabled,
                                   std::string unit, std::FILE* out,
                                   std::chrono::milliseconds heartbeat)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled),
      out_(out),
      heartbeat_(heartbeat) {
  tty_ = isatty(fileno(out));
  start_ = lastPrint_ = std::chrono::steady_clock::now();
  if (enabled_) beat_ = std::thread([this] { beatLoop(); });
}

ProgressReporter::~ProgressReporter() {
  stop();
}

void ProgressReporter::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
  }
  wake_.notify_all();
  if (beat_.joinable()) beat_.join();
}

void ProgressReporter::beatLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  // A terminal's bar ticks every second (elapsed time moves); plain lines at the heartbeat.
  const auto period = tty_ ? std::chrono::milliseconds(1000) : heartbeat_;
  while (!finished_) {
    if (wake_.wait_for(lock, period, [this] { return finished_; })) break;
    if (std::chrono::steady_clock::now() - lastPrint_ >= period) print(false, true);
  }
}

void ProgressReporter::advance(size_t done) {
  if (!enabled_ && !callback_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += done;
  if (callback_) callback_(done_, total_);
  if (enabled_ && !finished_) print(false, false);
}

void ProgressReporter::finish() {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!finished_) print(true, false);
  }
  stop();
}

void ProgressReporter::print(bool final, bool beat) {
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  std::string eta = fraction > 0 ? formatSeconds(elapsed * (1.0 - fraction) / fraction) : "?";
  if (tty_) {
    if (!final && !beat && now - lastPrint_ < std::chrono::milliseconds(100)) return;
    lastPrint_ = now;
    const int width = 30;
    int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r{} [{}{}] {:3.0f}% {}/{} {}, {} elapsed, ETA {}  ", label_,
               std::string(filled, '#'), std::string(width - filled, '.'), fraction * 100, done_,
               total_, unit_, formatSeconds(elapsed), eta);
    if (final) fmt::print(out_, "\n");
  } else {
    // Work done within a second needs no progress lines (nor a final one).
    if (elapsed < 1.0 || (final && lastDecile_ < 0)) return;
    int decile = static_cast<int>(fraction * 10);
    if (!beat && decile == lastDecile_) return;
    lastDecile_ = decile;
    lastPrint_ = now;
    fmt::print(out_, "{}: {:3.0f}% ({}/{} {}, {} elapsed, ETA {})\n", label_, fraction * 100,
               done_, total_, unit_, formatSeconds(elapsed), eta);
  }
  std::fflush(out_);
}

}  // namespace pf
