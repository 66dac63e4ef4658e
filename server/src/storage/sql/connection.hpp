// The seam between storage's table modules and a database engine. A table
// module writes its SQL once, in the subset SQLite 3.40 and PostgreSQL 15 both
// speak:
// - `?` placeholders, bound in order (the PostgreSQL driver numbers them);
// - `RETURNING` instead of last_insert_rowid(), `ON CONFLICT` instead of
//   `INSERT OR ...`, integers 0/1 for booleans;
// - no engine functions for time: timestamps are UTC text
//   (`2026-12-17T10:43:18.123Z`, which sorts as time does) passed in as
//   parameters, so every node and every engine agrees on one clock format.
// Where the engines truly differ (a claim with `FOR UPDATE SKIP LOCKED`), the
// module asks `dialect()`.
//
// Values come back typed whatever the engine: integers of any width as
// int64, floating point as double (exact: PostgreSQL sends the shortest
// round-trip text), text as string, NULL as monostate.
//
// Threading: a connection is used by one thread at a time. Whoever owns
// connections (storage/database.hpp) hands them out one transaction at a time.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace soda::server::storage::sql {

enum class dialect { sqlite, postgresql };

using value = std::variant<std::monostate, std::int64_t, double, std::string>;

// What went wrong, as far as a caller can act on it. `busy` is worth a retry
// (SQLite busy or locked, PostgreSQL serialization failure, deadlock or a
// lock timeout); the HTTP layer answers it 503 with Retry-After.
enum class error_kind { unique_violation, foreign_key_violation, constraint, busy, other };

class error : public std::runtime_error {
 public:
  error(error_kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  error_kind kind() const { return kind_; }

 private:
  error_kind kind_;
};

// One row of a result, columns by index. A getter throws sql::error (other)
// when the column is NULL or of another type; the opt_ getters give nullopt
// for NULL.
class row {
 public:
  explicit row(std::vector<value> cells) : cells_(std::move(cells)) {}

  std::size_t size() const { return cells_.size(); }
  bool is_null(std::size_t i) const { return std::holds_alternative<std::monostate>(at(i)); }
  std::int64_t int64(std::size_t i) const { return get<std::int64_t>(i, "an integer"); }
  int int32(std::size_t i) const { return static_cast<int>(int64(i)); }
  double real(std::size_t i) const {
    // An integral value in a REAL column is still a number (SQLite stores 1.0 as 1).
    if (const auto* n = std::get_if<std::int64_t>(&at(i))) return static_cast<double>(*n);
    return get<double>(i, "a number");
  }
  const std::string& text(std::size_t i) const { return get<std::string>(i, "text"); }

  std::optional<std::int64_t> opt_int64(std::size_t i) const {
    return is_null(i) ? std::nullopt : std::optional(int64(i));
  }
  std::optional<int> opt_int32(std::size_t i) const {
    return is_null(i) ? std::nullopt : std::optional(int32(i));
  }
  std::optional<double> opt_real(std::size_t i) const {
    return is_null(i) ? std::nullopt : std::optional(real(i));
  }
  std::optional<std::string> opt_text(std::size_t i) const {
    return is_null(i) ? std::nullopt : std::optional(text(i));
  }

 private:
  const value& at(std::size_t i) const {
    if (i >= cells_.size()) throw error(error_kind::other, "no column " + std::to_string(i));
    return cells_[i];
  }
  template <class T>
  const T& get(std::size_t i, const char* what) const {
    const auto* v = std::get_if<T>(&at(i));
    if (!v) throw error(error_kind::other, "column " + std::to_string(i) + " is not " + what);
    return *v;
  }

  std::vector<value> cells_;
};

struct result {
  std::vector<row> rows;
  std::int64_t changes = 0;  // rows inserted, updated or deleted

  bool empty() const { return rows.empty(); }
  const row& front() const { return rows.front(); }
};

enum class transaction_mode {
  read,   // SQLite: BEGIN DEFERRED; PostgreSQL: BEGIN READ ONLY
  write,  // SQLite: BEGIN IMMEDIATE (takes the write lock now); PostgreSQL: BEGIN
};

class connection {
 public:
  virtual ~connection() = default;
  virtual sql::dialect dialect() const = 0;
  // One statement, its parameters bound to `?` in order. Throws sql::error.
  virtual result run(std::string_view statement, std::span<const value> params = {}) = 0;
  // Several statements, no parameters, no result (migrations).
  virtual void run_script(std::string_view statements) = 0;
  virtual void begin(transaction_mode mode) = 0;
  virtual void commit() = 0;
  virtual void rollback() = 0;  // never throws
};

// Rolls back unless committed, so an exception anywhere inside a unit of work
// leaves nothing half-written.
class transaction {
 public:
  transaction(connection& c, transaction_mode mode) : c_(c) { c_.begin(mode); }
  transaction(const transaction&) = delete;
  transaction& operator=(const transaction&) = delete;
  ~transaction() {
    if (!done_) c_.rollback();
  }

  void commit() {
    c_.commit();
    done_ = true;
  }
  connection& conn() { return c_; }
  sql::dialect dialect() const { return c_.dialect(); }
  result run(std::string_view statement, std::span<const value> params = {}) {
    return c_.run(statement, params);
  }
  result run(std::string_view statement, std::initializer_list<value> params) {
    return c_.run(statement, std::span<const value>(params.begin(), params.size()));
  }

 private:
  connection& c_;
  bool done_ = false;
};

}  // namespace soda::server::storage::sql
