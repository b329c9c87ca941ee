#pragma once
// Reading a whole input file at the boundary: one InputError line naming the file when it
// is missing or unreadable, so every loader reports it the same way.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "dvp/base/error.hpp"

namespace dvp {

// `what` names the kind of file for the message ("scenario file", "run record").
inline std::string read_whole_file(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), fmt::format("cannot open {} (missing or unreadable)", what));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file.string(), fmt::format("read error in {}", what));
  return bytes;
}

}  // namespace dvp
