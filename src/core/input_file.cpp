// Whole-file inputs: regular files under a size limit, checked on the opened descriptor.
#include "core/input_file.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace pf {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The common checks on a stat result; throws InputError.
void checkStat(const struct stat& st, const std::string& path, const std::string& what,
               uintmax_t maxBytes, const std::string& hint) {
  const SourceLocation where{path, "", 0, 0};
  if (!S_ISREG(st.st_mode))
    throw InputError(where, fmt::format("cannot read the {}: it is {}, not a regular file", what,
                                        kindOf(st.st_mode)));
  const auto size = static_cast<uintmax_t>(st.st_size);
  if (size > maxBytes)
    throw InputError(
        where, fmt::format("cannot read the {}: it is {} bytes, more than the {} MiB "
                           "limit for {}s{}",
                           what, size, maxBytes >> 20, what, hint.empty() ? "" : "; " + hint));
}

[[noreturn]] void failOpen(const std::string& path, const std::string& what, int error) {
  throw InputError(SourceLocation{path, "", 0, 0},
                   fmt::format("cannot read the {}: {}", what, std::strerror(error)));
}

void checkFile(const std::string& path, const std::string& what, uintmax_t maxBytes,
               const std::string& hint) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failOpen(path, what, errno);
  checkStat(st, path, what, maxBytes, hint);
}

// The file opened without blocking and checked on its descriptor.
struct CheckedFile {
  int fd;
  struct stat st {};
  CheckedFile(const std::string& path, const std::string& what, uintmax_t maxBytes,
              const std::string& hint)
      : fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)) {
    if (fd < 0) failOpen(path, what, errno);
    if (::fstat(fd, &st) != 0) {
      const int error = errno;
      ::close(fd);
      failOpen(path, what, error);
    }
    try {
      checkStat(st, path, what, maxBytes, hint);
    } catch (...) {
      ::close(fd);
      throw;
    }
  }
  ~CheckedFile() { ::close(fd); }
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;
};

std::string readFile(const std::string& path, const std::string& what, uintmax_t maxBytes,
                     const std::string& hint) {
  CheckedFile file(path, what, maxBytes, hint);
  const int fd = file.fd;
  const struct stat& st = file.st;

  std::string text(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) failOpen(path, what, errno);
    if (n == 0) break;  // the file shrank while being read: what is there is the input
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  return text;
}

}  // namespace

void checkInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes) {
  checkFile(path, what, maxBytes, "");
}

void checkInputFile(const std::string& path, const std::string& what, Limit limit) {
  checkFile(path, what, limitAmount(limit), limitHint(limit));
}

std::string readInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes) {
  return readFile(path, what, maxBytes, "");
}

std::string readInputFile(const std::string& path, const std::string& what, Limit limit) {
  return readFile(path, what, limitAmount(limit), limitHint(limit));
}

MappedInputFile::MappedInputFile(const std::string& path, const std::string& what, Limit limit) {
  CheckedFile file(path, what, limitAmount(limit), limitHint(limit));
  size_ = static_cast<size_t>(file.st.st_size);
  if (size_ == 0) return;  // mmap refuses an empty range
  data_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
  if (data_ == MAP_FAILED) {
    data_ = nullptr;
    failOpen(path, what, errno);
  }
}

MappedInputFile::~MappedInputFile() {
  if (data_) ::munmap(data_, size_);
}

}  // namespace pf
