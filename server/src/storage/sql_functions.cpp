#include "storage/sql_functions.hpp"

#include <string>
#include <string_view>

#include <sqlite3.h>

#include "soda/utf8.hpp"

namespace soda::server::storage {
namespace {

bool is_text(sqlite3_value* v) {
  const int type = sqlite3_value_type(v);
  return type == SQLITE_TEXT || type == SQLITE_BLOB;
}

// The value's bytes exactly as stored: blob access never converts encodings.
std::string_view bytes_of(sqlite3_value* v) {
  const void* data = sqlite3_value_blob(v);
  const int size = sqlite3_value_bytes(v);
  if (data == nullptr || size <= 0) return {};
  return {static_cast<const char*>(data), static_cast<std::size_t>(size)};
}

void utf8_valid(sqlite3_context* ctx, int, sqlite3_value** argv) {
  if (!is_text(argv[0])) return sqlite3_result_value(ctx, argv[0]);
  sqlite3_result_int(ctx, valid_utf8(bytes_of(argv[0])) ? 1 : 0);
}

void utf8_repair(sqlite3_context* ctx, int argc, sqlite3_value** argv) {
  if (!is_text(argv[0])) return sqlite3_result_value(ctx, argv[0]);
  std::string text = repair_utf8(bytes_of(argv[0]));
  if (argc == 2 && sqlite3_value_type(argv[1]) == SQLITE_INTEGER) {
    const auto limit = sqlite3_value_int64(argv[1]);
    if (limit >= 0) text = std::string(truncate_utf8(text, static_cast<std::size_t>(limit)));
  }
  sqlite3_result_text64(ctx, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
}

}  // namespace

void register_sql_functions(SQLite::Database& db) {
  db.createFunction("soda_utf8_valid", 1, true, nullptr, utf8_valid);
  db.createFunction("soda_utf8_repair", 1, true, nullptr, utf8_repair);
  db.createFunction("soda_utf8_repair", 2, true, nullptr, utf8_repair);
}

}  // namespace soda::server::storage
