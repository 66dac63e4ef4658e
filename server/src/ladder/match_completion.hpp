// What a bout's end, a model's retirement or an engine upgrade means for the
// ladder's matches and pairings (docs/ladder.md), each as one unit of work on
// a transaction from the database, through storage's bout and pairing tables.
//
// Invariants:
// - a bout's result is written once (only a running bout is finished or
//   failed; a trigger refuses to change a finished one);
// - finishing the second bout of a match, the match's outcome and its
//   pairing's fact commit in the same transaction as the bout's result; a
//   pairing is played at most once (its unique key; a settled pairing never
//   changes); ratings are refitted afterwards (ladder_service);
// - a failed leg voids its match, cancels the other leg and gives the pairing
//   another attempt up to the limit; retiring a model voids its pending
//   matches the same way.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ladder/ladder_settings.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::ladder {

struct finish_outcome {
  std::optional<storage::row_id> match_completed;  // the match whose second bout this was
};

// On the caller's transaction, with its `now` (stored form). finish_bout and
// fail_bout change a bout only while `holder` holds its lease (storage/bouts.hpp).
std::optional<finish_outcome> finish_bout(storage::sql::transaction& t, storage::row_id id,
                                          const std::string& holder, const storage::stored_result& r,
                                          const std::string& engine_version, const std::string& now);
// Bouts that were queued and are now failed because of it, as stored: whoever
// publishes the first bout's end publishes theirs too (their viewers wait).
struct fail_outcome {
  std::vector<storage::bout_record> cancelled;  // the match's other leg, if queued
};
struct retirement {
  storage::model_record model;
  std::vector<storage::bout_record> cancelled;  // the queued bouts of its pending matches
};

std::optional<fail_outcome> fail_bout(storage::sql::transaction& t, storage::row_id id,
                                      const std::string& holder, const std::string& error, int max_attempts,
                                      const std::string& now);
std::optional<retirement> retire_model(storage::sql::transaction& t, storage::row_id id, const std::string& now);
int void_stale_bookings(storage::sql::transaction& t, const std::string& engine_version,
                        const std::string& now);
// Books the match of pairing (first, second) on `engine_version`, its two
// bouts and the pairing's attempt. Nothing when the pairing is booked, played
// or failed already, or a model is retired.
std::optional<storage::row_id> book_pairing(storage::sql::transaction& t, const ladder_settings& s,
                                            storage::row_id first, storage::row_id second, bool locating,
                                            const std::string& engine_version, const std::string& now);

// Each of the above in one write transaction at the clock's now. Nothing
// changes, and nothing is returned, when the bout is not running or not
// `holder`'s.
std::optional<finish_outcome> finish_bout(storage::database& db, storage::row_id id, const std::string& holder,
                                          const storage::stored_result& r, const std::string& engine_version);
std::optional<fail_outcome> fail_bout(storage::database& db, storage::row_id id, const std::string& holder,
                                      const std::string& error, int max_attempts);
// Sets `retired` (once) and voids the model's pending matches, failing their
// queued bouts. Returns the model as it is now.
std::optional<retirement> retire_model(storage::database& db, storage::row_id id);
// Booked pairings of another engine version: their matches are voided and
// the pairings reopened, so facts carry the version that played them.
int void_stale_bookings(storage::database& db, const std::string& engine_version);
std::optional<storage::row_id> book_pairing(storage::database& db, const ladder_settings& s,
                                            storage::row_id first, storage::row_id second, bool locating,
                                            const std::string& engine_version);
// Bouts nobody plays any more (storage::bouts::abandoned: leases that ended
// before `before`, or, without it, every running bout) go back to the queue,
// but those claimed `max_claims` times or more fail with "crashed the server
// N times" (each claim ended with its player gone); their pairings get up to
// `max_attempts` matches. Safe on several nodes at once: each change is made
// only while the lease is still the abandoned one.
struct recovery {
  std::vector<storage::bout_record> failed;     // as stored
  std::vector<storage::bout_record> cancelled;  // their matches' other legs
  int requeued = 0;
};
recovery recover_abandoned(storage::database& db, const std::optional<std::string>& before, int max_claims,
                           int max_attempts);

}  // namespace soda::server::ladder
