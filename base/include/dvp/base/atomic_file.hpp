#pragma once
// Nothing half-written (docs/design.md#errors-and-outputs): every output is written to
// "<name>.tmp-<pid>" in the same folder, then renamed over the target, so a crash or an
// error never leaves a truncated file under the real name.
//
// What the target already is decides how it is written, and it is never replaced by
// something else:
//   missing or a regular file  -> temporary name, then rename
//   a symbolic link            -> followed (to any depth); its destination is written as
//                                 above, the link stays a link
//   a device, FIFO or socket   -> written through directly (`-o /dev/null` works,
//                                 /dev/full reports "write failed (disk full?)")
//   a folder                   -> InputError "... is a folder"
//
// Every temporary file lives in a registry while it exists, so SIGINT or SIGTERM (see
// install_temporary_file_cleanup) removes it before the process dies.
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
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

namespace detail {

// Fixed-size storage a signal handler can read: no allocation, no locks. A slot is free
// (0), being filled or emptied by its owner (1), live (2) or taken by the handler (3).
struct TemporaryFileRegistry {
  static constexpr std::size_t kSlots = 128;
  static constexpr std::size_t kPathBytes = 4096;
  std::atomic<int> state[kSlots];
  bool folder[kSlots];  // a staging folder (staged_folder.hpp): removed with what it holds
  char path[kSlots][kPathBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

inline TemporaryFileRegistry temporary_files;  // zero-initialised, one per program

// Returns the slot, or -1 if the path is too long or every slot is taken (the file is
// then still removed on errors, just not on a signal).
inline int register_temporary_file(const std::filesystem::path& file, bool folder = false) {
  std::error_code ec;
  const std::string name = std::filesystem::absolute(file, ec).string();
  if (ec || name.size() >= TemporaryFileRegistry::kPathBytes) return -1;
  auto& r = temporary_files;
  for (std::size_t i = 0; i < TemporaryFileRegistry::kSlots; ++i) {
    int expected = 0;
    if (r.state[i].compare_exchange_strong(expected, 1, std::memory_order_acquire)) {
      std::memcpy(r.path[i], name.c_str(), name.size() + 1);
      r.folder[i] = folder;
      r.state[i].store(2, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

inline void unregister_temporary_file(int slot) {
  if (slot < 0) return;
  auto& s = temporary_files.state[slot];
  int expected = 2;
  // A handler that took the slot (3) is about to end the process: wait for it.
  while (!s.compare_exchange_weak(expected, 1, std::memory_order_acquire)) expected = 2;
  temporary_files.path[slot][0] = '\0';
  s.store(0, std::memory_order_release);
}

// The record getdents64 fills (linux_dirent64 of getdents(2)).
struct DirectoryEntry64 {
  std::uint64_t inode;
  std::int64_t offset;
  unsigned short length;
  unsigned char type;
  char name[1];
};

// Async-signal-safe (system calls only, no allocation): removes `name` in the folder
// `parent` (a descriptor, or AT_FDCWD), a file or a folder with everything in it, at most
// 16 levels deep. Links are removed, never followed.
inline void remove_tree_now(int parent, const char* name, int depth) noexcept {
  if (::unlinkat(parent, name, 0) == 0 || depth > 16) return;
  const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buffer[2048];
  // Entries go while the folder is read: read it again from the start until nothing is
  // left to remove (or nothing more can be).
  for (int pass = 0; pass < 64; ++pass) {
    bool removed_any = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        const auto* e = reinterpret_cast<const DirectoryEntry64*>(buffer + at);
        at += e->length;
        if (std::strcmp(e->name, ".") == 0 || std::strcmp(e->name, "..") == 0) continue;
        remove_tree_now(fd, e->name, depth + 1);
        removed_any = true;
      }
    }
    if (!removed_any) break;
  }
  ::close(fd);
  ::unlinkat(parent, name, AT_REMOVEDIR);
}

// Async-signal-safe: unlink() every live temporary file, and remove every staging folder.
inline void remove_temporary_files_now() noexcept {
  auto& r = temporary_files;
  for (std::size_t i = 0; i < TemporaryFileRegistry::kSlots; ++i) {
    int expected = 2;
    if (r.state[i].compare_exchange_strong(expected, 3, std::memory_order_acquire)) {
      if (r.folder[i]) {
        remove_tree_now(AT_FDCWD, r.path[i], 0);
      } else {
        ::unlink(r.path[i]);
      }
    }
  }
}

inline void remove_temporary_files_and_reraise(int signal_number) {
  remove_temporary_files_now();
  // SA_RESETHAND restored the default action and SA_NODEFER leaves the signal unblocked,
  // so this ends the process the way the signal would have.
  ::raise(signal_number);
}

}  // namespace detail

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every live temporary file
// and then die of the signal with its default action. A signal the process inherited as
// ignored (nohup, background jobs) stays ignored. Call once, early in main().
inline void install_temporary_file_cleanup() {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(signal_number, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = detail::remove_temporary_files_and_reraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_NODEFER;
    ::sigaction(signal_number, &action, nullptr);
  }
}

// A temporary file for `target` (temporary_name_for), registered for removal on a signal
// from before it exists until it is renamed away (commit()) or removed (destructor).
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path path)
      : path_(std::move(path)), slot_(detail::register_temporary_file(path_)) {}
  ~TemporaryFile() {
    if (!committed_) {
      std::error_code ec;
      std::filesystem::remove(path_, ec);
    }
    detail::unregister_temporary_file(slot_);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Renames the file to `target`; false (and the file removed) if that fails.
  bool commit(const std::filesystem::path& target, std::error_code& ec) {
    std::filesystem::rename(path_, target, ec);
    if (ec) return false;
    committed_ = true;
    return true;
  }

 private:
  std::filesystem::path path_;
  int slot_;
  bool committed_ = false;
};

// Where an output named `target` is written (see the top of this file).
struct OutputTarget {
  std::filesystem::path path;  // `target` with every symbolic link followed
  bool write_through = false;  // a device, FIFO or socket: written directly
};

namespace detail {

// `target` with every symbolic link followed; InputError naming it for a link loop.
inline std::filesystem::path follow_links(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  fs::path p = target;
  std::error_code ec;
  for (int hops = 0;; ++hops) {
    const fs::file_status link = fs::symlink_status(p, ec);
    if (ec || !fs::is_symlink(link)) return p;
    if (hops == 40)
      throw InputError(target.string(), "cannot write: too many levels of symbolic links");
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw InputError(target.string(), fmt::format("cannot write: {}", ec.message()));
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
}

}  // namespace detail

// Throws InputError naming `target` for a folder, a link loop or a missing folder.
inline OutputTarget resolve_output(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const fs::path p = detail::follow_links(target);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) throw InputError(target.string(), "cannot write: is a folder");
  if (fs::exists(st) && !fs::is_regular_file(st)) return {p, true};
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    throw InputError(target.string(),
                     fmt::format("cannot write: folder '{}' does not exist", parent.string()));
  }
  return {p, false};
}

// Checks, before anything is written, that `target` can become a regular file whose
// missing folders are created first (create_directories): InputError naming it for a
// folder, a device or FIFO, a link loop, a file where a folder must be, or a folder that
// cannot be written into (the system's reason: "Read-only file system", "Permission
// denied").
inline void check_file_target(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const fs::path p = detail::follow_links(target);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) throw InputError(target.string(), "cannot write: is a folder");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(target.string(), "cannot write: is not a regular file");
  fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  while (!fs::exists(fs::status(folder, ec)) && folder.has_relative_path() &&
         folder.parent_path() != folder) {
    folder = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
  }
  if (!fs::is_directory(folder, ec)) {
    throw InputError(target.string(),
                     fmt::format("cannot write: '{}' is not a folder", folder.string()));
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw InputError(target.string(), fmt::format("cannot write into '{}': {}", folder.string(),
                                                  std::strerror(errno)));
  }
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
  TemporaryFile tmp(temporary_name_for(out.path));
  write(tmp.path());
  std::error_code ec;
  if (!tmp.commit(out.path, ec)) {
    throw InputError(target.string(),
                     fmt::format("cannot write: rename failed ({})", ec.message()));
  }
}

// For a file that did not open for writing: InputError naming `target` with the system's
// reason ("Read-only file system", "Permission denied"), read from errno at once.
[[noreturn]] inline void throw_cannot_open(const std::filesystem::path& target) {
  const int error = errno;
  throw InputError(
      target.string(),
      fmt::format("cannot write: {}", error != 0 ? std::strerror(error) : "cannot open file"));
}

// Writes `bytes` into `file` (a temporary for `target`, or a device); InputError naming
// `target` if that fails.
inline void write_bytes(const std::filesystem::path& file, std::string_view bytes,
                        const std::filesystem::path& target) {
  errno = 0;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw_cannot_open(target);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError(target.string(), "cannot write: write failed (disk full?)");
}

// The common case: a whole text or binary blob.
inline void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  write_atomically(target,
                   [&](const std::filesystem::path& file) { write_bytes(file, bytes, target); });
}

// Copies the bytes of `from` into `to` (an existing file or device, opened for writing
// as it is); InputError naming `target` if that fails.
inline void copy_bytes_into(const std::filesystem::path& from, const std::filesystem::path& to,
                            const std::filesystem::path& target) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw InputError(target.string(), "cannot write: cannot read what it is copied from");
  errno = 0;
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  if (!out) throw_cannot_open(target);
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    if (!out.write(chunk, in.gcount())) break;
  }
  out.close();
  if (!out || in.bad())
    throw InputError(target.string(), "cannot write: write failed (disk full?)");
}

}  // namespace dvp
