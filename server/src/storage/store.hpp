// The one module that talks to SQLite. Every public method is a whole unit of
// work: it takes the store's mutex, runs in one transaction where it writes,
// and returns plain values (records.hpp). Safe to call from any thread; calls
// are serialised, which SQLite would do to writers anyway.
//
// Invariants it keeps:
// - a bout's result is written once (also enforced by a trigger);
// - finishing the second bout of a match, the match's outcome and its
//   pairing's fact commit in the same transaction; a pairing (rule set,
//   seconds, engine version, two models) is played at most once (unique key,
//   migration 0005); the ratings are a refit written back afterwards;
// - models are never changed after upload except for their ladder state and
//   `retired`; retiring voids the model's pending matches.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <SQLiteCpp/Database.h>

#include <span>

#include "storage/records.hpp"

namespace soda::server::storage {

struct ladder_settings {
  std::string ruleset = "arena";
  int seconds = 60;
  // A model is provisional until it has this many facts (--placement-matches).
  int placement_matches = 5;
  // Matches booked for one pairing before it is marked failed.
  int max_attempts = 3;
  // What a model with no facts shows: the fit's prior.
  double initial_rating = 1500;
  double initial_uncertainty = 400;
};

// Bout priorities: lower is claimed first.
inline constexpr int priority_league = 0;
inline constexpr int priority_placement = 1;
inline constexpr int priority_challenge = 2;
inline constexpr int priority_ladder = 3;

struct upload_quota {
  int models = 20;                              // per account ...
  std::chrono::seconds window{std::chrono::hours(1)};  // ... per this long
};

struct duplicate_model {
  row_id existing_id = 0;
};
struct over_quota {
  std::chrono::seconds retry_after{0};
};
using upload_refusal = std::variant<duplicate_model, over_quota>;

enum class league_entry_refusal { no_league, started, full, already_entered };

struct league_progress {
  int bouts_created = 0;
  int seasons_changed = 0;                // started, cancelled, finished or opened
  std::optional<double> next_due_seconds;  // from now, to the next start or round due
};

struct finish_outcome {
  std::optional<row_id> match_completed;  // the match whose second bout this was
};

class store {
 public:
  store(const std::string& path, ladder_settings settings);
  store(const store&) = delete;
  store& operator=(const store&) = delete;

  const ladder_settings& settings() const { return settings_; }

  // ---- accounts
  // Nothing when the name is taken.
  std::optional<account> create_account(const std::string& name, const std::string& token_hash);
  std::optional<account> account_by_token(const std::string& token_hash);
  std::optional<account> account_by_name(const std::string& name);
  int model_count(row_id owner_id);

  // ---- models
  // Inserts the model (the ladder service books its matches).
  // `quota` is skipped when empty (the admin, the server's own seeding).
  std::variant<model_record, upload_refusal> insert_model(const new_model& m,
                                                          std::optional<upload_quota> quota);
  std::optional<model_record> model(row_id id);
  std::optional<std::string> model_xml(row_id id);
  std::optional<row_id> model_by_hash(const std::string& hash);
  std::vector<model_record> models(int offset, int limit, std::optional<row_id> owner);
  int count_models(std::optional<row_id> owner);
  // Sets `retired` (once) and voids the model's pending ladder matches,
  // failing their queued bouts. Returns the model as it is now.
  std::optional<model_record> retire_model(row_id id);
  void set_natural_direction(row_id id, int direction);
  std::vector<match_record> matches_of(row_id model_id, int limit);
  // ---- families (store_family.cpp)
  // The parent (if any) and at most `max_children` children, newest first.
  model_family family_of(row_id model_id, int max_children);

  // ---- ladder
  // Active models, best first: rating, then lower deviation, then lower id.
  std::vector<ladder_row> ladder();

  // ---- ladder facts (store_ladder.cpp)
  ladder_state load_ladder();
  // Books the match of pairing (first, second) on `engine_version`, its two
  // bouts and the pairing's attempt, in one transaction. Nothing when the
  // pairing is booked, played or failed already, or a model is retired.
  std::optional<row_id> book_pairing(row_id first, row_id second, bool locating,
                                     const std::string& engine_version);
  // A refit's ratings and counters, and the history points of a new fact,
  // in one transaction.
  void write_fit(std::span<const model_fit> models, std::span<const rating_point> history);
  // Facts of one model (any opponent, retired or not), newest first.
  std::vector<ladder_fact> facts_of(row_id model_id);
  std::vector<rating_point> rating_history(row_id model_id);
  // Booked pairings of another engine version: their matches are voided and
  // the pairings reopened, so facts carry the version that played them.
  int void_stale_bookings(const std::string& engine_version);
  std::vector<repeat_disagreement> repeat_disagreements();
  // Done matches that are no pairing's fact (repeats from before 0005).
  int unlinked_matches();

  // ---- bouts
  row_id enqueue_bout(const bout_spec& spec, int priority);
  std::optional<bout_record> bout(row_id id);
  // Newest first; `offset` rows skipped.
  std::vector<bout_record> bouts(std::optional<row_id> model_id, int offset, int limit);
  int queued_challenges(row_id account_id);
  // The next queued bout by priority then id, now marked running; broadcast
  // bouts only when `live_ok` (the broadcasts have room).
  std::optional<bout_record> claim_next_bout(bool live_ok = true);
  // Asks for a queued bout to be broadcast. False if it is no longer queued.
  bool mark_live(row_id id);
  // The TV's fallback: the queued ladder or placement bout of the highest
  // combined rating.
  std::optional<bout_record> best_queued_for_tv();
  // Nothing changes, and nothing is returned, when the bout is not running
  // (it was finished already or never claimed).
  std::optional<finish_outcome> finish_bout(row_id id, const stored_result& r,
                                            const std::string& engine_version);
  bool fail_bout(row_id id, const std::string& error);
  // Bouts left running by a previous process go back to the queue.
  int requeue_running();
  // ---- budgets (store_budgets.cpp)
  // A challenge, queued only if its requester has fewer than `max_queued`
  // bouts queued or running: the check and the insert are one statement in
  // one transaction, so concurrent requests cannot pass the limit together.
  // Nothing when the limit is reached.
  std::optional<row_id> enqueue_challenge(const bout_spec& spec, int max_queued);
  // Bouts left running by a previous process that had been claimed
  // `max_attempts` times or more (each claim ended in a crash) are failed
  // with the reason "crashed the server N times" instead of going back to the
  // queue; call before requeue_running(). Returns their ids.
  std::vector<row_id> fail_crashed_bouts(int max_attempts);
  // synchronous=FULL (an fsync per commit) instead of NORMAL (docs/server.md).
  void set_synchronous_full(bool full);
  // How long a statement waits for another connection's lock before SQLITE_BUSY.
  void set_busy_timeout(std::chrono::milliseconds timeout);
  // A running bout this process will not finish (shutdown) goes back.
  bool requeue(row_id id);
  int queue_depth();

  // ---- leagues (store_leagues.cpp; docs/leagues.md)
  // Nothing when the owner already has `max_active` open or running leagues.
  std::optional<league_record> create_league(const new_league& l, int max_active);
  std::optional<league_record> league(row_id id);
  std::vector<league_record> leagues(int offset, int limit, std::optional<std::string> status);
  int count_leagues(std::optional<std::string> status);
  std::optional<league_detail> league_with_schedule(row_id id);
  // Checks the league's side in one transaction: open, its start time still
  // ahead, room left, the model not entered yet. The caller checks the model.
  std::variant<league_entry, league_entry_refusal> enter_league(row_id league_id, row_id model_id);
  // Does whatever is due: starts or cancels seasons whose time has come,
  // creates the bouts of due rounds (each fixture's bout and its link in one
  // transaction), finishes seasons and opens the next of recurring ones.
  league_progress advance_leagues();

 private:
  void complete_match(row_id match_id);

  std::mutex mutex_;
  SQLite::Database db_;
  ladder_settings settings_;
};

}  // namespace soda::server::storage
