#include "storage/database.hpp"

#include "storage/sql_functions.hpp"

#include <stdexcept>

#include <SQLiteCpp/Transaction.h>
#include <spdlog/spdlog.h>

namespace soda::server::storage {

int schema_version(SQLite::Database& db) { return db.execAndGet("PRAGMA user_version").getInt(); }

SQLite::Database open_database(const std::string& path, std::span<const migration> migrations) {
  try {
    SQLite::Database db(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE | SQLite::OPEN_FULLMUTEX,
                        5000);
    db.exec("PRAGMA journal_mode = WAL");
    db.exec("PRAGMA synchronous = NORMAL");  // WAL + NORMAL survives a process crash
    db.exec("PRAGMA foreign_keys = ON");
    register_sql_functions(db);  // migrations use them (0004_repair_names.sql)

    const int current = schema_version(db);
    const int newest = migrations.empty() ? 0 : migrations.back().version;
    if (current > newest) {
      throw std::runtime_error("the database " + path + " has schema version " +
                               std::to_string(current) + ", newer than this server's " +
                               std::to_string(newest));
    }
    for (const migration& m : migrations) {
      if (m.version <= current) continue;
      SQLite::Transaction txn(db, SQLite::TransactionBehavior::IMMEDIATE);
      db.exec(std::string(m.sql));
      db.exec("PRAGMA user_version = " + std::to_string(m.version));
      txn.commit();
      spdlog::info("database {}: applied migration {}", path, m.name);
    }
    return db;
  } catch (const SQLite::Exception& e) {
    throw std::runtime_error("cannot open the database " + path + ": " + e.what());
  }
}

}  // namespace soda::server::storage
