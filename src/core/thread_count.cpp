// The thread-count rule shared by the command line and the Python module.
#include "core/thread_count.h"

#include <fmt/core.h>

#include "core/error.h"

namespace pf {

int checkedThreadCount(long long threads, const std::string& argument) {
  if (threads < 0 || threads > kMaxThreads)
    throw InputError(fmt::format("{} must be from 0 (every core) to {}, not {}", argument,
                                 kMaxThreads, threads));
  return int(threads);
}

}  // namespace pf
