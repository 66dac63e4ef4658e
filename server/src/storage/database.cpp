#include "storage/database.hpp"

#include <algorithm>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "storage/postgres/migrations.hpp"
#include "storage/sql/postgres_connection.hpp"
#include "storage/sql/sqlite_connection.hpp"

namespace soda::server::storage {
namespace {

bool is_postgres_url(const std::string& s) {
  return s.starts_with("postgresql://") || s.starts_with("postgres://");
}

// The URL as a log line or an error may show it: without a password.
std::string redacted(const std::string& url) {
  const auto scheme_end = url.find("://");
  const auto at = url.find('@');
  if (scheme_end == std::string::npos || at == std::string::npos) return url;
  const auto colon = url.find(':', scheme_end + 3);
  if (colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon) + ":***" + url.substr(at);
}

std::unique_ptr<database> open_postgres_database(const std::string& url, std::size_t connections) {
  const std::string label = redacted(url);
  try {
    std::vector<std::unique_ptr<sql::connection>> pool;
    pool.push_back(sql::open_postgres(url));
    const int version = postgres::migrate(*pool.front());
    for (std::size_t i = 1; i < connections; ++i) pool.push_back(sql::open_postgres(url));
    spdlog::info("database {}: PostgreSQL, schema version {}, {} connections", label, version,
                 pool.size());
    auto db = std::make_unique<database>(std::move(pool));
    db->set_session_opener([url] { return sql::open_postgres(url); });
    return db;
  } catch (const sql::error& e) {
    throw std::runtime_error("cannot open the PostgreSQL database " + label + ": " + e.what());
  }
}

}  // namespace

int sqlite_schema_version(sql::connection& c) {
  return c.run("PRAGMA user_version").front().int32(0);
}

void migrate_sqlite(sql::connection& c, std::span<const migration> migrations,
                    const std::string& label) {
  const int current = sqlite_schema_version(c);
  const int newest = migrations.empty() ? 0 : migrations.back().version;
  if (current > newest) {
    throw std::runtime_error("the database " + label + " has schema version " +
                             std::to_string(current) + ", newer than this server's " +
                             std::to_string(newest));
  }
  for (const migration& m : migrations) {
    if (m.version <= current) continue;
    sql::transaction t(c, sql::transaction_mode::write);
    c.run_script(m.sql);
    c.run_script("PRAGMA user_version = " + std::to_string(m.version));
    t.commit();
    spdlog::info("database {}: applied migration {}", label, m.name);
  }
}

std::unique_ptr<database> database::open(const std::string& path_or_url,
                                         std::span<const migration> migrations,
                                         open_options options) {
  if (is_postgres_url(path_or_url)) {
    return open_postgres_database(path_or_url, std::max<std::size_t>(1, options.postgres_connections));
  }
  try {
    auto c = sql::open_sqlite(path_or_url);
    migrate_sqlite(*c, migrations, path_or_url);
    std::vector<std::unique_ptr<sql::connection>> one;
    one.push_back(std::move(c));
    return std::make_unique<database>(std::move(one));
  } catch (const sql::error& e) {
    const std::string what = e.what();
    if (what.starts_with("cannot open")) throw std::runtime_error(what);
    throw std::runtime_error("cannot open the database " + path_or_url + ": " + what);
  }
}

database::database(std::vector<std::unique_ptr<sql::connection>> connections)
    : idle_(std::move(connections)) {
  if (idle_.empty()) throw std::invalid_argument("a database needs at least one connection");
  dialect_ = idle_.front()->dialect();
}

database::lease::lease(database& db) : db_(db) {
  std::unique_lock lock(db_.mutex_);
  db_.free_.wait(lock, [&] { return !db_.idle_.empty(); });
  c_ = std::move(db_.idle_.back());
  db_.idle_.pop_back();
}

database::lease::~lease() {
  {
    std::scoped_lock lock(db_.mutex_);
    db_.idle_.push_back(std::move(c_));
  }
  db_.free_.notify_one();
}

int database::schema_version() {
  lease l(*this);
  if (dialect_ == sql::dialect::postgresql) return postgres::schema_version(l.conn());
  return sqlite_schema_version(l.conn());
}

void database::set_synchronous_full(bool full) {
  if (dialect_ != sql::dialect::sqlite) return;
  lease l(*this);
  l.conn().run_script(full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
}

void database::set_busy_timeout(std::chrono::milliseconds timeout) {
  if (dialect_ != sql::dialect::sqlite) return;
  lease l(*this);
  l.conn().run_script("PRAGMA busy_timeout = " + std::to_string(timeout.count()));
}

}  // namespace soda::server::storage
