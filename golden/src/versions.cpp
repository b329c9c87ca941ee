// golden/baselines/VERSIONS reading, writing and comparison; SHA-256 for the font hash.
#include "dvp/golden/versions.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cstdint>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/toml_text.hpp"

namespace dvp::golden {

Versions read_versions(const std::filesystem::path& file) {
  const toml::table root = parse_toml_file(file, "VERSIONS file");
  Versions out;
  for (const auto& [key, value] : root) {
    const auto* s = value.as_string();
    if (s == nullptr) {
      throw InputError(fmt::format("{}:{}", file.string(), value.source().begin.line),
                       fmt::format("'{}' must be a string", key.str()));
    }
    out[std::string(key.str())] = s->get();
  }
  return out;
}

std::string format_versions(const Versions& versions) {
  std::string text =
      "# Versions of the libraries and the font that drew these baselines.\n"
      "# Written by `dvp golden update`; compared with the machine's when a check fails.\n";
  for (const auto& [key, value] : versions) {
    std::string escaped;
    for (char c : value) {
      if (c == '"' || c == '\\') escaped.push_back('\\');
      if (static_cast<unsigned char>(c) >= 0x20) escaped.push_back(c);
    }
    text += fmt::format("{} = \"{}\"\n", key, escaped);
  }
  return text;
}

void write_versions(const Versions& versions, const std::filesystem::path& file) {
  write_file_atomically(file, format_versions(versions));
}

std::vector<std::string> version_differences(const Versions& baselines, const Versions& machine) {
  std::vector<std::string> out;
  for (const auto& [key, value] : baselines) {
    const auto it = machine.find(key);
    if (it == machine.end()) {
      out.push_back(
          fmt::format("{}: baselines drawn with {}, unknown on this machine", key, value));
    } else if (it->second != value) {
      out.push_back(
          fmt::format("{}: baselines drawn with {}, this machine has {}", key, value, it->second));
    }
  }
  for (const auto& [key, value] : machine) {
    if (!baselines.contains(key))
      out.push_back(
          fmt::format("{}: not recorded for the baselines, this machine has {}", key, value));
  }
  return out;
}

std::vector<std::string> differences_for_backend(const std::vector<std::string>& differences,
                                                 std::string_view backend) {
  static constexpr std::array<std::string_view, 2> kGlOnly = {"mesa:", "gl_provider:"};
  std::vector<std::string> out;
  for (const auto& line : differences) {
    const bool gl_only = std::any_of(kGlOnly.begin(), kGlOnly.end(), [&](std::string_view key) {
      return std::string_view(line).substr(0, key.size()) == key;
    });
    if (!gl_only || backend == "gl") out.push_back(line);
  }
  return out;
}

// ---- SHA-256, FIPS 180-4 ------------------------------------------------------------

namespace {

constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
  std::array<std::uint32_t, 64> w{};
  for (int i = 0; i < 16; ++i) {
    w[i] = (std::uint32_t{block[4 * i]} << 24) | (std::uint32_t{block[4 * i + 1]} << 16) |
           (std::uint32_t{block[4 * i + 2]} << 8) | std::uint32_t{block[4 * i + 3]};
  }
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    const std::uint32_t ch = (e & f) ^ (~e & g);
    const std::uint32_t t1 = hh + s1 + ch + kRound[i] + w[i];
    const std::uint32_t s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
    const std::uint32_t t2 = s0 + maj;
    hh = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a;
  h[1] += b;
  h[2] += c;
  h[3] += d;
  h[4] += e;
  h[5] += f;
  h[6] += g;
  h[7] += hh;
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t full = bytes.size() / 64;
  for (std::size_t i = 0; i < full; ++i) compress(h, data + 64 * i);
  // Padding: 0x80, zeros, then the bit length as a big-endian 64-bit number.
  std::array<unsigned char, 128> tail{};
  const std::size_t rest = bytes.size() - full * 64;
  for (std::size_t i = 0; i < rest; ++i) tail[i] = data[full * 64 + i];
  tail[rest] = 0x80;
  const std::size_t tail_blocks = rest + 1 + 8 <= 64 ? 1 : 2;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  for (int i = 0; i < 8; ++i)
    tail[tail_blocks * 64 - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  for (std::size_t i = 0; i < tail_blocks; ++i) compress(h, tail.data() + 64 * i);
  std::string hex;
  for (std::uint32_t v : h) hex += fmt::format("{:08x}", v);
  return hex;
}

std::string sha256_file(const std::filesystem::path& file) {
  return sha256_hex(read_whole_file(file, "file to hash"));
}

}  // namespace dvp::golden
