// libpq behind the seam (sql/connection.hpp): one PostgreSQL session.
//
// Statements go out with the extended protocol, so a value is never spliced
// into SQL text. Each session prepares the statements it runs (PQprepare once,
// then PQexecPrepared) and keeps the last `prepared_capacity` of them: the
// server parses and plans a statement once per session rather than at every
// run, which is most of what a short statement costs it. A statement is
// prepared per parameter signature (which are NULL, integer, double, text),
// since the types are fixed when it is prepared. Parameters: an integer is sent as int8 text, a
// double as float8 in its shortest round-trip text (bit-exact, also -0.0,
// infinities and NaN), a string as its bytes (binary format of whatever type
// the server infers, so TEXT and BYTEA columns both take it), NULL as NULL.
// Results come back as text and are converted by the column's type: int2,
// int4, int8, oid and bool (0/1) as int64; float4, float8 and numeric as
// double (the server sends shortest-exact digits since PostgreSQL 12); bytea
// decoded to its bytes; everything else as string.
//
// Errors are sql::error with the kind read from the SQLSTATE: 23505 unique,
// 23503 foreign key, any other 23xxx constraint (the schema's triggers raise
// 23000), and busy for what a retry of the whole transaction can cure: 40001
// serialization failure, 40P01 deadlock, 55P03 lock not available, 57P0x the
// server shutting down, class 08 and a lost connection.
//
// Unlike SQLite, PostgreSQL aborts the whole transaction at the first failed
// statement: after an sql::error inside a transaction, roll it back (the
// sql::transaction destructor does) rather than carrying on in it. A COMMIT of
// such a transaction throws here instead of quietly rolling back.
//
// Threading: one thread at a time, like every sql::connection.
#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>

#include "storage/sql/connection.hpp"

struct pg_conn;  // libpq's PGconn, kept out of the callers' includes

namespace soda::server::storage::sql {

class postgres_connection final : public connection {
 public:
  // Connects with a libpq URL or key=value string. Throws sql::error (busy
  // when the server cannot be reached, so a caller may retry) with libpq's reason.
  explicit postgres_connection(const std::string& url);
  ~postgres_connection() override;
  postgres_connection(const postgres_connection&) = delete;
  postgres_connection& operator=(const postgres_connection&) = delete;

  sql::dialect dialect() const override { return sql::dialect::postgresql; }
  result run(std::string_view statement, std::span<const value> params = {}) override;
  void run_script(std::string_view statements) override;
  void begin(transaction_mode mode) override;
  void commit() override;
  void rollback() override;

  // Connected and outside any transaction: fit to hand to the next user.
  bool idle() const;
  // For the notification listener (postgres_listener.hpp), which waits on
  // the socket itself.
  pg_conn* native() const { return conn_; }

  static constexpr std::size_t prepared_capacity = 128;

 private:
  // The server-side name of `key`'s prepared statement, preparing it first
  // (and deallocating the least recently used one when full).
  // `types` are libpq's Oids (unsigned int).
  const std::string& prepared(const std::string& key, const std::string& text, std::span<const unsigned> types);

  pg_conn* conn_ = nullptr;
  struct prepared_statement {
    std::string name;
    std::list<std::string>::iterator use;
  };
  std::unordered_map<std::string, prepared_statement> prepared_;
  std::list<std::string> recent_;  // keys, most recently used first
  std::uint64_t next_name_ = 0;
};

std::unique_ptr<connection> open_postgres(const std::string& url);

}  // namespace soda::server::storage::sql
