// Frame numbers in file names and frame ranges.
#include "core/frame_pattern.h"

#include <fmt/core.h>

#include <cctype>
#include <charconv>
#include <string_view>

#include "core/error.h"

namespace pf {
namespace {

// One placeholder at `at`: its length in the text and its width (0 = none there).
struct Placeholder {
  size_t length = 0;
  int width = 0;
};

Placeholder placeholderAt(const std::string& s, size_t at) {
  if (s[at] == '#') {
    size_t end = at;
    while (end < s.size() && s[end] == '#') ++end;
    return {end - at, static_cast<int>(end - at)};
  }
  if (s[at] == '%') {  // %d, %4d, %04d
    size_t i = at + 1;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i < s.size() && s[i] == 'd' && i - at <= 4) {
      const int width = i == at + 1 ? 1 : std::stoi(s.substr(at + 1, i - at - 1));
      return {i + 1 - at, width};
    }
    return {};
  }
  if (s[at] == '$' && at + 1 < s.size() && s[at + 1] == 'F') {  // $F, $F4
    size_t i = at + 2;
    while (i < s.size() && i < at + 4 && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    const int width = i == at + 2 ? 1 : std::stoi(s.substr(at + 2, i - at - 2));
    return {i - at, width};
  }
  return {};
}

bool wholeNumber(std::string_view text, int& out) {
  const char* end = text.data() + text.size();
  auto [stop, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && stop == end;
}

}  // namespace

bool hasFramePattern(const std::string& path) {
  for (size_t i = 0; i < path.size(); ++i)
    if (placeholderAt(path, i).length > 0) return true;
  return false;
}

std::string expandFramePattern(const std::string& path, int frame) {
  std::string out;
  for (size_t i = 0; i < path.size();) {
    const Placeholder p = placeholderAt(path, i);
    if (p.length == 0) {
      out += path[i++];
      continue;
    }
    out += frame < 0 ? fmt::format("-{:0{}d}", -static_cast<long long>(frame), p.width)
                     : fmt::format("{:0{}d}", frame, p.width);
    i += p.length;
  }
  return out;
}

std::vector<int> parseFrameRange(const std::string& text, const std::string& what,
                                 size_t maxFrames) {
  auto bad = [&](const std::string& why) {
    return InputError(
        fmt::format("{} '{}' {} (expected FRAME, START-END or START-ENDxSTEP, "
                    "e.g. 1001-1048 or 1001-1048x2)",
                    what, text, why));
  };
  // A leading '-' is a negative start; the range's '-' comes after a digit.
  const size_t dash = text.find('-', 1);
  const size_t x = text.find_first_of("xX");
  int start = 0, end = 0, step = 1;
  if (dash == std::string::npos) {
    if (x != std::string::npos || !wholeNumber(text, start)) throw bad("is not a frame number");
    return {start};
  }
  const std::string_view all(text);
  const std::string_view endText =
      all.substr(dash + 1, x == std::string::npos ? std::string::npos : x - dash - 1);
  if (!wholeNumber(all.substr(0, dash), start) || !wholeNumber(endText, end) ||
      (x != std::string::npos && (x < dash || !wholeNumber(all.substr(x + 1), step))))
    throw bad("is not a frame range");
  if (end < start) throw bad("ends before it starts");
  if (step < 1) throw bad("has a step below 1");
  const long long count = (static_cast<long long>(end) - start) / step + 1;
  if (static_cast<unsigned long long>(count) > maxFrames)
    throw bad(fmt::format("has {} frames (at most {})", count, maxFrames));
  std::vector<int> frames;
  for (long long f = start; f <= end; f += step) frames.push_back(static_cast<int>(f));
  return frames;
}

}  // namespace pf
