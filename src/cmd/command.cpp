// Helpers the subcommands share.
#include "cmd/command.h"

#include <fmt/core.h>
#include <tbb/info.h>

#include <algorithm>
#include <charconv>
#include <string>

#include "core/printable_text.h"
#include "core/thread_count.h"

namespace pf {

const CLI::Validator& decimalInteger() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        const char* first = text.data();
        const char* end = first + text.size();
        const char* digits = first + (text.size() > 1 && text[0] == '-');
        int value = 0;
        const auto [stop, ec] = std::from_chars(first, end, value);
        const bool decimal =
            digits != end && std::all_of(digits, end, [](char c) { return c >= '0' && c <= '9'; });
        const std::string quoted = "'" + text + "'";
        if (!decimal)
          return quoted +
                 " is not a whole number: expected decimal digits, e.g. 8 or -8 (no hex, "
                 "no '+', no fraction or units)";
        if (ec == std::errc::result_out_of_range || stop != end)
          return quoted + " is out of range (-2147483648 to 2147483647)";
        text = std::to_string(value);  // CLI11 would read "010" as octal 8
        return "";
      },
      "", "decimal integer");
  return validator;
}

void addThreadsOption(CLI::App& sub, int& threads) {
  sub.add_option("--threads", threads, "Worker threads (default: every core)")
      ->transform(decimalInteger())
      ->check(CLI::Range(0, kMaxThreads));
}

int workerThreads(int requested, bool quiet) {
  const int cores = tbb::info::default_concurrency();  // the affinity mask's, as TBB counts
  if (requested <= cores) return requested;
  if (!quiet)
    fmt::print(
        stderr,
        "passforge: note: --threads {} is more than the {} cores this process may use; using {}\n",
        requested, cores, cores);
  return cores;
}

void printFastPathNotes(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) fmt::print(stderr, "note: {}\n", printableLines(note));
}

}  // namespace pf
