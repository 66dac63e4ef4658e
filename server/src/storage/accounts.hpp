// The accounts table: names and the SHA-256 of their tokens. Reads and writes
// only, each on the caller's transaction. A name is taken once (unique key).
#pragma once

#include <optional>
#include <string>

#include "storage/records.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage::accounts {

// Nothing when the name is taken. `token_hash` is 32 raw bytes.
std::optional<account> create(sql::transaction& t, const std::string& name, const std::string& token_hash);
std::optional<account> by_token(sql::transaction& t, const std::string& token_hash);
std::optional<account> by_name(sql::transaction& t, const std::string& name);
// Holds the account's row until the transaction ends, so a limit counted over
// its rows (uploads, queued bouts) and the insert it allows are one step
// (PostgreSQL: FOR UPDATE; SQLite's write transactions already run one at a time).
void lock(sql::transaction& t, row_id account_id);

}  // namespace soda::server::storage::accounts
