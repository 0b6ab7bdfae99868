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

// A frame number has at most 10 digits, so wider placeholders are typing mistakes.
constexpr int kMaxPlaceholderWidth = 10;

[[noreturn]] void badPlaceholder(const std::string& s, size_t at, size_t length,
                                 const std::string& why) {
  throw InputError(fmt::format(
      "'{}': the frame placeholder '{}' {} (accepted: ####, one # per digit; %04d or %d; "
      "$F4 or $F; widths 1 to {})",
      s, s.substr(at, length), why, kMaxPlaceholderWidth));
}

size_t digitsFrom(const std::string& s, size_t i) {
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

// The width written as `digits` ("" = natural width), or InputError for a wrong one.
int placeholderWidth(const std::string& s, size_t at, size_t length, std::string_view digits) {
  if (digits.empty()) return 1;
  if (digits.size() > 2) badPlaceholder(s, at, length, "is too wide");
  const int width = (digits[0] - '0') * (digits.size() == 2 ? 10 : 1) +
                    (digits.size() == 2 ? digits[1] - '0' : 0);
  if (width < 1 || width > kMaxPlaceholderWidth)
    badPlaceholder(s, at, length, fmt::format("has width {}", width));
  return width;
}

// InputError for a placeholder that cannot mean what it seems to (`%%04d`, `$F21474836`):
// renders must not write to names nobody asked for.
Placeholder placeholderAt(const std::string& s, size_t at) {
  if (s[at] == '#') {
    size_t end = at;
    while (end < s.size() && s[end] == '#') ++end;
    if (end - at > size_t(kMaxPlaceholderWidth)) badPlaceholder(s, at, end - at, "is too wide");
    return {end - at, static_cast<int>(end - at)};
  }
  if (s[at] == '%') {  // %d, %4d, %04d
    if (at + 1 < s.size() && s[at + 1] == '%') {
      // printf's escaped '%' would turn '%%04d' into '%1001' here: refuse it.
      const size_t d = digitsFrom(s, at + 2);
      if (d < s.size() && s[d] == 'd')
        badPlaceholder(s, at, d + 1 - at, "is not one: '%%' before it is not supported");
      return {};
    }
    const size_t d = digitsFrom(s, at + 1);
    if (d < s.size() && s[d] == 'd') {
      std::string_view digits(s.data() + at + 1, d - at - 1);
      while (digits.size() > 1 && digits.front() == '0') digits.remove_prefix(1);  // %04d
      return {d + 1 - at, placeholderWidth(s, at, d + 1 - at, digits)};
    }
    return {};
  }
  if (s[at] == '$' && at + 1 < s.size() && s[at + 1] == 'F') {  // $F, $F4
    const size_t d = digitsFrom(s, at + 2);
    std::string_view digits(s.data() + at + 2, d - at - 2);
    return {d - at, placeholderWidth(s, at, d - at, digits)};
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
