#include "storage/sql/postgres_placeholders.hpp"

namespace soda::server::storage::sql {
namespace {

bool identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '$' || static_cast<unsigned char>(c) >= 0x80;
}

// The end of the quoted run that opens at `i` with `quote`; a doubled quote
// is the quote itself, and in an E'' string a backslash escapes the next byte.
std::size_t skip_quoted(std::string_view s, std::size_t i, char quote, bool backslashes) {
  for (++i; i < s.size(); ++i) {
    if (backslashes && s[i] == '\\') {
      ++i;
    } else if (s[i] == quote) {
      if (i + 1 < s.size() && s[i + 1] == quote) {
        ++i;
      } else {
        return i + 1;
      }
    }
  }
  return s.size();
}

std::size_t skip_block_comment(std::string_view s, std::size_t i) {
  int depth = 0;
  while (i < s.size()) {
    if (s.compare(i, 2, "/*") == 0) {
      ++depth;
      i += 2;
    } else if (s.compare(i, 2, "*/") == 0) {
      i += 2;
      if (--depth == 0) return i;
    } else {
      ++i;
    }
  }
  return s.size();
}

// `$tag$` opening a dollar-quoted string at `i`, or npos when `$` starts
// something else (`$1`, or a `$` inside an identifier, checked by the caller).
std::size_t dollar_tag_length(std::string_view s, std::size_t i) {
  std::size_t j = i + 1;
  if (j < s.size() && s[j] >= '0' && s[j] <= '9') return std::string_view::npos;
  while (j < s.size() && s[j] != '$') {
    if (!identifier_char(s[j])) return std::string_view::npos;
    ++j;
  }
  return j < s.size() ? j + 1 - i : std::string_view::npos;
}

}  // namespace

numbered_statement number_placeholders(std::string_view s) {
  numbered_statement out;
  out.text.reserve(s.size() + 16);
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const bool after_identifier = i > 0 && identifier_char(s[i - 1]);
    std::size_t end = i + 1;
    if (c == '?') {
      out.text += '$';
      out.text += std::to_string(++out.parameters);
      ++i;
      continue;
    }
    if (c == '\'') {
      const bool e_string = i > 0 && (s[i - 1] == 'E' || s[i - 1] == 'e') &&
                            !(i > 1 && identifier_char(s[i - 2]));
      end = skip_quoted(s, i, '\'', e_string);
    } else if (c == '"') {
      end = skip_quoted(s, i, '"', false);
    } else if (c == '-' && s.compare(i, 2, "--") == 0) {
      end = s.find('\n', i);
      end = end == std::string_view::npos ? s.size() : end;
    } else if (c == '/' && s.compare(i, 2, "/*") == 0) {
      end = skip_block_comment(s, i);
    } else if (c == '$' && !after_identifier) {
      if (const std::size_t tag = dollar_tag_length(s, i); tag != std::string_view::npos) {
        const std::size_t close = s.find(s.substr(i, tag), i + tag);
        end = close == std::string_view::npos ? s.size() : close + tag;
      }
    }
    out.text.append(s.substr(i, end - i));
    i = end;
  }
  return out;
}

}  // namespace soda::server::storage::sql
