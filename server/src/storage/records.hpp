// What the table modules hand out: plain values copied out of the database,
// safe to keep and to pass between threads. Ids are integer keys; times are
// ISO 8601 UTC text (utc_time.hpp); kinds and statuses are enums (kinds.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/kinds.hpp"

namespace soda::server::storage {

using row_id = std::int64_t;

struct account {
  row_id id = 0;
  std::string name;
  std::string created;
};

struct rating_state {
  double rating = 1500;
  double deviation = 350;
  double volatility = 0.06;
};

struct model_record {
  row_id id = 0;
  row_id owner_id = 0;
  std::string owner_name;
  std::string name;
  int masses = 0, springs = 0, muscles = 0;
  std::string hash;
  std::string created;
  std::optional<std::string> retired;
  rating_state rating;
  int matches = 0, wins = 0, draws = 0, losses = 0;
  int placement_remaining = 0;
  std::optional<int> natural_direction;
  std::optional<row_id> parent_id;  // the model this one was remixed from
};

// A model as the upload handler has checked it.
struct new_model {
  row_id owner_id = 0;
  std::string name;
  std::string xml;
  std::string hash;
  int masses = 0, springs = 0, muscles = 0;
  std::optional<row_id> parent_id = std::nullopt;  // checked to exist by the caller
};

// A model's family: where it was remixed from and what was remixed from it.
struct model_link {
  row_id id = 0;
  std::string name;
};
struct model_family {
  std::optional<model_link> parent;
  std::vector<model_link> children;  // newest first
};

// What a bout is asked to be.
struct bout_spec {
  bout_kind kind = bout_kind::challenge;
  row_id left_id = 0, right_id = 0;
  soda::ruleset ruleset = soda::ruleset::arena;
  int seconds = 60;
  soda::direction left_dir = soda::direction::automatic, right_dir = soda::direction::automatic;
  std::optional<row_id> requested_by;
  bool live = false;  // broadcast at real-time pace, result withheld until it ends
};

struct stored_result {
  int score = 0;
  soda::winner winner = soda::winner::draw;
  int frames = 0;
  std::optional<int> contact_frame;
  std::optional<double> contact_x;
  std::string trajectory_hash;  // 16 hex digits
  bool left_inverted = false, left_mirrored = false;
  bool right_inverted = false, right_mirrored = false;
  int tunnelled = 0;
};

struct bout_record {
  row_id id = 0;
  bout_spec spec;
  std::optional<row_id> match_id;
  std::optional<int> leg;
  int priority = 0;
  std::string left_name, right_name;
  bout_status status = bout_status::queued;
  int attempts = 0;
  std::string created;
  std::optional<std::string> started, finished;
  std::optional<std::string> engine_version;
  std::optional<stored_result> result;
  std::optional<std::string> error;
  // A broadcast bout's: when its frames began to go out, on every node
  // (live/live_service.hpp). Nothing until its holder starts the broadcast.
  std::optional<std::string> broadcast_start;
};

struct match_record {
  row_id id = 0;
  bout_kind kind = bout_kind::ladder;  // ladder | placement
  row_id a_id = 0, b_id = 0;
  match_status status = match_status::pending;
  std::optional<int> a_points;
  std::optional<double> outcome;
  std::optional<double> a_rating_before, a_rating_after, b_rating_before, b_rating_after;
  std::optional<double> a_deviation_after, b_deviation_after;
  std::string created;
  std::optional<std::string> finished;
};

struct ladder_row {
  row_id model_id = 0;
  std::string name;
  row_id owner_id = 0;
  std::string owner_name;
  rating_state rating;  // deviation: the fit's uncertainty
  int matches = 0, wins = 0, draws = 0, losses = 0;  // matches: facts
  int stale_facts = 0;
  bool provisional = false;  // fewer facts than the stated number
};

// ---- the ladder's facts (pairings.hpp; docs/ladder.md)

// A played pairing: one match of two legs. Leg 1 has `a_id` on the left.
struct ladder_fact {
  row_id pairing_id = 0, match_id = 0;
  row_id lo_id = 0, hi_id = 0;
  int lo_points = 0;
  double lo_score = 0.5;  // 1 win, 0.5 draw, 0 loss, for lo
  std::string engine_version;
  std::string finished;
  row_id a_id = 0;
  row_id leg1_bout = 0, leg2_bout = 0;
  int leg1_score = 0, leg2_score = 0;  // as stored: left's score
  bool has_history = false;
};

// A pairing that is not a fact (yet): booked, open after a failed attempt, or failed.
struct ladder_pairing {
  row_id id = 0, lo_id = 0, hi_id = 0;
  std::string engine_version;
  pairing_status status = pairing_status::open;  // not done
  int attempts = 0;
};

struct ladder_model {
  row_id id = 0;
  std::string name;
  row_id owner_id = 0;
  std::string owner_name;
  double rating = 1500, uncertainty = 400;
};

// Everything the ladder service needs, read in one transaction: the active
// models, and the facts and open pairings among them for the ladder's rule
// set and length, on every engine version.
struct ladder_state {
  std::vector<ladder_model> models;     // by id
  std::vector<ladder_fact> facts;       // by finished, then match id
  std::vector<ladder_pairing> pairings;
};

// What a refit writes back per model.
struct model_fit {
  row_id id = 0;
  double rating = 1500, uncertainty = 400;
  int facts = 0, wins = 0, draws = 0, losses = 0, stale_facts = 0;
};

struct rating_point {
  row_id model_id = 0, match_id = 0;
  double rating = 0, uncertainty = 0;
  std::string finished;  // the fact's
};

// A pairing whose repeated matches (from before migration 0005) disagreed.
struct repeat_disagreement {
  row_id pairing_id = 0, lo_id = 0, hi_id = 0;
  int fact_points = 0;
  row_id repeat_match = 0;
  int repeat_points = 0;
};

// ---- leagues (docs/leagues.md)

// A season as its creator asked for it; the handler has checked the limits.
struct new_league {
  row_id owner_id = 0;
  std::string name;
  soda::ruleset ruleset = soda::ruleset::arena;
  int seconds = 60;
  std::string start_at;  // stored form (format_utc)
  int round_interval = 3600;  // seconds
  storage::recurrence recurrence = storage::recurrence::none;
  int max_entries = 16;
};

struct league_record {
  row_id id = 0;
  row_id owner_id = 0;
  std::string owner_name;
  std::string name;
  soda::ruleset ruleset = soda::ruleset::arena;
  int seconds = 0;
  std::string start_at;
  int round_interval = 0;
  storage::recurrence recurrence = storage::recurrence::none;
  int max_entries = 0;
  row_id series_id = 0;
  std::optional<row_id> previous_id, next_id;
  int season = 1;
  league_status status = league_status::open;
  std::optional<std::string> reason;
  int rounds = 0;         // 0 until the season starts
  int current_round = 0;  // the last round whose bouts exist
  int entries = 0;
  std::optional<std::string> next_round_due;  // open: start_at; running: the next round's
  std::string created;
  std::optional<std::string> started, finished;
};

struct league_entry {
  row_id model_id = 0;
  std::string model_name;
  row_id owner_id = 0;
  std::string owner_name;
  std::string entered;
  bool retired = false;
};

struct league_fixture {
  row_id id = 0;
  int round = 0;
  row_id left_id = 0, right_id = 0;
  std::string left_name, right_name;
  std::optional<row_id> bout_id;
  std::optional<storage::bout_status> bout_status;  // the bout's, once it exists
  std::optional<int> score;                         // left's points minus right's, once done
  std::optional<soda::winner> winner;
};

struct league_round {
  int round = 0;
  std::string due;
};

struct league_detail {
  league_record league;
  std::vector<league_entry> entries;
  std::vector<league_round> rounds;
  std::vector<league_fixture> fixtures;  // by round, then id
};

}  // namespace soda::server::storage
