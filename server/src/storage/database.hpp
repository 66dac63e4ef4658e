// The database a server runs on: its connections, its schema, and one
// connection lent per unit of work.
//
// open() takes a SQLite path (the default) or a `postgresql://` URL, opens the
// connections and brings the schema up to date. SQLite: one connection, so
// units of work run one at a time, which SQLite does to writers anyway;
// migrations/NNNN_*.sql each run in a transaction with the `PRAGMA
// user_version` that records them, so a crash leaves the file at a whole
// version, and a file from a newer server is refused rather than guessed at.
// PostgreSQL: `postgres_connections` sessions, opened at once so a wrong URL
// fails at start-up, and migrations/postgresql/ (postgres/migrations.hpp),
// which several nodes starting together apply once.
//
// read() and write() run a function on an sql::transaction and commit when it
// returns; a throw rolls back, so a unit of work is all or nothing. Safe to
// call from any thread: a caller waits for a free connection.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "storage/migrations.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage {

struct open_options {
  std::size_t postgres_connections = 8;  // --db-connections; SQLite always has one
};

class database {
 public:
  // Throws std::runtime_error with a plain sentence when the database cannot
  // be opened or its schema is newer than this server's. `migrations` are
  // SQLite's; PostgreSQL has its own list.
  static std::unique_ptr<database> open(const std::string& path_or_url,
                                        std::span<const migration> migrations = embedded_migrations(),
                                        open_options options = {});

  // The connections to lend, all of one engine; open() builds them.
  explicit database(std::vector<std::unique_ptr<sql::connection>> connections);
  database(const database&) = delete;
  database& operator=(const database&) = delete;

  sql::dialect dialect() const { return dialect_; }
  // Whether other processes may use this database at once (PostgreSQL), so
  // that what one process leaves running may be another's (bouts.hpp, leases).
  bool shared() const { return dialect_ != sql::dialect::sqlite; }
  // A session of its own, outside the pool, for what lives as long as a
  // session does (node_lock.hpp); nothing on SQLite, whose one process holds
  // everything already.
  std::unique_ptr<sql::connection> open_session() const { return open_session_ ? open_session_() : nullptr; }
  void set_session_opener(std::function<std::unique_ptr<sql::connection>()> opener) {
    open_session_ = std::move(opener);
  }

  template <class F, class... A>
  auto read(F&& f, A&&... args) {
    return run(sql::transaction_mode::read, std::forward<F>(f), std::forward<A>(args)...);
  }
  template <class F, class... A>
  auto write(F&& f, A&&... args) {
    return run(sql::transaction_mode::write, std::forward<F>(f), std::forward<A>(args)...);
  }

  int schema_version();
  // SQLite: synchronous=FULL (an fsync per commit) instead of NORMAL
  // (docs/server.md). Nothing on an engine without the setting.
  void set_synchronous_full(bool full);
  // SQLite: how long a statement waits for another connection's lock before
  // `busy` (--busy-timeout). Nothing on an engine without the setting.
  void set_busy_timeout(std::chrono::milliseconds timeout);

 private:
  // A connection out of the pool until the lease ends.
  class lease {
   public:
    explicit lease(database& db);
    lease(const lease&) = delete;
    lease& operator=(const lease&) = delete;
    ~lease();
    sql::connection& conn() { return *c_; }

   private:
    database& db_;
    std::unique_ptr<sql::connection> c_;
  };

  template <class F, class... A>
  auto run(sql::transaction_mode mode, F&& f, A&&... args) {
    lease l(*this);
    sql::transaction t(l.conn(), mode);
    if constexpr (std::is_void_v<std::invoke_result_t<F, sql::transaction&, A...>>) {
      std::invoke(std::forward<F>(f), t, std::forward<A>(args)...);
      t.commit();
    } else {
      auto out = std::invoke(std::forward<F>(f), t, std::forward<A>(args)...);
      t.commit();
      return out;
    }
  }

  std::mutex mutex_;
  std::condition_variable free_;
  std::vector<std::unique_ptr<sql::connection>> idle_;
  sql::dialect dialect_;
  std::function<std::unique_ptr<sql::connection>()> open_session_;
};

// SQLite's migrations on one connection (user_version, one transaction each).
void migrate_sqlite(sql::connection& c, std::span<const migration> migrations,
                    const std::string& label);
int sqlite_schema_version(sql::connection& c);

}  // namespace soda::server::storage
