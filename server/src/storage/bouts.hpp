// The bouts table, which doubles as the work queue (queued -> running ->
// done | failed). Reads and writes only, each on the caller's transaction.
// Invariants it keeps:
// - one function, insert(), writes a bout row, whatever asked for it;
// - a result is written once: finish() and fail() change only a running bout
//   (and the schema's trigger refuses to change a finished one);
// - claim_next() takes the next queued bout by priority then id, with a lease:
//   the holder (one process, unique across the fleet) and a deadline that the
//   holder renews while it plays. finish() and fail() are accepted only from
//   the holder, so a worker whose lease ran out (and whose bout another worker
//   took) can never overwrite anything. Lease columns are NULL outside
//   'running'. A bout whose lease ended is abandoned: requeued, or failed if
//   it keeps being abandoned.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "storage/records.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage {

// Bout priorities: lower is claimed first.
inline constexpr int priority_league = 0;
inline constexpr int priority_placement = 1;
inline constexpr int priority_challenge = 2;
inline constexpr int priority_ladder = 3;

// Who plays a running bout, and until when it is theirs without a renewal
// (stored UTC text).
struct lease {
  std::string holder;
  std::string deadline;
};

// A bout row to write: what is asked for, and where it belongs.
struct new_bout {
  new_bout() = default;
  new_bout(bout_spec s, int p) : spec(std::move(s)), priority(p) {}

  bout_spec spec;
  int priority = priority_challenge;
  std::optional<row_id> match_id;  // with leg, a ladder or placement match's
  std::optional<int> leg;
};

}  // namespace soda::server::storage

namespace soda::server::storage::bouts {

row_id insert(sql::transaction& t, const new_bout& b, const std::string& now);
// insert() only while the requester has fewer than `max_queued` bouts queued
// or running (no requester: always). Nothing when the limit is reached.
std::optional<row_id> insert_within(sql::transaction& t, const new_bout& b, int max_queued,
                                    const std::string& now);

std::optional<bout_record> find(sql::transaction& t, row_id id);
// Newest first; `offset` rows skipped.
std::vector<bout_record> list(sql::transaction& t, std::optional<row_id> model_id, int offset, int limit);
// Bouts queued or running that `account_id` asked for.
int active_of_requester(sql::transaction& t, row_id account_id);
int queue_depth(sql::transaction& t);

// The next queued bout by priority then id, now running; broadcast bouts only
// when `live_ok`. SQLite's write transaction serialises claims; PostgreSQL's
// form picks the row with FOR UPDATE SKIP LOCKED.
std::optional<bout_record> claim_next(sql::transaction& t, bool live_ok, const lease& l,
                                      const std::string& now);
// Moves the deadline of every bout `holder` plays; how many.
int renew_leases(sql::transaction& t, const std::string& holder, const std::string& deadline);
// Asks for a queued bout to be broadcast. False if it is no longer queued.
bool mark_live(sql::transaction& t, row_id id);
// A broadcast's start, from the holder of the running live bout: `now`, or
// the start it already has (a requeued broadcast resumes, it does not start
// over). Nothing when `holder` no longer holds it.
std::optional<std::string> start_broadcast(sql::transaction& t, row_id id, const std::string& holder,
                                           const std::string& now);
// Running bouts whose broadcast has started, by id; at most `limit`.
std::vector<bout_record> broadcasting(sql::transaction& t, int limit);
// The queued ladder or placement bout of the highest combined rating.
std::optional<bout_record> best_queued_for_tv(sql::transaction& t);

// A running bout's end, from its lease's holder. Nothing when the bout is
// not running or `holder` no longer holds it; else its match, if it has one.
struct ended {
  std::optional<row_id> match_id;
};
std::optional<ended> finish(sql::transaction& t, row_id id, const std::string& holder, const stored_result& r,
                            const std::string& engine_version, const std::string& now);
std::optional<ended> fail(sql::transaction& t, row_id id, const std::string& holder, const std::string& error,
                          const std::string& now);

// Done legs of a match as (leg, left's score).
std::vector<std::pair<int, int>> done_legs(sql::transaction& t, row_id match_id);
// Queued bouts failed with `error`: of one match; of the pending matches of a
// model; of the matches of booked pairings on another engine version (these
// also running ones).
// The first two return the bouts they failed, for their events.
std::vector<row_id> fail_queued_of_match(sql::transaction& t, row_id match_id, const std::string& error,
                                         const std::string& now);
std::vector<row_id> fail_queued_of_model_matches(sql::transaction& t, row_id model_id,
                                                 const std::string& error, const std::string& now);
int fail_active_of_stale_bookings(sql::transaction& t, const std::string& engine_version,
                                  const std::string& error, const std::string& now);

// Running bouts nobody plays any more: those whose lease ended before
// `before`, or every running bout when there is no `before` (a database only
// this process uses, at its start).
struct abandoned_bout {
  row_id id = 0;
  std::string holder;  // empty on rows from before leases
  int attempts = 0;
};
std::vector<abandoned_bout> abandoned(sql::transaction& t, const std::optional<std::string>& before,
                                      int min_attempts);
// Abandoned bouts back in the queue; how many.
int requeue_abandoned(sql::transaction& t, const std::optional<std::string>& before);
// The bouts `holder` plays back in the queue (a graceful stop); how many.
int release_leases(sql::transaction& t, const std::string& holder);

}  // namespace soda::server::storage::bouts
