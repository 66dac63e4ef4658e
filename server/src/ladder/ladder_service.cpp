#include "ladder/ladder_service.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <spdlog/spdlog.h>

#include "ladder/match_completion.hpp"
#include "storage/models.hpp"
#include "storage/pairings.hpp"

namespace soda::server::ladder {
namespace {

using storage::row_id;

const char* outcome_word(double score) { return score == 1 ? "win" : score == 0 ? "loss" : "draw"; }

}  // namespace

ladder_service::ladder_service(storage::database& db, const ladder_settings& ladder,
                               events::bus& events, service_settings settings)
    : db_(db), ladder_(ladder), events_(events), settings_(std::move(settings)) {}

void ladder_service::start() {
  {
    std::scoped_lock lock(mutex_);
    start_locked();
  }
  announce_refit();
}

void ladder_service::announce_refit() {
  std::uint64_t fits;
  {
    std::scoped_lock lock(mutex_);
    fits = fits_;
  }
  events_.publish(events::ladder_changed{events::ladder_change::refit});
  std::scoped_lock lock(mutex_);
  announced_ = std::max(announced_, fits);
}

void ladder_service::start_locked() {
  if (const int n = void_stale_bookings(db_, settings_.engine_version); n > 0) {
    spdlog::info("ladder: {} matches booked for another engine version were voided", n);
  }
  if (const int repeats = db_.read(storage::pairings::unlinked_matches); repeats > 0) {
    spdlog::info("ladder: {} repeated matches from before one-fact-per-pairing are kept readable; "
                 "each pairing counts its first result only",
                 repeats);
  }
  for (const auto& d : db_.read(storage::pairings::repeat_disagreements)) {
    spdlog::warn("ladder: pairing {} (models {} and {}) disagreed with itself: the fact gives {} "
                 "match points to {}, the repeat in match {} gives {} (a determinism bug)",
                 d.pairing_id, d.lo_id, d.hi_id, d.fact_points, d.lo_id, d.repeat_match,
                 d.repeat_points);
  }
  reload(std::nullopt);
  fill_history();
}

void ladder_service::reload(std::optional<row_id> new_match) {
  const auto started = std::chrono::steady_clock::now();
  ++fits_;
  // Before the load, so that a change committed after it is seen next time.
  models_changed_.store(false);
  // One read transaction: the models, facts and pairings agree.
  state_ = db_.read([&](storage::sql::transaction& t) {
    storage::ladder_state s;
    s.models = storage::models::active(t);
    s.facts = storage::pairings::active_facts(t, ladder_.ruleset, ladder_.seconds);
    s.pairings = storage::pairings::active_pairings(t, ladder_.ruleset, ladder_.seconds);
    return s;
  });
  const int n = static_cast<int>(state_.models.size());

  // Warm start from the last fit, by model id.
  rating::fit_result warm;
  warm.log_nu = fit_.strength.empty() ? settings_.fit.draw_prior_mean : fit_.log_nu;
  warm.strength.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const auto it = index_.find(state_.models[static_cast<std::size_t>(i)].id);
    if (it != index_.end() && static_cast<std::size_t>(it->second) < fit_.strength.size()) {
      warm.strength[static_cast<std::size_t>(i)] = fit_.strength[static_cast<std::size_t>(it->second)];
    }
  }
  index_.clear();
  for (int i = 0; i < n; ++i) index_.emplace(state_.models[static_cast<std::size_t>(i)].id, i);

  // One fact per pairing: the current engine version's, else the newest stale one.
  std::unordered_map<std::uint64_t, std::size_t> chosen;
  for (std::size_t f = 0; f < state_.facts.size(); ++f) {
    const auto& x = state_.facts[f];
    const auto key = ladder_view::pair_key(index_.at(x.lo_id), index_.at(x.hi_id));
    const bool current = x.engine_version == settings_.engine_version;
    auto [it, fresh] = chosen.emplace(key, f);
    if (!fresh) {
      const bool held_current = state_.facts[it->second].engine_version == settings_.engine_version;
      if (current || !held_current) it->second = f;  // facts come oldest first
    }
  }
  counted_.clear();
  std::vector<rating::fit_fact> facts;
  for (std::size_t f = 0; f < state_.facts.size(); ++f) {
    const auto& x = state_.facts[f];
    const int lo = index_.at(x.lo_id), hi = index_.at(x.hi_id);
    if (chosen.at(ladder_view::pair_key(lo, hi)) != f) continue;
    counted_.push_back({f, lo, hi, x.engine_version != settings_.engine_version});
    facts.push_back({lo, hi, x.lo_score});
  }
  fit_ = rating::fit(static_cast<std::size_t>(n), facts, &warm, settings_.fit);

  // The matchmaker's view and the counters.
  view_ = ladder_view{};
  view_.log_nu = fit_.log_nu;
  view_.models.resize(static_cast<std::size_t>(n));
  view_.results.assign(static_cast<std::size_t>(n), {});
  std::vector<storage::model_fit> rows(static_cast<std::size_t>(n));
  played_ = failed_ = stale_ = pending_ = 0;
  for (int i = 0; i < n; ++i) {
    auto& c = view_.models[static_cast<std::size_t>(i)];
    c.id = state_.models[static_cast<std::size_t>(i)].id;
    c.rating = fit_.rating(static_cast<std::size_t>(i));
    c.uncertainty = fit_.uncertainty(static_cast<std::size_t>(i));
    rows[static_cast<std::size_t>(i)].id = c.id;
    rows[static_cast<std::size_t>(i)].rating = c.rating;
    rows[static_cast<std::size_t>(i)].uncertainty = c.uncertainty;
  }
  for (const auto& c : counted_) {
    const double s = state_.facts[c.fact].lo_score;
    view_.results[static_cast<std::size_t>(c.lo)].emplace_back(c.hi, s);
    view_.results[static_cast<std::size_t>(c.hi)].emplace_back(c.lo, 1 - s);
    view_.pairs[ladder_view::pair_key(c.lo, c.hi)] = c.stale ? pairing_state::stale : pairing_state::played;
    for (const auto& [me, score] : {std::pair{c.lo, s}, std::pair{c.hi, 1 - s}}) {
      auto& r = rows[static_cast<std::size_t>(me)];
      ++r.facts;
      r.wins += score == 1;
      r.draws += score == 0.5;
      r.losses += score == 0;
      r.stale_facts += c.stale;
      ++view_.models[static_cast<std::size_t>(me)].facts;
    }
    if (c.stale) {
      ++stale_;
    } else {
      ++played_;
    }
  }
  for (const auto& p : state_.pairings) {
    if (p.engine_version != settings_.engine_version) continue;
    const int lo = index_.at(p.lo_id), hi = index_.at(p.hi_id);
    const auto key = ladder_view::pair_key(lo, hi);
    if (p.status == storage::pairing_status::booked) {
      view_.pairs[key] = pairing_state::booked;
      view_.models[static_cast<std::size_t>(lo)].busy = true;
      view_.models[static_cast<std::size_t>(hi)].busy = true;
      ++pending_;
    } else if (p.status == storage::pairing_status::failed) {
      view_.pairs[key] = pairing_state::failed;
      ++failed_;
    }
  }
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    const auto& x = view_.models[static_cast<std::size_t>(a)];
    const auto& y = view_.models[static_cast<std::size_t>(b)];
    if (x.rating != y.rating) return x.rating > y.rating;
    if (x.uncertainty != y.uncertainty) return x.uncertainty < y.uncertainty;
    return x.id < y.id;
  });
  wanted_ = pairings_wanted(view_, settings_.matchmaking);
  nothing_wanted_ = !settings_.booking || !next_match(view_, settings_.matchmaking);

  std::vector<storage::rating_point> history;
  if (new_match) {
    for (const auto& c : counted_) {
      const auto& x = state_.facts[c.fact];
      if (x.match_id != *new_match) continue;
      for (const int me : {c.lo, c.hi}) {
        history.push_back({view_.models[static_cast<std::size_t>(me)].id, x.match_id,
                           fit_.rating(static_cast<std::size_t>(me)),
                           fit_.uncertainty(static_cast<std::size_t>(me)), x.finished});
      }
    }
  }
  if (!settings_.writes_back || settings_.writes_back()) {
    db_.write([&](storage::sql::transaction& t) {
      storage::models::write_fit(t, rows);
      storage::pairings::add_history(t, history);
    });
  }
  dirty_ = false;
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
  stats_ = {n, static_cast<int>(facts.size()), fit_.newton_steps, fit_.cg_iterations, took.count()};
  spdlog::debug("ladder: refit {} models, {} facts: {} Newton steps, {} CG iterations, {:.2f} ms",
                n, facts.size(), fit_.newton_steps, fit_.cg_iterations, took.count() * 1e3);
}

// Facts that have no history point (an old database, or a crash between a
// fact and its refit) get one from a fit of the facts up to them, in order.
void ladder_service::fill_history() {
  std::vector<std::size_t> missing;
  for (std::size_t f = 0; f < state_.facts.size(); ++f) {
    if (!state_.facts[f].has_history) missing.push_back(f);
  }
  if (missing.empty() || (settings_.writes_back && !settings_.writes_back())) return;
  constexpr std::size_t limit = 20000;
  if (missing.size() > limit) {
    spdlog::warn("ladder: {} facts have no rating history; more than {}, so none is filled in",
                 missing.size(), limit);
    return;
  }
  const auto n = state_.models.size();
  std::unordered_map<std::uint64_t, std::size_t> seen;  // pairing -> position in `facts`
  std::vector<rating::fit_fact> facts;
  rating::fit_result warm;
  std::vector<storage::rating_point> points;
  std::size_t next = 0;
  for (std::size_t f = 0; f < state_.facts.size() && next < missing.size(); ++f) {
    const auto& x = state_.facts[f];
    const int lo = index_.at(x.lo_id), hi = index_.at(x.hi_id);
    const auto key = ladder_view::pair_key(lo, hi);
    if (auto it = seen.find(key); it != seen.end()) {
      facts[it->second].score = x.lo_score;  // a newer engine version's fact replaces it
    } else {
      seen.emplace(key, facts.size());
      facts.push_back({lo, hi, x.lo_score});
    }
    if (missing[next] != f) continue;
    ++next;
    warm = rating::fit(n, facts, warm.strength.empty() ? nullptr : &warm, settings_.fit);
    for (const int me : {lo, hi}) {
      points.push_back({state_.models[static_cast<std::size_t>(me)].id, x.match_id,
                        warm.rating(static_cast<std::size_t>(me)),
                        warm.uncertainty(static_cast<std::size_t>(me)), x.finished});
    }
  }
  db_.write(storage::pairings::add_history, std::span<const storage::rating_point>(points));
  spdlog::info("ladder: rating history filled in for {} facts", missing.size());
}

int ladder_service::book(int pending_target) {
  bool refitted = false;
  const int booked = book_locked(pending_target, refitted);
  if (refitted) announce_refit();
  if (booked > 0) events_.publish(events::ladder_changed{events::ladder_change::booked});
  return booked;
}

int ladder_service::book_locked(int pending_target, bool& refitted) {
  std::scoped_lock lock(mutex_);
  if (stale_locked()) {
    reload(std::nullopt);
    refitted = true;
  }
  if (nothing_wanted_) return 0;
  int booked = 0;
  while (pending_ < pending_target) {
    const auto pick = next_match(view_, settings_.matchmaking);
    if (!pick) {
      nothing_wanted_ = true;
      break;
    }
    auto& a = view_.models[static_cast<std::size_t>(pick->first)];
    auto& b = view_.models[static_cast<std::size_t>(pick->second)];
    const auto match = book_pairing(db_, ladder_, a.id, b.id, pick->locating, settings_.engine_version);
    // Booked, or refused by the pairing key (booked or played by someone
    // else): either way not this pairing again until the next reload.
    view_.pairs[ladder_view::pair_key(pick->first, pick->second)] = pairing_state::booked;
    if (!match) {
      dirty_ = true;
      continue;
    }
    a.busy = b.busy = true;
    ++pending_;
    ++booked;
    spdlog::debug("ladder: booked match {}: {} v {}{}", *match, a.id, b.id,
                  pick->locating ? " (locating)" : "");
  }
  return booked;
}

void ladder_service::match_settled(row_id match_id) {
  {
    std::scoped_lock lock(mutex_);
    reload(match_id);
  }
  announce_refit();
}

void ladder_service::models_changed() { models_changed_.store(true); }

bool ladder_service::stale_locked() const { return dirty_ || models_changed_.load(); }

bool ladder_service::idle() {
  std::scoped_lock lock(mutex_);
  return !stale_locked() && pending_ == 0 && nothing_wanted_ && announced_ >= fits_;
}

fit_stats ladder_service::last_fit() {
  std::scoped_lock lock(mutex_);
  return stats_;
}

nlohmann::json ladder_service::progress_locked() const {
  const auto n = static_cast<long long>(state_.models.size());
  const bool idle = !stale_locked() && pending_ == 0 && nothing_wanted_ && announced_ >= fits_;
  return {{"state", idle ? "idle" : "busy"},
          {"active_models", n},
          {"pairings_possible", n * (n - 1) / 2},
          {"pairings_played", played_},
          {"pairings_stale", stale_},
          {"pairings_booked", pending_},
          {"pairings_failed", failed_},
          {"pairings_wanted", wanted_},
          {"round_robin_limit", settings_.matchmaking.round_robin_limit},
          {"budget", settings_.matchmaking.budget},
          {"provisional_facts", settings_.matchmaking.established_facts},
          {"draw_parameter", std::exp(fit_.log_nu)},
          {"ruleset", to_string(ladder_.ruleset)},
          {"seconds", ladder_.seconds},
          {"engine_version", settings_.engine_version}};
}

nlohmann::json ladder_service::progress_json() {
  std::scoped_lock lock(mutex_);
  return progress_locked();
}

double ladder_service::expected(double rating, double opponent) const {
  return rating::expected_score((rating - opponent) / rating::elo_per_unit, fit_.log_nu);
}

nlohmann::json ladder_service::matrix_json(int top) {
  std::scoped_lock lock(mutex_);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(std::max(top, 0)), order_.size());
  std::unordered_map<int, std::size_t> row_of;
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t r = 0; r < k; ++r) {
    const int i = order_[r];
    row_of.emplace(i, r);
    const auto& m = state_.models[static_cast<std::size_t>(i)];
    models.push_back({{"id", m.id},
                      {"name", m.name},
                      {"rating", fit_.rating(static_cast<std::size_t>(i))},
                      {"uncertainty", fit_.uncertainty(static_cast<std::size_t>(i))}});
  }
  std::vector<std::vector<nlohmann::json>> cells(k, std::vector<nlohmann::json>(k, nullptr));
  for (const auto& c : counted_) {
    const auto lo = row_of.find(c.lo), hi = row_of.find(c.hi);
    if (lo == row_of.end() || hi == row_of.end()) continue;
    const auto& x = state_.facts[c.fact];
    const auto cell = [&](int me, int other, double score, int points) {
      return nlohmann::json{{"match", x.match_id},
                            {"outcome", score},
                            {"points", points},
                            {"expected", fit_.expected(static_cast<std::size_t>(me),
                                                       static_cast<std::size_t>(other))},
                            {"stale", c.stale}};
    };
    cells[lo->second][hi->second] = cell(c.lo, c.hi, x.lo_score, x.lo_points);
    cells[hi->second][lo->second] = cell(c.hi, c.lo, 1 - x.lo_score, -x.lo_points);
  }
  nlohmann::json rows = nlohmann::json::array();
  for (auto& r : cells) rows.push_back(std::move(r));
  return {{"models", std::move(models)}, {"cells", std::move(rows)}};
}

nlohmann::json ladder_service::fact_json(const storage::ladder_fact& f, row_id me, double my_rating) {
  const bool lo = f.lo_id == me;
  const row_id opponent_id = lo ? f.hi_id : f.lo_id;
  std::string name;
  double rating = settings_.fit.prior_sd;  // replaced below
  if (const auto it = index_.find(opponent_id); it != index_.end()) {
    name = state_.models[static_cast<std::size_t>(it->second)].name;
    rating = fit_.rating(static_cast<std::size_t>(it->second));
  } else if (const auto m = db_.read(storage::models::find, opponent_id)) {
    name = m->name;
    rating = m->rating.rating;
  }
  const double score = lo ? f.lo_score : 1 - f.lo_score;
  const double e = expected(my_rating, rating);
  // Leg 1 has a_id on the left; a bout's score is the left side's.
  const bool me_left_in_leg1 = f.a_id == me;
  nlohmann::json legs = nlohmann::json::array();
  legs.push_back({{"bout", f.leg1_bout},
                  {"side", me_left_in_leg1 ? "left" : "right"},
                  {"score", me_left_in_leg1 ? f.leg1_score : -f.leg1_score}});
  legs.push_back({{"bout", f.leg2_bout},
                  {"side", me_left_in_leg1 ? "right" : "left"},
                  {"score", me_left_in_leg1 ? -f.leg2_score : f.leg2_score}});
  return {{"match", f.match_id},
          {"opponent", {{"id", opponent_id}, {"name", name}, {"rating", rating}}},
          {"legs", std::move(legs)},
          {"points", lo ? f.lo_points : -f.lo_points},
          {"outcome", outcome_word(score)},
          {"expected", e},
          {"surprise", score - e},
          {"engine_version", f.engine_version},
          {"stale", f.engine_version != settings_.engine_version},
          {"finished", f.finished}};
}

std::optional<nlohmann::json> ladder_service::facts_json(row_id model_id) {
  const auto model = db_.read(storage::models::find, model_id);
  if (!model) return std::nullopt;
  const auto facts = db_.read(storage::pairings::facts_of, ladder_.ruleset, ladder_.seconds, model_id);
  const auto history = db_.read(storage::pairings::rating_history, model_id);
  std::scoped_lock lock(mutex_);
  double rating = model->rating.rating, uncertainty = model->rating.deviation;
  if (const auto it = index_.find(model_id); it != index_.end()) {
    rating = fit_.rating(static_cast<std::size_t>(it->second));
    uncertainty = fit_.uncertainty(static_cast<std::size_t>(it->second));
  }
  // A pairing replayed on a newer engine version shows its newest fact only.
  std::vector<const storage::ladder_fact*> shown;
  std::unordered_map<row_id, std::size_t> by_opponent;
  for (const auto& f : facts) {  // newest first
    const row_id opponent = f.lo_id == model_id ? f.hi_id : f.lo_id;
    const bool current = f.engine_version == settings_.engine_version;
    auto [it, fresh] = by_opponent.emplace(opponent, shown.size());
    if (fresh) {
      shown.push_back(&f);
    } else if (current && shown[it->second]->engine_version != settings_.engine_version) {
      shown[it->second] = &f;
    }
  }
  nlohmann::json all = nlohmann::json::array();
  std::vector<nlohmann::json> wins, losses;
  for (const auto* f : shown) {
    auto j = fact_json(*f, model_id, rating);
    if (j["outcome"] == "win") wins.push_back(j);
    if (j["outcome"] == "loss") losses.push_back(j);
    all.push_back(std::move(j));
  }
  const auto opp_rating = [](const nlohmann::json& j) { return j["opponent"]["rating"].get<double>(); };
  std::stable_sort(wins.begin(), wins.end(),
                   [&](const auto& a, const auto& b) { return opp_rating(a) > opp_rating(b); });
  std::stable_sort(losses.begin(), losses.end(),
                   [&](const auto& a, const auto& b) { return opp_rating(a) < opp_rating(b); });
  if (wins.size() > 5) wins.resize(5);
  if (losses.size() > 5) losses.resize(5);
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : history) {
    points.push_back({{"match", p.match_id},
                      {"finished", p.finished},
                      {"rating", p.rating},
                      {"uncertainty", p.uncertainty}});
  }
  return nlohmann::json{{"model",
                         {{"id", model->id},
                          {"name", model->name},
                          {"rating", rating},
                          {"uncertainty", uncertainty},
                          {"facts", shown.size()}}},
                        {"facts", std::move(all)},
                        {"best_wins", wins},
                        {"worst_losses", losses},
                        {"history", std::move(points)}};
}

}  // namespace soda::server::ladder
