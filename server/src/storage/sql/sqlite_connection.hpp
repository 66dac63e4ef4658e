// SQLite behind the seam (connection.hpp), through SQLiteCpp. One file, opened
// with WAL, synchronous=NORMAL, foreign keys on and a 5 s busy timeout, and
// the application functions of sql_functions.hpp registered before anything
// runs. Prepared statements are kept per text and reused, so a module that
// builds its SQL once pays SQLite's parse once.
//
// Errors: every SQLite error leaves as sql::error, its kind from the extended
// result code (busy or locked -> busy; unique or primary key; foreign key;
// any other constraint, a trigger's RAISE included -> constraint).
//
// Threading: one thread at a time (connection.hpp); storage::database keeps
// the one SQLite connection behind its mutex.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <unordered_map>

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Exception.h>
#include <SQLiteCpp/Statement.h>

#include "storage/sql/connection.hpp"

namespace soda::server::storage::sql {

class sqlite_connection final : public connection {
 public:
  // Throws sql::error with a plain sentence naming the file. A writer waits
  // up to `busy_timeout` for another connection's lock before `busy`.
  explicit sqlite_connection(const std::string& path,
                             std::chrono::milliseconds busy_timeout = std::chrono::seconds(5));

  sql::dialect dialect() const override { return sql::dialect::sqlite; }
  result run(std::string_view statement, std::span<const value> params = {}) override;
  void run_script(std::string_view statements) override;
  void begin(transaction_mode mode) override;
  void commit() override;
  void rollback() override;

 private:
  SQLite::Statement& prepared(std::string_view statement);

  SQLite::Database db_;
  std::unordered_map<std::string, std::unique_ptr<SQLite::Statement>> statements_;
};

std::unique_ptr<connection> open_sqlite(const std::string& path);

// The seam's error for a SQLite one.
error translate(const SQLite::Exception& e);
error_kind kind_of_sqlite_code(int extended_code);

}  // namespace soda::server::storage::sql
