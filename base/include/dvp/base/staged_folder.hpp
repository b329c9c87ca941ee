#pragma once
// Nothing half-written, for a command that writes a set of files (`dvp frames`,
// `dvp generate`, a use-case of `dvp report`): they are written into a staging folder
// next to the target ("<target>.tmp-<pid>", or inside the target when it is there and
// other files are to stay beside the new ones) and moved into place by commit(), so a
// failure part-way (a full disk, a refused frame, Ctrl-C) leaves the target as it was and
// no partial set. The staging folder is registered like a temporary file
// (atomic_file.hpp): SIGINT or SIGTERM removes it, with what it holds.
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"

namespace dvp {

class StagedFolder {
 public:
  enum class Mode {
    // commit() moves each new file into the target, over a file of that name (through a
    // link, which stays one), and leaves every other file there alone.
    kMerge,
    // commit() puts the new folder in the target's place, and what was there goes.
    kReplace,
  };

  // Creates the target's parent folders when missing, and the staging folder. InputError
  // naming `target` when it is something other than a folder, or cannot be made.
  StagedFolder(std::filesystem::path target, Mode mode) : target_(std::move(target)), mode_(mode) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(target_, ec);
    if (fs::exists(st) && !fs::is_directory(st)) {
      throw InputError(target_.string(), "cannot write: exists and is not a folder");
    }
    existed_ = fs::exists(st);
    // A link to a folder stays a link: what it points to gets the new files.
    if (fs::is_symlink(fs::symlink_status(target_, ec))) mode_ = Mode::kMerge;
    const long pid = static_cast<long>(::getpid());
    if (existed_ && mode_ == Mode::kMerge) {
      staging_ = target_ / fmt::format(".tmp-{}-staging", pid);
    } else {
      const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
      fs::create_directories(parent, ec);
      if (!fs::is_directory(parent, ec)) {
        throw InputError(target_.string(),
                         fmt::format("cannot create the folder: {}", error_text(ec)));
      }
      staging_ = parent / fmt::format(".{}.tmp-{}", target_.filename().string(), pid);
    }
    fs::remove_all(staging_, ec);
    slot_ = detail::register_temporary_file(staging_, true);
    if (!fs::create_directory(staging_, ec)) {
      detail::unregister_temporary_file(slot_);
      throw InputError(target_.string(),
                       fmt::format("cannot create the folder: {}", error_text(ec)));
    }
  }

  ~StagedFolder() {
    if (!committed_) {
      std::error_code ec;
      std::filesystem::remove_all(staging_, ec);
    }
    detail::unregister_temporary_file(slot_);
  }
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where the new files are written.
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  // For a catch block around writes into path(): the InputError being handled, with the
  // staging folder in its message named as the target, the place the user will look.
  [[noreturn]] void rethrow_naming_target() const {
    try {
      throw;
    } catch (const InputError& e) {
      std::string message = e.what();
      const std::string from = staging_.string(), to = target_.string();
      for (auto at = message.find(from); at != std::string::npos;
           at = message.find(from, at + to.size())) {
        message.replace(at, from.size(), to);
      }
      throw InputError(InputError::Relayed{}, message);
    }
  }

  // Moves the new files into place (see Mode). InputError naming the target if that fails.
  void commit() {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!existed_) {
      fs::rename(staging_, target_, ec);
      if (ec)
        throw InputError(target_.string(),
                         fmt::format("cannot write: rename failed ({})", ec.message()));
    } else if (mode_ == Mode::kReplace) {
      // The old folder is renamed aside first: a folder cannot be renamed over a full one.
      const fs::path old = staging_.string() + "-old";
      fs::remove_all(old, ec);
      fs::rename(target_, old, ec);
      if (!ec) fs::rename(staging_, target_, ec);
      if (ec)
        throw InputError(target_.string(),
                         fmt::format("cannot write: rename failed ({})", ec.message()));
      fs::remove_all(old, ec);
    } else {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(staging_)) files.push_back(e.path());
      for (const auto& from : files) {
        const fs::path to = target_ / from.filename();
        if (fs::is_symlink(fs::symlink_status(to, ec))) {
          write_atomically(to, [&](const fs::path& file) { copy_bytes_into(from, file, to); });
          continue;
        }
        fs::rename(from, to, ec);
        if (ec)
          throw InputError(to.string(),
                           fmt::format("cannot write: rename failed ({})", ec.message()));
      }
      fs::remove_all(staging_, ec);
    }
    committed_ = true;
  }

 private:
  static std::string error_text(const std::error_code& ec) {
    return ec ? ec.message() : "unknown error";
  }

  std::filesystem::path target_;
  Mode mode_;
  bool existed_ = false;
  std::filesystem::path staging_;
  int slot_ = -1;
  bool committed_ = false;
};

}  // namespace dvp
