#include "storage/accounts.hpp"

#include "storage/values.hpp"

namespace soda::server::storage::accounts {
namespace {

// The hash is a BLOB: SQLite takes the raw bytes bound as text and cast;
// PostgreSQL (bytea) takes them as hex.
std::string_view pick(const sql::transaction& t, std::string_view sqlite, std::string_view postgresql) {
  return t.dialect() == sql::dialect::sqlite ? sqlite : postgresql;
}
sql::value hash_value(const sql::transaction& t, const std::string& raw) {
  if (t.dialect() == sql::dialect::sqlite) return raw;
  static constexpr char digits[] = "0123456789abcdef";
  std::string hex;
  for (const unsigned char c : raw) {
    hex += digits[c >> 4];
    hex += digits[c & 15];
  }
  return hex;
}

std::optional<account> first(const sql::result& r) {
  if (r.empty()) return std::nullopt;
  const auto& row = r.front();
  return account{row.int64(0), row.text(1), row.text(2)};
}

}  // namespace

std::optional<account> create(sql::transaction& t, const std::string& name, const std::string& token_hash) {
  return first(t.run(pick(t,
                          "INSERT INTO accounts(name, token_hash) VALUES (?, CAST(? AS BLOB)) "
                          "ON CONFLICT(name) DO NOTHING RETURNING id, name, created",
                          "INSERT INTO accounts(name, token_hash) VALUES (?, decode(?, 'hex')) "
                          "ON CONFLICT(name) DO NOTHING RETURNING id, name, created"),
                     {name, hash_value(t, token_hash)}));
}

std::optional<account> by_token(sql::transaction& t, const std::string& token_hash) {
  return first(t.run(pick(t, "SELECT id, name, created FROM accounts WHERE token_hash = CAST(? AS BLOB)",
                          "SELECT id, name, created FROM accounts WHERE token_hash = decode(?, 'hex')"),
                     {hash_value(t, token_hash)}));
}

void lock(sql::transaction& t, row_id account_id) {
  if (t.dialect() == sql::dialect::postgresql) t.run("SELECT id FROM accounts WHERE id = ? FOR UPDATE", {account_id});
}

std::optional<account> by_name(sql::transaction& t, const std::string& name) {
  return first(t.run("SELECT id, name, created FROM accounts WHERE name = ?", {name}));
}

}  // namespace soda::server::storage::accounts
