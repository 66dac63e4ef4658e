#include "storage/sql/postgres_connection.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>
#include <vector>

#include <libpq-fe.h>
#include <spdlog/spdlog.h>

#include "storage/sql/postgres_placeholders.hpp"

namespace soda::server::storage::sql {
namespace {

// Built-in type OIDs, fixed in PostgreSQL's catalog (pg_type.dat) since 7.x.
constexpr Oid bool_oid = 16, bytea_oid = 17, int8_oid = 20, int2_oid = 21, int4_oid = 23,
              oid_oid = 26, float4_oid = 700, float8_oid = 701, numeric_oid = 1700;

using result_ptr = std::unique_ptr<PGresult, decltype(&PQclear)>;

error_kind kind_of(std::string_view sqlstate, bool connection_lost) {
  if (connection_lost || sqlstate.starts_with("08") || sqlstate.starts_with("57P0")) {
    return error_kind::busy;
  }
  if (sqlstate == "23505") return error_kind::unique_violation;
  if (sqlstate == "23503") return error_kind::foreign_key_violation;
  if (sqlstate.starts_with("23")) return error_kind::constraint;
  if (sqlstate == "40001" || sqlstate == "40P01" || sqlstate == "55P03") return error_kind::busy;
  return error_kind::other;
}

[[noreturn]] void fail(PGconn* conn, const PGresult* res) {
  const char* state = res ? PQresultErrorField(res, PG_DIAG_SQLSTATE) : nullptr;
  const char* primary = res ? PQresultErrorField(res, PG_DIAG_MESSAGE_PRIMARY) : nullptr;
  const char* detail = res ? PQresultErrorField(res, PG_DIAG_MESSAGE_DETAIL) : nullptr;
  std::string message = "PostgreSQL: ";
  if (primary) {
    message += primary;
    if (detail) message += std::string(" (") + detail + ")";
  } else {
    std::string reason = PQerrorMessage(conn);
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
    message += reason.empty() ? "the statement failed" : reason;
  }
  if (state) message += std::string(" [SQLSTATE ") + state + "]";
  throw error(kind_of(state ? state : "", PQstatus(conn) != CONNECTION_OK), message);
}

result_ptr checked(PGconn* conn, PGresult* raw) {
  result_ptr res(raw, &PQclear);
  const ExecStatusType status = res ? PQresultStatus(res.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail(conn, res.get());
  return res;
}

std::string format_double(double d) {
  if (std::isnan(d)) return "NaN";
  if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, d);
  return std::string(buffer, end);
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// bytea's text output is `\x` and two hex digits a byte (bytea_output = hex,
// which the connection sets).
std::string decode_bytea(std::string_view text) {
  if (!text.starts_with("\\x") || text.size() % 2 != 0) {
    throw error(error_kind::other, "PostgreSQL sent bytea in an unexpected format");
  }
  std::string bytes;
  bytes.reserve(text.size() / 2 - 1);
  for (std::size_t i = 2; i < text.size(); i += 2) {
    const int hi = hex_digit(text[i]), lo = hex_digit(text[i + 1]);
    if (hi < 0 || lo < 0) throw error(error_kind::other, "PostgreSQL sent a bad bytea digit");
    bytes += static_cast<char>(hi * 16 + lo);
  }
  return bytes;
}

template <class T>
T parse_number(std::string_view text, const char* what) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw error(error_kind::other, std::string("PostgreSQL sent ") + what + " this server cannot read: " +
                                       std::string(text));
  }
  return v;
}

value convert(Oid type, std::string_view text) {
  switch (type) {
    case bool_oid:
      return std::int64_t{text == "t" ? 1 : 0};
    case int2_oid:
    case int4_oid:
    case int8_oid:
    case oid_oid:
      return parse_number<std::int64_t>(text, "an integer");
    case float4_oid:
    case float8_oid:
    case numeric_oid:
      // from_chars reads "Infinity", "-Infinity" and "NaN" too.
      return parse_number<double>(text, "a number");
    case bytea_oid:
      return decode_bytea(text);
    default:
      return std::string(text);
  }
}

void log_notice(void*, const char* message) {
  std::string_view m(message);
  while (!m.empty() && m.back() == '\n') m.remove_suffix(1);
  spdlog::debug("{}", m);
}

}  // namespace

postgres_connection::postgres_connection(const std::string& url) : conn_(PQconnectdb(url.c_str())) {
  if (!conn_) throw error(error_kind::other, "PostgreSQL: out of memory connecting");
  if (PQstatus(conn_) != CONNECTION_OK) {
    std::string reason = PQerrorMessage(conn_);
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
    PQfinish(conn_);
    conn_ = nullptr;
    throw error(error_kind::busy, "cannot connect to PostgreSQL: " + reason);
  }
  PQsetNoticeProcessor(conn_, &log_notice, nullptr);
  // The text formats this driver reads, whatever the server's defaults are.
  checked(conn_, PQexec(conn_,
                        "SET client_encoding = 'UTF8'; SET bytea_output = 'hex'; "
                        "SET extra_float_digits = 1; SET TimeZone = 'UTC'"));
}

postgres_connection::~postgres_connection() {
  if (conn_) PQfinish(conn_);
}

bool postgres_connection::idle() const {
  return PQstatus(conn_) == CONNECTION_OK && PQtransactionStatus(conn_) == PQTRANS_IDLE;
}

result postgres_connection::run(std::string_view statement, std::span<const value> params) {
  const numbered_statement numbered = number_placeholders(statement);
  if (numbered.parameters != params.size()) {
    throw error(error_kind::other, "the statement has " + std::to_string(numbered.parameters) +
                                       " placeholders but " + std::to_string(params.size()) +
                                       " parameters were given");
  }
  const std::size_t n = params.size();
  std::vector<Oid> types(n, 0);
  std::vector<std::string> texts(n);
  std::vector<const char*> values(n, nullptr);
  std::vector<int> lengths(n, 0), formats(n, 0);
  // The statement and its parameter signature: one prepared statement each.
  std::string key = numbered.text;
  key.push_back('\0');
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto* v = std::get_if<std::int64_t>(&params[i])) {
      types[i] = int8_oid;
      texts[i] = std::to_string(*v);
      values[i] = texts[i].c_str();
      key.push_back('i');
    } else if (const auto* d = std::get_if<double>(&params[i])) {
      types[i] = float8_oid;
      texts[i] = format_double(*d);
      values[i] = texts[i].c_str();
      key.push_back('d');
    } else if (const auto* s = std::get_if<std::string>(&params[i])) {
      values[i] = s->data();
      lengths[i] = static_cast<int>(s->size());
      formats[i] = 1;
      key.push_back('s');
    } else {
      key.push_back('n');
    }
  }
  const auto& name = prepared(key, numbered.text, types);
  result_ptr res = checked(conn_, PQexecPrepared(conn_, name.c_str(), static_cast<int>(n), values.data(),
                                                 lengths.data(), formats.data(), 0));
  result out;
  const int rows = PQntuples(res.get()), columns = PQnfields(res.get());
  std::vector<Oid> column_types(static_cast<std::size_t>(columns));
  for (int c = 0; c < columns; ++c) column_types[static_cast<std::size_t>(c)] = PQftype(res.get(), c);
  out.rows.reserve(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    std::vector<value> cells;
    cells.reserve(static_cast<std::size_t>(columns));
    for (int c = 0; c < columns; ++c) {
      if (PQgetisnull(res.get(), r, c)) {
        cells.emplace_back(std::monostate{});
      } else {
        cells.push_back(convert(column_types[static_cast<std::size_t>(c)],
                                std::string_view(PQgetvalue(res.get(), r, c),
                                                 static_cast<std::size_t>(PQgetlength(res.get(), r, c)))));
      }
    }
    out.rows.emplace_back(std::move(cells));
  }
  const char* tuples = PQcmdTuples(res.get());
  if (tuples && *tuples) out.changes = parse_number<std::int64_t>(tuples, "a row count");
  return out;
}

const std::string& postgres_connection::prepared(const std::string& key, const std::string& text,
                                                 std::span<const Oid> types) {
  if (auto it = prepared_.find(key); it != prepared_.end()) {
    recent_.splice(recent_.begin(), recent_, it->second.use);
    return it->second.name;
  }
  if (prepared_.size() >= prepared_capacity) {
    const auto oldest = prepared_.find(recent_.back());
    checked(conn_, PQexec(conn_, ("DEALLOCATE " + oldest->second.name).c_str()));
    prepared_.erase(oldest);
    recent_.pop_back();
  }
  std::string name = "soda_" + std::to_string(next_name_++);
  checked(conn_, PQprepare(conn_, name.c_str(), text.c_str(), static_cast<int>(types.size()), types.data()));
  recent_.push_front(key);
  return prepared_.emplace(key, prepared_statement{std::move(name), recent_.begin()}).first->second.name;
}

void postgres_connection::run_script(std::string_view statements) {
  checked(conn_, PQexec(conn_, std::string(statements).c_str()));
}

void postgres_connection::begin(transaction_mode mode) {
  checked(conn_, PQexec(conn_, mode == transaction_mode::read ? "BEGIN READ ONLY" : "BEGIN"));
}

void postgres_connection::commit() {
  result_ptr res = checked(conn_, PQexec(conn_, "COMMIT"));
  // A transaction that had failed ends with "ROLLBACK" and no error.
  if (std::strcmp(PQcmdStatus(res.get()), "ROLLBACK") == 0) {
    throw error(error_kind::other,
                "PostgreSQL rolled the transaction back: a statement in it had failed");
  }
}

void postgres_connection::rollback() {
  if (PQstatus(conn_) != CONNECTION_OK) return;
  PQclear(PQexec(conn_, "ROLLBACK"));
}

std::unique_ptr<connection> open_postgres(const std::string& url) {
  return std::make_unique<postgres_connection>(url);
}

}  // namespace soda::server::storage::sql
