// The league tables: seasons, their entries and fixtures (migration 0003,
// docs/leagues.md). Reads and writes only, each on the caller's transaction;
// leagues/season_machine decides when a season starts, plays a round or ends.
// Invariants the schema keeps and these statements respect: a fixture gets
// its bout once (link_fixture only while the link is empty, and a trigger),
// and a season is followed at most once (previous_id is unique).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "storage/records.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage {

enum class league_entry_refusal { no_league, started, full, already_entered };

}  // namespace soda::server::storage

namespace soda::server::storage::leagues {

// When round `round` (from 1) of a season is due: its start plus whole
// intervals, in the stored form.
std::string round_due(const std::string& start_at, int round_interval, int round);

// Nothing when the owner already has `max_active` open or running leagues.
// Orders this transaction after every other that took the lock and before
// every later one, until it ends: on PostgreSQL a transaction advisory lock,
// on SQLite nothing (its write transactions run one at a time already).
void lock_seasons(sql::transaction& t);
// The same, when `bout_id` is a league bout.
void lock_seasons_for_bout(sql::transaction& t, row_id bout_id);

std::optional<league_record> create(sql::transaction& t, const new_league& l, int max_active);
std::optional<league_record> find(sql::transaction& t, row_id id);
// Newest first.
std::vector<league_record> list(sql::transaction& t, int offset, int limit,
                                std::optional<league_status> status);
int count(sql::transaction& t, std::optional<league_status> status);
std::optional<league_detail> detail(sql::transaction& t, row_id id);
// Checks the league's side: open, its start time after `now`, room left, the
// model not entered yet. The caller checks the model.
std::variant<league_entry, league_entry_refusal> enter(sql::transaction& t, row_id league_id,
                                                       row_id model_id, const std::string& now);

// ---- what the season machine reads and writes
std::vector<row_id> open_due(sql::transaction& t, const std::string& now);  // open, start_at <= now
std::vector<row_id> running(sql::transaction& t);
// Open and running seasons, for the next time something is due.
std::vector<league_record> active(sql::transaction& t);
// Entered models that are not retired, by id.
std::vector<row_id> active_entrants(sql::transaction& t, row_id league_id);
void insert_fixture(sql::transaction& t, row_id league_id, int round, row_id left_id, row_id right_id);
void set_running(sql::transaction& t, row_id league_id, int rounds, const std::string& now);
void set_cancelled(sql::transaction& t, row_id league_id, const std::string& reason, const std::string& now);
void set_done(sql::transaction& t, row_id league_id, const std::string& now);
void set_current_round(sql::transaction& t, row_id league_id, int round);
// The season's bouts still queued or running.
int unfinished_bouts(sql::transaction& t, row_id league_id);
struct unbooked_fixture {
  row_id id = 0, left_id = 0, right_id = 0;
};
std::vector<unbooked_fixture> unbooked_fixtures(sql::transaction& t, row_id league_id, int round);
// False when the fixture has its bout already.
bool link_fixture(sql::transaction& t, row_id fixture_id, row_id bout_id);
// The season after `previous`, starting at `start_at`, with season + 1 and the
// same settings and series. Nothing when `previous` is followed already.
std::optional<row_id> insert_next_season(sql::transaction& t, row_id previous, const std::string& start_at);
// The entries of `from` whose models are not retired, entered in `to`.
void copy_active_entries(sql::transaction& t, row_id from, row_id to);

}  // namespace soda::server::storage::leagues
