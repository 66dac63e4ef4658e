#include "ladder/match_completion.hpp"

#include <algorithm>

#include "storage/bouts.hpp"
#include "storage/leagues.hpp"
#include "storage/models.hpp"
#include "storage/pairings.hpp"
#include "utc_time.hpp"

namespace soda::server::ladder {
namespace {

using storage::row_id;
using storage::sql::transaction;
namespace bouts = storage::bouts;
namespace pairings = storage::pairings;

std::vector<storage::bout_record> records_of(transaction& t, const std::vector<row_id>& ids) {
  std::vector<storage::bout_record> out;
  for (const row_id id : ids) {
    if (auto b = bouts::find(t, id)) out.push_back(std::move(*b));
  }
  return out;
}

// Both legs are done: the match's outcome becomes its pairing's fact. Leg 1
// has a on the left, leg 2 on the right, so a's points are its margin in
// leg 1 plus its margin in leg 2.
bool complete_match(transaction& t, row_id match_id, const std::string& now) {
  const auto m = pairings::pending(t, match_id);
  if (!m) return false;  // voided while its last bout ran
  const auto legs = bouts::done_legs(t, match_id);
  if (legs.size() != 2) return false;
  int a_points = 0;
  for (const auto& [leg, score] : legs) a_points += leg == 1 ? score : -score;
  const double outcome = a_points > 0 ? 1.0 : a_points < 0 ? 0.0 : 0.5;
  pairings::finish_match(t, match_id, a_points, outcome, now);
  if (m->pairing_id) {
    const bool a_is_lo = m->a_id < m->b_id;
    pairings::record_fact(t, *m->pairing_id, match_id, a_is_lo ? a_points : -a_points,
                          a_is_lo ? outcome : 1 - outcome, now);
  }
  return true;
}

}  // namespace

std::optional<finish_outcome> finish_bout(transaction& t, row_id id, const std::string& holder,
                                          const storage::stored_result& r, const std::string& engine_version,
                                          const std::string& now) {
  const auto ended = bouts::finish(t, id, holder, r, engine_version, now);
  if (!ended) return std::nullopt;
  finish_outcome out;
  if (ended->match_id) pairings::lock_match(t, *ended->match_id);  // the other leg may end now too
  if (ended->match_id && bouts::done_legs(t, *ended->match_id).size() == 2) {
    complete_match(t, *ended->match_id, now);
    out.match_completed = ended->match_id;
  }
  return out;
}

std::optional<fail_outcome> fail_bout(transaction& t, row_id id, const std::string& holder,
                                      const std::string& error, int max_attempts, const std::string& now) {
  const auto ended = bouts::fail(t, id, holder, error, now);
  if (!ended) return std::nullopt;
  fail_outcome out;
  if (ended->match_id) {
    pairings::lock_match(t, *ended->match_id);
    // A match with a failed leg cannot be rated: void it and drop its other leg.
    pairings::void_match(t, *ended->match_id, now);
    out.cancelled = records_of(
        t, bouts::fail_queued_of_match(t, *ended->match_id, "cancelled: the other bout of its match failed", now));
    // Its pairing may be tried again, up to the retry limit.
    pairings::release_after_failure(t, *ended->match_id, max_attempts);
  }
  return out;
}

std::optional<retirement> retire_model(transaction& t, row_id id, const std::string& now) {
  storage::models::set_retired(t, id, now);
  auto cancelled = records_of(
      t, bouts::fail_queued_of_model_matches(t, id, "cancelled: a model in this match was retired", now));
  // Its booked pairings were never played: open again (a retired model is
  // off the ladder, so nothing books them).
  pairings::reopen_booked_of(t, id);
  pairings::void_matches_of(t, id, now);
  auto model = storage::models::find(t, id);
  if (!model) return std::nullopt;
  return retirement{std::move(*model), std::move(cancelled)};
}

int void_stale_bookings(transaction& t, const std::string& engine_version, const std::string& now) {
  bouts::fail_active_of_stale_bookings(t, engine_version, "cancelled: booked for another engine version", now);
  pairings::void_matches_of_stale_bookings(t, engine_version, now);
  return pairings::reopen_stale_bookings(t, engine_version);
}

std::optional<row_id> book_pairing(transaction& t, const ladder_settings& s, row_id first, row_id second,
                                   bool locating, const std::string& engine_version, const std::string& now) {
  if (first == second || !storage::models::both_active(t, first, second)) return std::nullopt;
  const auto pairing =
      pairings::book(t, s.ruleset, s.seconds, engine_version, std::min(first, second), std::max(first, second));
  if (!pairing) return std::nullopt;
  const auto kind = locating ? storage::bout_kind::placement : storage::bout_kind::ladder;
  const row_id match_id = pairings::insert_match(t, kind, first, second, *pairing);
  pairings::link_match(t, *pairing, match_id);
  for (int leg = 1; leg <= 2; ++leg) {
    storage::new_bout b;
    b.spec.kind = kind;
    b.spec.left_id = leg == 1 ? first : second;
    b.spec.right_id = leg == 1 ? second : first;
    b.spec.ruleset = s.ruleset;
    b.spec.seconds = s.seconds;
    b.priority = locating ? storage::priority_placement : storage::priority_ladder;
    b.match_id = match_id;
    b.leg = leg;
    bouts::insert(t, b, now);
  }
  return match_id;
}

std::optional<finish_outcome> finish_bout(storage::database& db, row_id id, const std::string& holder,
                                          const storage::stored_result& r, const std::string& engine_version) {
  return db.write([&](transaction& t) {
    // A league bout's end and its season's next step (leagues::advance_leagues)
    // are ordered alike on every node: the step after sees the result, and its
    // clock reading (the next round's `created`) comes after this `finished`.
    storage::leagues::lock_seasons_for_bout(t, id);
    return finish_bout(t, id, holder, r, engine_version, utc_now_text());
  });
}

std::optional<fail_outcome> fail_bout(storage::database& db, row_id id, const std::string& holder,
                                      const std::string& error, int max_attempts) {
  return db.write([&](transaction& t) {
    storage::leagues::lock_seasons_for_bout(t, id);  // as in finish_bout
    return fail_bout(t, id, holder, error, max_attempts, utc_now_text());
  });
}

std::optional<retirement> retire_model(storage::database& db, row_id id) {
  return db.write([&](transaction& t) { return retire_model(t, id, utc_now_text()); });
}

int void_stale_bookings(storage::database& db, const std::string& engine_version) {
  return db.write([&](transaction& t) { return void_stale_bookings(t, engine_version, utc_now_text()); });
}

std::optional<row_id> book_pairing(storage::database& db, const ladder_settings& s, row_id first, row_id second,
                                   bool locating, const std::string& engine_version) {
  return db.write(
      [&](transaction& t) { return book_pairing(t, s, first, second, locating, engine_version, utc_now_text()); });
}

recovery recover_abandoned(storage::database& db, const std::optional<std::string>& before, int max_claims,
                           int max_attempts) {
  recovery out;
  const auto reason = "crashed the server " + std::to_string(max_claims) + (max_claims == 1 ? " time" : " times");
  // Each fails as any failure does, voiding the bout's match, and only while
  // the holder read here still holds it: a bout another node has requeued
  // and claimed since is left to its new holder.
  for (const auto& b : db.read([&](transaction& t) { return bouts::abandoned(t, before, max_claims); })) {
    auto failed = fail_bout(db, b.id, b.holder, reason, max_attempts);
    if (!failed) continue;
    if (auto record = db.read(bouts::find, b.id)) out.failed.push_back(std::move(*record));
    for (auto& c : failed->cancelled) out.cancelled.push_back(std::move(c));
  }
  out.requeued = db.write([&](transaction& t) { return bouts::requeue_abandoned(t, before); });
  return out;
}

}  // namespace soda::server::ladder
