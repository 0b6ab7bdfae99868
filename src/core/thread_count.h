// How many worker threads a command may be asked for: one rule for the command line
// (--threads) and the Python module (threads=). Past it TBB's arena and the per-thread render
// state are sized from the number as given (100000 crashed the Python module).
#pragma once

#include <string>

namespace pf {

// 0 means every core.
inline constexpr int kMaxThreads = 1024;

// `threads` if it is 0..kMaxThreads; else InputError naming `argument` ("--threads",
// "threads") and the range.
int checkedThreadCount(long long threads, const std::string& argument);

}  // namespace pf
