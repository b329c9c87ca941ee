#pragma once
// Nothing half-written (DESIGN.md): every output is written to "<name>.tmp-<pid>" in the
// same folder, then renamed over the target, so a crash or an error never leaves a
// truncated file under the real name.
//
// What the target already is decides how it is written, and it is never replaced by
// something else:
//   missing or a regular file  -> temporary name, then rename
//   a symbolic link            -> followed (to any depth); its destination is written as
//                                 above, the link stays a link
//   a device, FIFO or socket   -> written through directly (`-o /dev/null` works,
//                                 /dev/full reports "write failed (disk full?)")
//   a folder                   -> InputError "... is a folder"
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

// Where an output named `target` is written (see the top of this file).
struct OutputTarget {
  std::filesystem::path path;  // `target` with every symbolic link followed
  bool write_through = false;  // a device, FIFO or socket: written directly
};

// Throws InputError naming `target` for a folder, a link loop or a missing folder.
inline OutputTarget resolve_output(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  fs::path p = target;
  std::error_code ec;
  for (int hops = 0;; ++hops) {
    const fs::file_status link = fs::symlink_status(p, ec);
    if (ec || !fs::is_symlink(link)) break;
    if (hops == 40) throw InputError(target.string(), "cannot write: too many levels of symbolic links");
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw InputError(target.string(), fmt::format("cannot write: {}", ec.message()));
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) throw InputError(target.string(), "cannot write: is a folder");
  if (fs::exists(st) && !fs::is_regular_file(st)) return {p, true};
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    throw InputError(target.string(), fmt::format("cannot write: folder '{}' does not exist", parent.string()));
  }
  return {p, false};
}

// Calls write(path) with a temporary path next to the (resolved) target and on success
// renames it over the target; on any exception removes the temporary file and rethrows.
// A device or FIFO target is passed to write() itself. Throws InputError if the folder is
// missing, the target is a folder, or the rename fails.
inline void write_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path&)>& write) {
  const OutputTarget out = resolve_output(target);
  if (out.write_through) {
    write(out.path);
    return;
  }
  const auto tmp = temporary_name_for(out.path);
  std::error_code ec;
  try {
    write(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, out.path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(target.string(), fmt::format("cannot write: rename failed ({})", ec.message()));
  }
}

// The common case: a whole text or binary blob.
inline void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  write_atomically(target, [&](const std::filesystem::path& file) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target.string(), "cannot write: cannot open file");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw InputError(target.string(), "cannot write: write failed (disk full?)");
  });
}

// Copies the bytes of `from` into `to` (an existing file or device, opened for writing
// as it is); InputError naming `target` if that fails.
inline void copy_bytes_into(const std::filesystem::path& from, const std::filesystem::path& to,
                            const std::filesystem::path& target) {
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  if (!in || !out) throw InputError(target.string(), "cannot write: cannot open file");
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    if (!out.write(chunk, in.gcount())) break;
  }
  out.close();
  if (!out || in.bad()) throw InputError(target.string(), "cannot write: write failed (disk full?)");
}

}  // namespace dvp
