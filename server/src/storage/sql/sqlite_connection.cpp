#include "storage/sql/sqlite_connection.hpp"

#include <sqlite3.h>

#include "storage/sql_functions.hpp"

namespace soda::server::storage::sql {
namespace {

// Past this many distinct statements the cache starts over: modules build a
// bounded set of texts, so this only guards against a caller that does not.
constexpr std::size_t max_cached_statements = 256;

SQLite::Database open_file(const std::string& path, std::chrono::milliseconds busy_timeout) {
  try {
    return SQLite::Database(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE | SQLite::OPEN_FULLMUTEX,
                            static_cast<int>(busy_timeout.count()));
  } catch (const SQLite::Exception& e) {
    throw error(translate(e).kind(), "cannot open the database " + path + ": " + e.what());
  }
}

void bind(SQLite::Statement& q, int index, const value& v) {
  if (const auto* n = std::get_if<std::int64_t>(&v)) {
    q.bind(index, *n);
  } else if (const auto* d = std::get_if<double>(&v)) {
    q.bind(index, *d);
  } else if (const auto* s = std::get_if<std::string>(&v)) {
    q.bind(index, *s);
  } else {
    q.bind(index);
  }
}

value cell(SQLite::Statement& q, int index) {
  const auto c = q.getColumn(index);
  switch (c.getType()) {
    case SQLITE_INTEGER:
      return static_cast<std::int64_t>(c.getInt64());
    case SQLITE_FLOAT:
      return c.getDouble();
    case SQLITE_NULL:
      return std::monostate{};
    default:  // text, blob: the bytes as stored
      return c.getString();
  }
}

}  // namespace

error_kind kind_of_sqlite_code(int extended_code) {
  switch (extended_code) {
    case SQLITE_CONSTRAINT_UNIQUE:
    case SQLITE_CONSTRAINT_PRIMARYKEY:
      return error_kind::unique_violation;
    case SQLITE_CONSTRAINT_FOREIGNKEY:
      return error_kind::foreign_key_violation;
    default:
      break;
  }
  switch (extended_code & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return error_kind::busy;
    case SQLITE_CONSTRAINT:
      return error_kind::constraint;
    default:
      return error_kind::other;
  }
}

error translate(const SQLite::Exception& e) {
  const int code = e.getExtendedErrorCode() >= 0 ? e.getExtendedErrorCode() : e.getErrorCode();
  return error(kind_of_sqlite_code(code), e.what());
}

sqlite_connection::sqlite_connection(const std::string& path, std::chrono::milliseconds busy_timeout)
    : db_(open_file(path, busy_timeout)) {
  try {
    db_.exec("PRAGMA journal_mode = WAL");
    db_.exec("PRAGMA synchronous = NORMAL");  // WAL + NORMAL survives a process crash
    db_.exec("PRAGMA foreign_keys = ON");
    register_sql_functions(db_);  // migrations use them (0004_repair_names.sql)
  } catch (const SQLite::Exception& e) {
    throw error(translate(e).kind(), "cannot open the database " + path + ": " + e.what());
  }
}

SQLite::Statement& sqlite_connection::prepared(std::string_view statement) {
  std::string key(statement);
  if (auto it = statements_.find(key); it != statements_.end()) return *it->second;
  if (statements_.size() >= max_cached_statements) statements_.clear();
  auto q = std::make_unique<SQLite::Statement>(db_, key);
  return *statements_.emplace(std::move(key), std::move(q)).first->second;
}

result sqlite_connection::run(std::string_view statement, std::span<const value> params) {
  try {
    SQLite::Statement& q = prepared(statement);
    // Whatever the last use left (a throw mid-step), start clean.
    q.tryReset();
    q.clearBindings();
    for (std::size_t i = 0; i < params.size(); ++i) bind(q, static_cast<int>(i + 1), params[i]);
    result out;
    // A read leaves sqlite3_changes() at the last write's count: only a
    // statement that changed something reports it.
    const auto before = sqlite3_total_changes64(db_.getHandle());
    const int columns = q.getColumnCount();
    try {
      while (q.executeStep()) {
        std::vector<value> cells;
        cells.reserve(static_cast<std::size_t>(columns));
        for (int c = 0; c < columns; ++c) cells.push_back(cell(q, c));
        out.rows.emplace_back(std::move(cells));
      }
    } catch (...) {
      q.tryReset();
      throw;
    }
    const bool wrote = sqlite3_total_changes64(db_.getHandle()) != before;
    out.changes = wrote ? sqlite3_changes64(db_.getHandle()) : 0;
    q.tryReset();
    return out;
  } catch (const SQLite::Exception& e) {
    throw translate(e);
  }
}

void sqlite_connection::run_script(std::string_view statements) {
  try {
    db_.exec(std::string(statements));
  } catch (const SQLite::Exception& e) {
    throw translate(e);
  }
}

void sqlite_connection::begin(transaction_mode mode) {
  try {
    db_.exec(mode == transaction_mode::write ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
  } catch (const SQLite::Exception& e) {
    throw translate(e);
  }
}

void sqlite_connection::commit() {
  try {
    db_.exec("COMMIT");
  } catch (const SQLite::Exception& e) {
    throw translate(e);
  }
}

void sqlite_connection::rollback() {
  // Fails only when no transaction is open (SQLite rolled back already).
  sqlite3_exec(db_.getHandle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

std::unique_ptr<connection> open_sqlite(const std::string& path) {
  return std::make_unique<sqlite_connection>(path);
}

}  // namespace soda::server::storage::sql
