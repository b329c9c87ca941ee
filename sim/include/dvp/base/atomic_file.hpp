#pragma once
// Nothing half-written (DESIGN.md): every output is written to "<name>.tmp-<pid>" in the
// same folder, then renamed over the target, so a crash or an error never leaves a
// truncated file under the real name.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <system_error>

#include "dvp/base/error.hpp"

namespace dvp {

inline std::filesystem::path temporary_name_for(const std::filesystem::path& target) {
  return target.parent_path() /
         fmt::format(".{}.tmp-{}", target.filename().string(), static_cast<long>(::getpid()));
}

// Calls write(temporary_path); on success renames it to `target`, on any exception
// removes the temporary file and rethrows. Throws InputError if the folder is missing
// or not writable.
inline void write_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write) {
  const auto parent =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec)) {
    throw InputError(target.string(),
                     fmt::format("cannot write: folder '{}' does not exist", parent.string()));
  }
  const auto tmp = temporary_name_for(target);
  try {
    write(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(target.string(), "cannot write: rename failed");
  }
}

// The common case: a whole text or binary blob.
inline void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  write_atomically(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target.string(), "cannot write: cannot open file");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw InputError(target.string(), "cannot write: write failed (disk full?)");
  });
}

}  // namespace dvp
