// Errors the user can act on. Each kind maps to one exit code (see docs/cli.md).
#pragma once

#include <stdexcept>
#include <string>

namespace pf {

// Where in an input file a problem is: file, JSON path, and line:column when known.
struct SourceLocation {
  std::string file;
  std::string jsonPath;  // e.g. /shaders/2/params/exponent
  int line = 0;          // 1-based; 0 = unknown
  int column = 0;

  std::string describe() const;
};

// Bad input (scene, recipe, command line): exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& what);
  explicit InputError(const std::string& what) : std::runtime_error(what), message_(what) {}
  const SourceLocation& where() const { return where_; }
  // What is wrong, without the location.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Failure while running (I/O, out of memory, library errors): exit code 1.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pf
