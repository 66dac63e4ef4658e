// One decoder step drives everything here: sequence() reads the character at
// `i` and says how long it is, or how many bytes its maximal ill-formed
// subpart spans (at least one), so every caller advances the same way.
#include "soda/utf8.hpp"

#include <cstdio>

namespace soda {

namespace {

struct step {
  std::size_t length;  // bytes consumed, at least 1
  bool ok;             // a well-formed character
};

bool in(unsigned char c, unsigned char lo, unsigned char hi) { return c >= lo && c <= hi; }

step sequence(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) return {1, true};
  std::size_t need = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (in(b0, 0xc2, 0xdf)) {
    need = 1;
  } else if (b0 == 0xe0) {
    need = 2, lo = 0xa0;  // below: overlong
  } else if (in(b0, 0xe1, 0xec) || in(b0, 0xee, 0xef)) {
    need = 2;
  } else if (b0 == 0xed) {
    need = 2, hi = 0x9f;  // above: surrogates
  } else if (b0 == 0xf0) {
    need = 3, lo = 0x90;  // below: overlong
  } else if (in(b0, 0xf1, 0xf3)) {
    need = 3;
  } else if (b0 == 0xf4) {
    need = 3, hi = 0x8f;  // above: beyond U+10FFFF
  } else {
    return {1, false};  // 80..c1 (continuation, overlong lead), f5..ff
  }
  for (std::size_t k = 1; k <= need; ++k) {
    if (i + k >= s.size()) return {k, false};
    const unsigned char c = byte(k);
    const bool fits = k == 1 ? in(c, lo, hi) : in(c, 0x80, 0xbf);
    if (!fits) return {k, false};
  }
  return {need + 1, true};
}

}  // namespace

std::size_t first_invalid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto st = sequence(text, i);
    if (!st.ok) return i;
    i += st.length;
  }
  return std::string_view::npos;
}

bool valid_utf8(std::string_view text) { return first_invalid_utf8(text) == std::string_view::npos; }

std::string repair_utf8(std::string_view text) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad == std::string_view::npos) return std::string(text);
  std::string out(text.substr(0, bad));
  out.reserve(text.size() + 8);
  for (std::size_t i = bad; i < text.size();) {
    const auto st = sequence(text, i);
    if (st.ok) {
      out.append(text.substr(i, st.length));
    } else {
      out.append("\xef\xbf\xbd");  // U+FFFD REPLACEMENT CHARACTER
    }
    i += st.length;
  }
  return out;
}

std::string_view truncate_utf8(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = 0;
  while (end < text.size()) {
    const auto st = sequence(text, end);
    const std::size_t length = st.ok ? st.length : 1;
    if (end + length > max_bytes) break;
    end += length;
  }
  return text.substr(0, end);
}

std::string escape_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto st = sequence(text, i);
    if (st.ok) {
      out.append(text.substr(i, st.length));
    } else {
      for (std::size_t k = 0; k < st.length; ++k) {
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(text[i + k]));
        out.append(hex);
      }
    }
    i += st.length;
  }
  return out;
}

std::string describe_invalid_utf8(std::string_view text) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad == std::string_view::npos) return {};
  char hex[5];
  std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned char>(text[bad]));
  return "byte 0x" + std::string(hex) + " at offset " + std::to_string(bad);
}

}  // namespace soda
