#include "storage/postgres/migrations.hpp"

#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

namespace soda::server::storage::postgres {
namespace {

// Releases the advisory lock however migrate() leaves, so a pooled session
// never keeps it.
class migration_lock {
 public:
  explicit migration_lock(sql::connection& c) : c_(c) {
    c_.run("SELECT pg_advisory_lock(?)", key_);
  }
  ~migration_lock() {
    try {
      c_.run("SELECT pg_advisory_unlock(?)", key_);
    } catch (const sql::error& e) {
      spdlog::warn("could not release the migration lock: {}", e.what());
    }
  }
  migration_lock(const migration_lock&) = delete;
  migration_lock& operator=(const migration_lock&) = delete;

 private:
  sql::connection& c_;
  const sql::value key_[1] = {migration_lock_key};
};

}  // namespace

int schema_version(sql::connection& c) {
  // Two statements: PostgreSQL resolves every table a statement names before it runs.
  if (c.run("SELECT to_regclass('schema_migrations') IS NULL").front().int64(0)) return 0;
  return c.run("SELECT coalesce(max(version), 0) FROM schema_migrations").front().int32(0);
}

int migrate(sql::connection& c, std::span<const migration> migrations) {
  const migration_lock lock(c);
  c.run_script(
      "CREATE TABLE IF NOT EXISTS schema_migrations ("
      " version BIGINT PRIMARY KEY,"
      " name TEXT NOT NULL,"
      " applied TEXT NOT NULL"
      "  DEFAULT to_char(statement_timestamp() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"'))");
  int current = schema_version(c);
  const int newest = migrations.empty() ? 0 : migrations.back().version;
  if (current > newest) {
    throw std::runtime_error("the PostgreSQL database has schema version " + std::to_string(current) +
                             ", newer than this server's " + std::to_string(newest));
  }
  for (const migration& m : migrations) {
    if (m.version <= current) continue;
    sql::transaction txn(c, sql::transaction_mode::write);
    c.run_script(m.sql);
    txn.run("INSERT INTO schema_migrations(version, name) VALUES (?, ?)",
            {std::int64_t{m.version}, std::string(m.name)});
    txn.commit();
    current = m.version;
    spdlog::info("PostgreSQL: applied migration {}", m.name);
  }
  return current;
}

}  // namespace soda::server::storage::postgres
