// The store's side of the work budgets (docs/server.md, "Limits and budgets"):
// the per-account challenge limit, checked where the row is written, and the
// bouts that keep crashing the server; and the durability setting.
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include "storage/bout_rows.hpp"
#include "storage/store.hpp"

namespace soda::server::storage {

std::optional<row_id> store::enqueue_challenge(const bout_spec& s, int max_queued) {
  std::scoped_lock lock(mutex_);
  SQLite::Transaction txn(db_, SQLite::TransactionBehavior::IMMEDIATE);
  SQLite::Statement q(
      db_,
      "INSERT INTO bouts(kind, priority, left_id, right_id, ruleset, seconds, left_dir, right_dir, "
      "requested_by, live) SELECT ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10 "
      "WHERE ?9 IS NULL OR (SELECT count(*) FROM bouts WHERE requested_by = ?9 "
      "AND status IN ('queued', 'running')) < ?11");
  bind_bout_spec(q, s, priority_challenge);
  q.bind(11, max_queued);
  if (q.exec() == 0) return std::nullopt;
  const row_id id = db_.getLastInsertRowid();
  txn.commit();
  return id;
}

std::vector<row_id> store::fail_crashed_bouts(int max_attempts) {
  std::vector<row_id> ids;
  {
    std::scoped_lock lock(mutex_);
    SQLite::Statement q(db_, "SELECT id FROM bouts WHERE status = 'running' AND attempts >= ?");
    q.bind(1, max_attempts);
    while (q.executeStep()) ids.push_back(q.getColumn(0).getInt64());
  }
  // fail_bout voids the bout's match as any failure does.
  const auto reason = "crashed the server " + std::to_string(max_attempts) +
                      (max_attempts == 1 ? " time" : " times");
  for (const auto id : ids) fail_bout(id, reason);
  return ids;
}

void store::set_synchronous_full(bool full) {
  std::scoped_lock lock(mutex_);
  db_.exec(full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
}

void store::set_busy_timeout(std::chrono::milliseconds timeout) {
  std::scoped_lock lock(mutex_);
  db_.setBusyTimeout(static_cast<int>(timeout.count()));
}

}  // namespace soda::server::storage
