#pragma once
// User strings (ids, names, keys from scenario files and run records, paths) end up in
// one-line error messages, terminal summaries, HTML pages and drawn labels. A newline,
// NUL or ANSI escape in them would break the line, mislead the terminal or make the XML
// invalid, so everything printed goes through escape_control() first: the one place
// that decides what is shown instead.
#include <cstddef>
#include <string>
#include <string_view>

namespace dvp {

namespace detail {

inline void append_hex_escape(std::string& out, unsigned value, int digits, char kind) {
  static constexpr char kHex[] = "0123456789abcdef";
  out.push_back('\\');
  out.push_back(kind);
  for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4)
    out.push_back(kHex[(value >> shift) & 0xf]);
}

// Length of the valid UTF-8 sequence starting at s[i] (1..4), or 0 if it is not one
// (overlong forms, surrogates and code points above U+10FFFF are not valid).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i, unsigned& code_point) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned b0 = byte(i);
  std::size_t n = 0;
  unsigned cp = 0, min = 0;
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2, cp = b0 & 0x1f, min = 0x80;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3, cp = b0 & 0x0f, min = 0x800;
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4, cp = b0 & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned b = byte(i + k);
    if ((b & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3f);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  code_point = cp;
  return n;
}

}  // namespace detail

// Returns `text` with every control character written as a visible escape, so it is
// always one printable line:
//   C0 controls and DEL  -> \n \r \t, else \x00 .. \x1f, \x7f
//   C1 controls (U+0080..U+009F, as UTF-8) -> \u0080 .. \u009f
//   bytes that are not valid UTF-8 -> \xNN (a terminal may read a lone 0x9b as CSI)
// Everything else, including non-ASCII letters and the backslash, is kept as it is.
inline std::string escape_control(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
      ++i;
    } else if (c == '\n') {
      out += "\\n", ++i;
    } else if (c == '\r') {
      out += "\\r", ++i;
    } else if (c == '\t') {
      out += "\\t", ++i;
    } else if (c < 0x80) {  // other C0 controls and DEL
      detail::append_hex_escape(out, c, 2, 'x');
      ++i;
    } else {
      unsigned cp = 0;
      const std::size_t n = detail::utf8_sequence_length(text, i, cp);
      if (n == 0) {
        detail::append_hex_escape(out, c, 2, 'x');
        ++i;
      } else if (cp <= 0x9f) {
        detail::append_hex_escape(out, cp, 4, 'u');
        i += n;
      } else {
        out.append(text.substr(i, n));
        i += n;
      }
    }
  }
  return out;
}

}  // namespace dvp
