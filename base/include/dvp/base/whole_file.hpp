#pragma once
// Reading a whole input file at the boundary: one InputError line naming the file when it
// is missing, a folder, unreadable or larger than any input dvpsim reads, so every loader
// reports it the same way.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "dvp/base/error.hpp"

namespace dvp {

// No scenario, weight file, manifest, run record or image dvpsim handles comes near this;
// it bounds what a device node or a runaway file can make a loader allocate.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 30;  // 1 GiB
// Files parsed into a tree whole (toml++ and nlohmann build about 40 and 27 bytes per
// byte of small values) get tighter bounds, far above what dvp writes or a person types:
// TOML (scenarios, weight files, sweep and tuning specs, the golden manifest) 16 MiB;
// the JSON beside a sweep or tune (sweep.json, cache.json) 64 MiB, a sweep's run file
// 1 MiB.
inline constexpr std::size_t kMaxTomlFileBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxSideJsonBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{1} << 20;

// `what` names the kind of file for the message ("scenario file", "run record").
inline std::string read_whole_file(const std::filesystem::path& file, std::string_view what,
                                   std::size_t max_bytes = kMaxInputFileBytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (std::filesystem::is_directory(status)) {
    throw InputError(file.string(), fmt::format("is a folder, expected a {}", what));
  }
  // A FIFO would block the open until some writer came, and a device such as /dev/zero
  // never ends: an input is a regular file (a link to one is followed), sized before it is
  // read.
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw InputError(file.string(), fmt::format("is not a regular file, expected a {}", what));
  }
  std::uintmax_t size = 0;
  if (std::filesystem::is_regular_file(status)) {
    size = std::filesystem::file_size(file, ec);
    if (ec) size = 0;
    if (size > max_bytes)
      throw InputError(file.string(), fmt::format("{} is larger than {} bytes", what, max_bytes));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in && !std::filesystem::exists(status)) {
    throw MissingFile(file.string(), fmt::format("cannot open {} (missing or unreadable)", what));
  }
  if (!in)
    throw InputError(file.string(), fmt::format("cannot open {} (missing or unreadable)", what));
  std::string bytes;
  // Sized once: growing by doubling would hold up to twice the file while copying.
  bytes.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      throw InputError(file.string(), fmt::format("{} is larger than {} bytes", what, max_bytes));
    }
  }
  if (in.bad()) throw InputError(file.string(), fmt::format("read error in {}", what));
  return bytes;
}

}  // namespace dvp
