// AtomicOutput: destination checks, link resolution, temporary name, rename on commit.
#include "core/atomic_output.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <filesystem>
#include <random>
#include <system_error>

#include "core/error.h"
#include "core/interrupt_cleanup.h"

namespace pf {

namespace fs = std::filesystem;

namespace {

const char* kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// This machine's name as it goes into temporary names: '-' and anything unusual become '_',
// so the name parses back from `.NAME.tmp-HOST-PID-RANDOM`.
std::string hostTag() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || !name[0]) return "host";
  std::string tag;
  for (const char* c = name; *c; ++c)
    tag += std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' ? *c : '_';
  return tag;
}

}  // namespace

namespace {

// Removes the entries of `dir` whose name is `.NAME.tmp-HOST-PID-...` with this HOST and a
// PID that no longer exists, for NAME `only` (every NAME when `only` is null).
void removeStaleTemporaries(const fs::path& dir, const std::string* only) {
  const std::string marker = fmt::format(".tmp-{}-", hostTag());
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    size_t at;
    if (only) {
      const std::string prefix = "." + *only + marker;
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      at = prefix.size();
    } else {
      const size_t found =
          name.size() > 1 && name[0] == '.' ? name.rfind(marker) : std::string::npos;
      if (found == std::string::npos || found == 0) continue;
      at = found + marker.size();
    }
    long pid = 0;
    const char* first = name.data() + at;
    const auto [rest, error] = std::from_chars(first, name.data() + name.size(), pid);
    if (error != std::errc() || rest == first || *rest != '-' || pid <= 0) continue;
    // Only a process of this machine that is gone: a live one may still be writing it.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace

void removeStaleTempFiles(const std::string& target) {
  const fs::path t(target);
  const std::string name = t.filename().string();
  removeStaleTemporaries(t.parent_path().empty() ? fs::path(".") : t.parent_path(), &name);
}

void removeStaleTempFilesIn(const std::string& dir) {
  removeStaleTemporaries(dir.empty() ? fs::path(".") : fs::path(dir), nullptr);
}

std::string resolveOutputPath(const std::string& path) {
  constexpr int kMaxLinks = 40;  // as the kernel's ELOOP limit
  fs::path p(path);
  for (int links = 0;; ++links) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    if (links == kMaxLinks)
      throw InputError(fmt::format("output '{}': more than {} symbolic links to follow (a loop?)",
                                   path, kMaxLinks));
    fs::path next = fs::read_symlink(p, ec);
    if (ec)
      throw RuntimeError(fmt::format("output '{}': cannot read the link: {}", path, ec.message()));
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
}

void checkOutputPath(const std::string& path) {
  const std::string target = resolveOutputPath(path);
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (!fs::exists(status) || fs::is_regular_file(status)) return;
  const std::string through =
      target == path ? "" : fmt::format(" (through the link to '{}')", target);
  throw InputError(fmt::format(
      "output '{}'{} is {}, not a regular file: an output is written to a temporary file "
      "renamed over the destination, so only a regular file can be replaced (remove it or "
      "choose another name)",
      path, through, kindOf(status.type())));
}

void createOutputFolder(const std::string& path) {
  const fs::path parent = fs::path(resolveOutputPath(path)).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent, ec))
    throw InputError(fmt::format("output '{}': cannot create its folder '{}': {}", path,
                                 parent.string(),
                                 ec ? ec.message() : std::string("a file is in the way")));
}

AtomicOutput::AtomicOutput(const std::string& destination, const std::string& suffix,
                           StaleTemporaries stale)
    : destination_(destination) {
  checkOutputPath(destination);
  target_ = resolveOutputPath(destination);
  const fs::path target(target_);
  // What a killed (SIGKILL) or crashed run of this machine left for the same file.
  if (stale == StaleTemporaries::Remove) removeStaleTempFiles(target_);
  std::random_device random;
  temp_ = (target.parent_path() / fmt::format(".{}.tmp-{}-{}-{:08x}{}", target.filename().string(),
                                              hostTag(), long(::getpid()), random(), suffix))
              .string();
  slot_ = registerTempFile(temp_);
}

AtomicOutput::~AtomicOutput() {
  if (!done_) discard();
}

void AtomicOutput::discard() {
  std::error_code ignored;
  fs::remove(temp_, ignored);
  unregisterTempFile(slot_);
  slot_ = -1;
  done_ = true;
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) {
    discard();
    throw RuntimeError(fmt::format("cannot write '{}': renaming the temporary file '{}' failed: {}",
                                   destination_, temp_, ec.message()));
  }
  unregisterTempFile(slot_);  // a signal from here on finds the file in place, complete
  slot_ = -1;
  done_ = true;
}

}  // namespace pf
