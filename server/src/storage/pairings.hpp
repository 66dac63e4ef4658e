// The ladder's tables: pairings (one per rule set, seconds, engine version and
// unordered pair of models), their matches, and rating history (migration
// 0005, docs/ladder.md). Reads and writes only, each on the caller's
// transaction; ladder/ decides when to book, complete or void.
// Invariants the schema keeps and these statements respect:
// - a pairing is played at most once: the unique key refuses a second row,
//   book() reopens only an 'open' one, and a settled pairing never changes;
// - at most one match of a pairing is pending or done.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "storage/records.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage::pairings {

// ---- reading the ladder
// Facts and not-done pairings among active models, for one rule set and length.
std::vector<ladder_fact> active_facts(sql::transaction& t, soda::ruleset ruleset, int seconds);
std::vector<ladder_pairing> active_pairings(sql::transaction& t, soda::ruleset ruleset, int seconds);
// Facts of one model (any opponent, retired or not), newest first.
std::vector<ladder_fact> facts_of(sql::transaction& t, soda::ruleset ruleset, int seconds, row_id model_id);
std::vector<rating_point> rating_history(sql::transaction& t, row_id model_id);
std::vector<repeat_disagreement> repeat_disagreements(sql::transaction& t);
// Done matches that are no pairing's fact (repeats from before 0005).
int unlinked_matches(sql::transaction& t);
// A model's done matches, newest first.
std::vector<match_record> matches_of(sql::transaction& t, row_id model_id, int limit);

// ---- pairings
// A new pairing booked, or an open one booked again (attempts + 1). Nothing
// when the pairing is booked, done or failed. lo < hi.
std::optional<row_id> book(sql::transaction& t, soda::ruleset ruleset, int seconds,
                           const std::string& engine_version, row_id lo, row_id hi);
void link_match(sql::transaction& t, row_id pairing_id, row_id match_id);
// A booked pairing's fact: its match's outcome, seen from lo.
void record_fact(sql::transaction& t, row_id pairing_id, row_id match_id, int lo_points,
                 double lo_outcome, const std::string& now);
// The booked pairing of a match: open again, or failed once it had
// `max_attempts` matches booked.
void release_after_failure(sql::transaction& t, row_id match_id, int max_attempts);
// A model's booked pairings, open again (it was retired before they were played).
void reopen_booked_of(sql::transaction& t, row_id model_id);
// Booked pairings of another engine version, open again, the booking undone.
int reopen_stale_bookings(sql::transaction& t, const std::string& engine_version);

// ---- matches
// Holds the match's row until the transaction ends, so the two legs' results,
// stored by two workers at once, are counted one after the other (PostgreSQL:
// FOR UPDATE; SQLite's write transactions already run one at a time).
void lock_match(sql::transaction& t, row_id match_id);
row_id insert_match(sql::transaction& t, bout_kind kind, row_id a_id, row_id b_id, row_id pairing_id);
struct pending_match {
  row_id a_id = 0, b_id = 0;
  std::optional<row_id> pairing_id;
};
std::optional<pending_match> pending(sql::transaction& t, row_id match_id);
void finish_match(sql::transaction& t, row_id match_id, int a_points, double outcome, const std::string& now);
// Pending matches voided: one; a model's; those of stale bookings.
bool void_match(sql::transaction& t, row_id match_id, const std::string& now);
int void_matches_of(sql::transaction& t, row_id model_id, const std::string& now);
int void_matches_of_stale_bookings(sql::transaction& t, const std::string& engine_version,
                                   const std::string& now);

// ---- rating history
// Points of a new fact; a point already written is kept.
void add_history(sql::transaction& t, std::span<const rating_point> points);

}  // namespace soda::server::storage::pairings
