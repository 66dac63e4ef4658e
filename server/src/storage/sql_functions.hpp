// Application functions registered on every connection before the migrations
// run, for SQL that must judge text (SQLite has no UTF-8 check of its own and
// stores whatever bytes it is given):
//   soda_utf8_valid(x)          1 when x (text or blob) is well-formed UTF-8, else 0; NULL stays NULL
//   soda_utf8_repair(x)         x as text with ill-formed sequences replaced by U+FFFD
//   soda_utf8_repair(x, bytes)  the same, cut to at most `bytes` bytes at a character boundary
// Other values (integers, reals) pass through unchanged. All are deterministic.
#pragma once

#include <SQLiteCpp/Database.h>

namespace soda::server::storage {

void register_sql_functions(SQLite::Database& db);

}  // namespace soda::server::storage
