// The ladder's rules over the store: which facts count, the fit of ratings
// to them, the matchmaker's bookings, and the views of it all (progress,
// head-to-head matrix, a model's facts). docs/ladder.md.
//
// Threading: every method takes the service's mutex; the fit runs under it,
// on the calling worker thread, never an IO thread (the handlers only read
// the last fit). The database is called with the service's mutex held, never
// the other way round. Ratings are written back in one transaction and
// ladder_changed is published after, outside the mutex (so a subscriber may
// call the service), so every ladder cache snapshot shows one fit.
//
// Idle cost: once the matchmaker finds nothing worth playing, book() returns
// at once without touching SQLite until a match settles, a model is uploaded
// or retired.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "events/bus.hpp"
#include "ladder/matchmaker.hpp"
#include "rating/rating_fit.hpp"
#include "ladder/ladder_settings.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::ladder {

struct service_settings {
  std::string engine_version;
  bool booking = true;  // false with --no-ladder: facts are still fitted
  rating::fit_parameters fit;
  matchmaking_parameters matchmaking;
  // Whether this node writes its fits back (ratings, rating history). On a
  // fleet one node does (the matchmaker's); the others fit for their own
  // views and read the stored ratings. Nothing: always.
  std::function<bool()> writes_back;
};

struct fit_stats {
  int models = 0, facts = 0, newton_steps = 0, cg_iterations = 0;
  double seconds = 0;
};

class ladder_service {
 public:
  ladder_service(storage::database& db, const ladder_settings& ladder, events::bus& events,
                 service_settings settings);

  // Once, before the workers start: voids bookings of another engine version,
  // logs repeats left by an old database (and any that disagree), refits,
  // writes back, and fills in the rating history of facts without one.
  void start();
  // From a worker with nothing queued: books matches until `pending_target`
  // are pending or nothing is worth playing. Returns how many it booked.
  int book(int pending_target);
  // A ladder match settled (its fact is stored, or it failed): refit now.
  void match_settled(storage::row_id match_id);
  // An upload or a retirement: the next book() reloads and refits. Takes no
  // lock (it is called on IO threads, and a refit may hold the mutex).
  void models_changed();

  bool idle();
  fit_stats last_fit();
  nlohmann::json progress_json();
  // The head-to-head of the top `top` models, in ladder order.
  nlohmann::json matrix_json(int top);
  // Nothing when there is no such model.
  std::optional<nlohmann::json> facts_json(storage::row_id model_id);

 private:
  struct counted_fact {
    std::size_t fact = 0;  // into state_.facts
    int lo = 0, hi = 0;    // dense indices
    bool stale = false;
  };
  void start_locked();
  int book_locked(int pending_target, bool& refitted);
  // Loads the facts, refits and writes the ratings back (under mutex_).
  void reload(std::optional<storage::row_id> new_match);
  // Under mutex_: a reload is due (dirty_, or a model changed meanwhile).
  bool stale_locked() const;
  void fill_history();
  nlohmann::json progress_locked() const;
  double expected(double rating, double opponent) const;
  nlohmann::json fact_json(const storage::ladder_fact& f, storage::row_id me, double my_rating);

  storage::database& db_;
  ladder_settings ladder_;
  events::bus& events_;
  service_settings settings_;

  std::mutex mutex_;
  bool dirty_ = true;
  std::atomic<bool> models_changed_{false};
  bool nothing_wanted_ = false;
  storage::ladder_state state_;
  std::unordered_map<storage::row_id, int> index_;
  std::vector<counted_fact> counted_;  // one per pairing: its current fact, else the newest stale one
  rating::fit_result fit_;
  ladder_view view_;
  std::vector<int> order_;  // dense indices in ladder order
  int pending_ = 0, played_ = 0, failed_ = 0, stale_ = 0;
  long long wanted_ = 0;
  fit_stats stats_;
  // Fits made (reload) and fits announced (ladder_changed published). The
  // ladder is idle only once its last fit is announced, so no reader sees
  // "idle" beside a ladder page from before that fit.
  std::uint64_t fits_ = 0, announced_ = 0;
  void announce_refit();
};

}  // namespace soda::server::ladder
