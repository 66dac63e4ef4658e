// UTF-8 well-formedness, as Unicode defines it (The Unicode Standard, table
// 3-7; RFC 3629): no overlong forms, no surrogates (U+D800..U+DFFF), nothing
// above U+10FFFF, no stray continuation bytes. NUL is a character like any
// other here; callers that refuse control characters do so themselves.
//
// Pure functions over bytes, for every edge where text comes in (the model
// loader, the server's paths, queries and bodies) and for text already stored.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace soda {

// Whether `text` is well-formed UTF-8.
bool valid_utf8(std::string_view text);

// The offset of the first byte that does not begin a well-formed character,
// or std::string_view::npos when `text` is well-formed.
std::size_t first_invalid_utf8(std::string_view text);

// `text` with each ill-formed sequence replaced by U+FFFD, one per maximal
// subpart (Unicode's recommended practice, as browsers and ICU do), so
// well-formed text comes back unchanged and the result is always well-formed.
std::string repair_utf8(std::string_view text);

// The longest prefix of `text` of at most `max_bytes` bytes that does not end
// inside a character. Ill-formed bytes count as one character each.
std::string_view truncate_utf8(std::string_view text, std::size_t max_bytes);

// `text` for a message: well-formed characters as they are, each byte of an
// ill-formed sequence as "\xNN". Always well-formed, and shows what was sent.
std::string escape_utf8(std::string_view text);

// "byte 0xff at offset 3": where `text` first goes wrong, for a message.
// Empty when `text` is well-formed.
std::string describe_invalid_utf8(std::string_view text);

}  // namespace soda
