#pragma once
// Errors in tiers (docs/design.md#errors-and-outputs): user input that is wrong (a scenario, a run
// record, an image, a command-line value) throws InputError, which the CLI prints as one line and
// turns into exit code 2. Anything else is an internal failure (exit 1).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "dvp/base/printable.hpp"

namespace dvp {

class InputError : public std::runtime_error {
 public:
  // `where` is a file (optionally with :line:column), `what` says what was expected.
  // Both may quote user text (an id, a key, a path): control characters in them are
  // escaped (printable.hpp), so the message is always one line.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(escape_control(fmt::format("{}: {}", where, what))) {}
  // The message of an InputError thrown elsewhere (another MPI rank), passed on as is.
  struct Relayed {};
  InputError(Relayed, const std::string& message) : std::runtime_error(escape_control(message)) {}
};

// Bad input of one kind: the file named does not exist. The CLI treats it as any
// InputError; the Python module raises it as a FileNotFoundError too.
class MissingFile : public InputError {
 public:
  using InputError::InputError;
};

// A check that ran fine on good input but failed (a golden image drifted, a budget was
// exceeded): exit code 1, one line.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A path the user named that cannot be created or read (a file where a folder is needed,
// no permission) is bad input too: this is its one line, "PATH: reason".
inline std::string filesystem_error_line(const std::filesystem::filesystem_error& e) {
  const std::string where = e.path1().empty() ? std::string("file system") : e.path1().string();
  return escape_control(fmt::format("{}: {}", where, e.code().message()));
}

// Box2D's b2IsValidFloat: user-supplied numbers must be finite.
inline bool is_finite(double v) { return std::isfinite(v); }

// C0 controls and DEL: refused in names and ids at load, since they would break a
// one-line message, a terminal summary or a page.
inline bool has_control_character(std::string_view s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return true;
  }
  return false;
}

}  // namespace dvp
