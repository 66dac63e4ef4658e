// soda/utf8.hpp against the Unicode Standard's own cases (table 3-7, and the
// "U+FFFD substitution of maximal subparts" examples of section 3.9).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "soda/utf8.hpp"

namespace {

using namespace std::string_literals;

const std::string fffd = "\xef\xbf\xbd";

TEST(Utf8, AcceptsWellFormedTextAtEveryLength) {
  for (const auto& s : {""s, "a"s, "caf\xc3\xa9"s, "\xe2\x82\xac"s, "\xf0\x9f\x98\x80"s,
                        "\x00"s, "\x7f"s, "\xc2\x80"s, "\xdf\xbf"s, "\xe0\xa0\x80"s, "\xed\x9f\xbf"s,
                        "\xee\x80\x80"s, "\xef\xbf\xbf"s, "\xf0\x90\x80\x80"s, "\xf4\x8f\xbf\xbf"s}) {
    EXPECT_TRUE(soda::valid_utf8(s)) << soda::escape_utf8(s);
    EXPECT_EQ(soda::first_invalid_utf8(s), std::string_view::npos);
    EXPECT_EQ(soda::repair_utf8(s), s);
    EXPECT_EQ(soda::escape_utf8(s), s);
    EXPECT_EQ(soda::describe_invalid_utf8(s), "");
  }
}

TEST(Utf8, RefusesOverlongsSurrogatesStraysAndBeyondU10FFFF) {
  for (const auto& s : {"\x80"s, "\xbf"s, "\xc0\x80"s, "\xc1\xbf"s,       // stray, overlong 2-byte
                        "\xe0\x80\xaf"s, "\xe0\x9f\xbf"s,                  // overlong 3-byte
                        "\xed\xa0\x80"s, "\xed\xbf\xbf"s,                  // surrogates
                        "\xf0\x80\x80\xaf"s, "\xf0\x8f\xbf\xbf"s,          // overlong 4-byte
                        "\xf4\x90\x80\x80"s, "\xf5\x80\x80\x80"s, "\xff"s, "\xfe"s,
                        "\xc3"s, "\xe2\x82"s, "\xf0\x9f\x98"s}) {         // cut short
    EXPECT_FALSE(soda::valid_utf8(s)) << soda::escape_utf8(s);
    EXPECT_EQ(soda::first_invalid_utf8(s), 0u) << soda::escape_utf8(s);
    EXPECT_TRUE(soda::valid_utf8(soda::repair_utf8(s)));
    EXPECT_TRUE(soda::valid_utf8(soda::escape_utf8(s)));
  }
  EXPECT_EQ(soda::first_invalid_utf8("ab\xc3\xa9\xff"), 4u);
  EXPECT_EQ(soda::describe_invalid_utf8("ab\xc3\xa9\xff"), "byte 0xff at offset 4");
}

TEST(Utf8, RepairReplacesEachMaximalSubpartOnce) {
  // The Unicode Standard 15, table 3-8: 61 F1 80 80 E1 80 C2 62 80 63 80 BF 64
  // gives a, FFFD, FFFD, FFFD, b, FFFD, c, FFFD, FFFD, d.
  const std::string in = "\x61\xf1\x80\x80\xe1\x80\xc2\x62\x80\x63\x80\xbf\x64";
  EXPECT_EQ(soda::repair_utf8(in), "a" + fffd + fffd + fffd + "b" + fffd + "c" + fffd + fffd + "d");
  // A surrogate is three bad bytes (ED is fine only before 80..9F), so three FFFDs.
  EXPECT_EQ(soda::repair_utf8("\xed\xa0\x80"), fffd + fffd + fffd);
  // Latin-1 "café" (E9 then end): one FFFD.
  EXPECT_EQ(soda::repair_utf8("caf\xe9"), "caf" + fffd);
  EXPECT_EQ(soda::repair_utf8("caf\xe9!"), "caf" + fffd + "!");
}

TEST(Utf8, TruncateNeverSplitsACharacter) {
  const std::string s = "ab\xe2\x82\xac" "c";  // a b € c: 6 bytes
  EXPECT_EQ(soda::truncate_utf8(s, 10), s);
  EXPECT_EQ(soda::truncate_utf8(s, 6), s);
  EXPECT_EQ(soda::truncate_utf8(s, 5), "ab\xe2\x82\xac");
  EXPECT_EQ(soda::truncate_utf8(s, 4), "ab");
  EXPECT_EQ(soda::truncate_utf8(s, 3), "ab");
  EXPECT_EQ(soda::truncate_utf8(s, 2), "ab");
  EXPECT_EQ(soda::truncate_utf8(s, 0), "");
  // Every cut of a run of 4-byte characters is well-formed.
  std::string emoji;
  for (int i = 0; i < 20; ++i) emoji += "\xf0\x9f\x98\x80";
  for (std::size_t n = 0; n <= emoji.size(); ++n) {
    const auto cut = soda::truncate_utf8(emoji, n);
    EXPECT_TRUE(soda::valid_utf8(cut)) << n;
    EXPECT_EQ(cut.size(), n / 4 * 4) << n;
  }
  // Bad bytes count as one each and are kept as they are (repair is separate).
  EXPECT_EQ(soda::truncate_utf8("\xff\xff\xff", 2), "\xff\xff");
}

TEST(Utf8, EscapeShowsBadBytesAsHex) {
  EXPECT_EQ(soda::escape_utf8("a\xff" "b"), "a\\xffb");
  EXPECT_EQ(soda::escape_utf8("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(soda::escape_utf8("\xe2\x82"), "\\xe2\\x82");  // one cut-short character
  EXPECT_EQ(soda::escape_utf8("caf\xc3\xa9"), "caf\xc3\xa9");
}

// Every byte string of length 1 and 2 (and 3 from a sample): valid_utf8 agrees
// with a decoder written from the definition, and the repair is well-formed.
bool reference_valid(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (b < 0x80) {
      cp = b;
    } else if ((b & 0xe0) == 0xc0) {
      n = 1, cp = b & 0x1fu;
    } else if ((b & 0xf0) == 0xe0) {
      n = 2, cp = b & 0x0fu;
    } else if ((b & 0xf8) == 0xf0) {
      n = 3, cp = b & 0x07u;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3fu);
    }
    const std::uint32_t smallest[] = {0, 0x80, 0x800, 0x10000};
    if (cp < smallest[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n + 1;
  }
  return true;
}

TEST(Utf8, AgreesWithADecoderFromTheDefinition) {
  for (int a = 0; a < 256; ++a) {
    const std::string one(1, static_cast<char>(a));
    EXPECT_EQ(soda::valid_utf8(one), reference_valid(one)) << a;
    for (int b = 0; b < 256; ++b) {
      const std::string two{static_cast<char>(a), static_cast<char>(b)};
      ASSERT_EQ(soda::valid_utf8(two), reference_valid(two)) << a << " " << b;
      ASSERT_TRUE(soda::valid_utf8(soda::repair_utf8(two)));
      for (int c : {0x00, 0x7f, 0x80, 0x8f, 0x90, 0x9f, 0xa0, 0xbf, 0xc0, 0xff}) {
        const std::string three = two + static_cast<char>(c);
        ASSERT_EQ(soda::valid_utf8(three), reference_valid(three)) << a << " " << b << " " << c;
        for (int d : {0x80, 0xbf, 0x41}) {
          const std::string four = three + static_cast<char>(d);
          ASSERT_EQ(soda::valid_utf8(four), reference_valid(four));
          ASSERT_TRUE(soda::valid_utf8(soda::repair_utf8(four)));
        }
      }
    }
  }
}

}  // namespace
