// The work queue's lease statements (issue 16, phase 2), over the SQL seam:
// a worker claims the next queued bout with a lease (holder and deadline),
// renews the deadline while it plays, and its result is accepted only while it
// still holds the lease; a bout whose lease ran out goes back to the queue.
// On PostgreSQL the claim skips rows another worker has locked (`FOR UPDATE
// SKIP LOCKED`), so concurrent claims never wait on, or get, the same bout; on
// SQLite the write transaction (BEGIN IMMEDIATE) already serialises them.
//
// Times are the seam's UTC text, passed in; `holder` names one worker on one
// node (e.g. "host:pid:worker") and must be unique across the fleet.
// Each call runs inside the caller's write transaction. Storage's bouts
// module takes these over when the roles land; the statements are the contract.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "storage/sql/connection.hpp"

namespace soda::server::storage::postgres {

struct claimed_bout {
  std::int64_t id = 0;
  std::int64_t attempts = 0;  // claims so far, this one included
};

std::optional<claimed_bout> claim_bout(sql::transaction& txn, const std::string& holder,
                                       const std::string& now, const std::string& deadline);

// False when the lease is no longer `holder`'s (expired and requeued, or
// taken by another worker since): the worker stops playing it.
bool renew_lease(sql::transaction& txn, std::int64_t bout_id, const std::string& holder,
                 const std::string& deadline);

struct bout_result {
  std::string engine_version;
  std::int64_t score = 0;
  std::string winner;  // left, right or draw
  std::int64_t frames = 0;
  std::string trajectory_hash;
};

// Stores the result if `holder` still holds the lease; false (nothing
// written) otherwise, so a late worker can never overwrite anything.
bool complete_bout(sql::transaction& txn, std::int64_t bout_id, const std::string& holder,
                   const std::string& now, const bout_result& r);

// Puts every running bout whose lease ended before `now` back in the queue;
// returns how many.
std::int64_t requeue_expired(sql::transaction& txn, const std::string& now);

}  // namespace soda::server::storage::postgres
