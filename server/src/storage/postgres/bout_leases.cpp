#include "storage/postgres/bout_leases.hpp"

namespace soda::server::storage::postgres {

std::optional<claimed_bout> claim_bout(sql::transaction& txn, const std::string& holder,
                                       const std::string& now, const std::string& deadline) {
  // The subquery picks one row (the queue's order, bouts_queue's index);
  // PostgreSQL locks it and skips rows other claims hold.
  const char* statement =
      txn.dialect() == sql::dialect::postgresql
          ? "UPDATE bouts SET status = 'running', attempts = attempts + 1, started = ?, "
            "lease_holder = ?, lease_deadline = ? WHERE id = (SELECT id FROM bouts "
            "WHERE status = 'queued' ORDER BY priority, id LIMIT 1 FOR UPDATE SKIP LOCKED) "
            "RETURNING id, attempts"
          : "UPDATE bouts SET status = 'running', attempts = attempts + 1, started = ?, "
            "lease_holder = ?, lease_deadline = ? WHERE id = (SELECT id FROM bouts "
            "WHERE status = 'queued' ORDER BY priority, id LIMIT 1) "
            "RETURNING id, attempts";
  const sql::result r = txn.run(statement, {now, holder, deadline});
  if (r.empty()) return std::nullopt;
  return claimed_bout{r.front().int64(0), r.front().int64(1)};
}

bool renew_lease(sql::transaction& txn, std::int64_t bout_id, const std::string& holder,
                 const std::string& deadline) {
  return txn.run("UPDATE bouts SET lease_deadline = ? "
                 "WHERE id = ? AND status = 'running' AND lease_holder = ?",
                 {deadline, bout_id, holder})
             .changes == 1;
}

bool complete_bout(sql::transaction& txn, std::int64_t bout_id, const std::string& holder,
                   const std::string& now, const bout_result& r) {
  return txn.run("UPDATE bouts SET status = 'done', finished = ?, engine_version = ?, score = ?, "
                 "winner = ?, frames = ?, trajectory_hash = ?, lease_holder = NULL, "
                 "lease_deadline = NULL WHERE id = ? AND status = 'running' AND lease_holder = ?",
                 {now, r.engine_version, r.score, r.winner, r.frames, r.trajectory_hash, bout_id,
                  holder})
             .changes == 1;
}

std::int64_t requeue_expired(sql::transaction& txn, const std::string& now) {
  return txn.run("UPDATE bouts SET status = 'queued', started = NULL, lease_holder = NULL, "
                 "lease_deadline = NULL WHERE status = 'running' AND lease_deadline < ?",
                 {now})
      .changes;
}

}  // namespace soda::server::storage::postgres
