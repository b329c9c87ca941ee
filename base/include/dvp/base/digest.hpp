#pragma once
// A short checksum of text (64-bit FNV-1a, as 16 hex digits): what resumed folders use to
// tell that their inputs are the same and that a stored result is as dvp wrote it. It
// finds edits and mix-ups, not forgeries: anyone can compute it.
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

namespace dvp {

inline std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

inline std::string digest_hex(std::string_view text) {
  return fmt::format("{:016x}", fnv1a64(text));
}

// digest_hex of a file's bytes; empty when it cannot be read.
inline std::string file_digest_hex(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return in.bad() ? std::string() : digest_hex(bytes);
}

}  // namespace dvp
