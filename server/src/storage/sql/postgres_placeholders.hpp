// The seam's `?` placeholders numbered for PostgreSQL (`$1`, `$2`, ... in
// order). A `?` inside a string literal ('...', E'...' with backslash
// escapes, $tag$...$tag$), a quoted identifier ("...") or a comment (-- to the
// end of the line, /* ... */, which nest in PostgreSQL) is text, not a
// placeholder, and is left alone. Pure text work: no connection, no I/O.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace soda::server::storage::sql {

struct numbered_statement {
  std::string text;
  std::size_t parameters = 0;
};

numbered_statement number_placeholders(std::string_view statement);

}  // namespace soda::server::storage::sql
