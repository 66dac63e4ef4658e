#include "leagues/season_machine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "leagues/round_robin.hpp"
#include "storage/bouts.hpp"
#include "storage/leagues.hpp"

namespace soda::server::leagues {
namespace {

namespace tables = storage::leagues;
using storage::row_id;
using storage::sql::transaction;

double seconds_between(utc_ms from, utc_ms to) {
  return std::chrono::duration<double>(to - from).count();
}

// A recurring season that ended (or was cancelled) is followed by the next,
// whose start is the previous start plus whole periods, the first such time
// after now. Its entries are the previous season's that are still active.
void open_next_season(transaction& t, row_id id, utc_ms now, league_progress& p) {
  const auto league = tables::find(t, id);
  if (!league || league->recurrence == storage::recurrence::none) return;
  const auto start = parse_utc(league->start_at);
  if (!start) return;
  const std::int64_t period = league->recurrence == storage::recurrence::daily ? 86400 : 7 * 86400;
  const double elapsed = seconds_between(*start, now);
  const std::int64_t periods = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::floor(elapsed / static_cast<double>(period))) + 1);
  const auto next = tables::insert_next_season(t, id, format_utc(*start + std::chrono::seconds(periods * period)));
  if (!next) return;
  tables::copy_active_entries(t, id, *next);
  ++p.seasons_changed;
}

void start_season(transaction& t, row_id id, utc_ms now, league_progress& p) {
  const auto entrants = tables::active_entrants(t, id);
  const auto now_text = format_utc(now);
  ++p.seasons_changed;
  if (entrants.size() < 2) {
    tables::set_cancelled(t, id,
                          "fewer than 2 active entries at the start time (" + std::to_string(entrants.size()) + ")",
                          now_text);
    open_next_season(t, id, now, p);
    return;
  }
  const auto rounds = double_round_robin(static_cast<int>(entrants.size()));
  for (std::size_t r = 0; r < rounds.size(); ++r) {
    for (const auto& pair : rounds[r]) {
      tables::insert_fixture(t, id, static_cast<int>(r + 1), entrants[static_cast<std::size_t>(pair.left)],
                             entrants[static_cast<std::size_t>(pair.right)]);
    }
  }
  tables::set_running(t, id, static_cast<int>(rounds.size()), now_text);
}

// Starts every round that is due and whose previous round is over; ends the
// season when its last round is over.
void advance_season(transaction& t, row_id id, utc_ms now, league_progress& p) {
  const auto now_text = format_utc(now);
  for (;;) {
    const auto league = tables::find(t, id);
    if (!league || tables::unfinished_bouts(t, id) > 0) return;
    if (league->current_round >= league->rounds) {
      tables::set_done(t, id, now_text);
      ++p.seasons_changed;
      open_next_season(t, id, now, p);
      return;
    }
    const int next_round = league->current_round + 1;
    if (tables::round_due(league->start_at, league->round_interval, next_round) > now_text) return;
    for (const auto& f : tables::unbooked_fixtures(t, id, next_round)) {
      storage::new_bout b;
      b.spec.kind = storage::bout_kind::league;
      b.spec.left_id = f.left_id;
      b.spec.right_id = f.right_id;
      b.spec.ruleset = league->ruleset;
      b.spec.seconds = league->seconds;
      b.spec.live = true;
      b.priority = storage::priority_league;
      tables::link_fixture(t, f.id, storage::bouts::insert(t, b, now_text));
      ++p.bouts_created;
    }
    tables::set_current_round(t, id, next_round);
  }
}

}  // namespace

league_progress advance_leagues(transaction& t, utc_ms now) {
  league_progress p;
  const auto now_text = format_utc(now);
  for (const row_id id : tables::open_due(t, now_text)) start_season(t, id, now, p);
  for (const row_id id : tables::running(t)) advance_season(t, id, now, p);
  // A round already due but waiting for the round before it is not a time
  // to wake at: that round's last result will say so.
  for (const auto& l : tables::active(t)) {
    if (!l.next_round_due || *l.next_round_due <= now_text) continue;
    const auto due = parse_utc(*l.next_round_due);
    if (!due) continue;
    const double in = seconds_between(now, *due);
    if (!p.next_due_seconds || in < *p.next_due_seconds) p.next_due_seconds = in;
  }
  return p;
}

league_progress advance_leagues(storage::database& db) {
  return db.write([](transaction& t) {
    // Before the clock is read: see ladder::finish_bout.
    storage::leagues::lock_seasons(t);
    return advance_leagues(t, utc_now());
  });
}

}  // namespace soda::server::leagues
