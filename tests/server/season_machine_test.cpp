// The league state machine (leagues/season_machine) on a real SQLite file,
// driven by explicit times: a season starts or is cancelled at its start
// time, each round's bouts appear once the round is due and the one before
// it is over, the season ends after its last round, and a recurring season
// is followed by the next. A pass repeated at the same time changes nothing.
#include <gtest/gtest.h>

#include <SQLiteCpp/Database.h>

#include "leagues/season_machine.hpp"
#include "store_fixture.hpp"

namespace {

using namespace soda::server::storage;
using soda::server::format_utc;
using soda::server::parse_utc;
using soda::server::utc_ms;
namespace leagues_machine = soda::server::leagues;
using store = soda::test::test_store;

struct SeasonMachineTest : soda::test::store_fixture {
  utc_ms start = *parse_utc("2030-01-01T18:00:00.000Z");
  store s{db};
  row_id owner = 0;

  void SetUp() override {
    owner = s.create_account("alice", "h")->id;
    for (int i = 1; i <= 3; ++i) s.insert_model(fake_model(owner, i), std::nullopt);
  }
  row_id create(recurrence r, int round_interval = 3600) {
    new_league l;
    l.owner_id = owner;
    l.name = "friday";
    l.start_at = format_utc(start);
    l.round_interval = round_interval;
    l.recurrence = r;
    return s.db->write(leagues::create, l, 5)->id;
  }
  void enter(row_id league, row_id model) {
    // Entries close at the start: entered a day before it.
    const auto e = s.db->write(leagues::enter, league, model, format_utc(start - std::chrono::hours(24)));
    ASSERT_TRUE(std::holds_alternative<league_entry>(e));
  }
  leagues_machine::league_progress pass(utc_ms now) {
    return s.db->write([&](sql::transaction& t) { return leagues_machine::advance_leagues(t, now); });
  }
  league_record league(row_id id) { return *s.db->read(leagues::find, id); }
  // Plays every queued bout: the left side wins by 1.
  int play_all() {
    int n = 0;
    while (auto b = s.claim_next_bout()) {
      EXPECT_TRUE(s.finish_bout(b->id, result(1), "e"));
      ++n;
    }
    return n;
  }
};

TEST_F(SeasonMachineTest, ASeasonRunsItsRoundsInOrderAndEnds) {
  const auto id = create(recurrence::none);
  for (row_id m = 1; m <= 3; ++m) enter(id, m);

  auto p = pass(start - std::chrono::seconds(10));
  EXPECT_EQ(p.seasons_changed, 0);
  ASSERT_TRUE(p.next_due_seconds);
  EXPECT_DOUBLE_EQ(*p.next_due_seconds, 10.0);
  EXPECT_EQ(league(id).status, league_status::open);

  // Three entrants: a bye each round, 6 rounds of 1 bout.
  p = pass(start);
  EXPECT_EQ(p.seasons_changed, 1);
  EXPECT_EQ(p.bouts_created, 1);
  auto l = league(id);
  EXPECT_EQ(l.status, league_status::running);
  EXPECT_EQ(l.rounds, 6);
  EXPECT_EQ(l.current_round, 1);
  ASSERT_TRUE(l.next_round_due);
  EXPECT_EQ(*l.next_round_due, "2030-01-01T19:00:00.000Z");
  EXPECT_EQ(pass(start).bouts_created, 0);  // again: nothing new

  // Round 2 is due but round 1 is still being played: nothing yet.
  const auto round2 = start + std::chrono::hours(1);
  EXPECT_EQ(pass(round2).bouts_created, 0);
  const auto bout = s.claim_next_bout();
  ASSERT_TRUE(bout);
  EXPECT_EQ(bout->spec.kind, bout_kind::league);
  EXPECT_EQ(bout->priority, priority_league);
  EXPECT_TRUE(bout->spec.live);
  EXPECT_TRUE(s.finish_bout(bout->id, result(1), "e"));
  EXPECT_EQ(pass(round2 - std::chrono::seconds(1)).bouts_created, 0);  // over, but not due
  EXPECT_EQ(pass(round2).bouts_created, 1);

  // A server that was down catches up: every due round, one after another.
  for (int round = 3; round <= 6; ++round) {
    play_all();
    EXPECT_EQ(pass(start + std::chrono::hours(round - 1)).bouts_created, 1) << round;
  }
  EXPECT_EQ(play_all(), 1);
  p = pass(start + std::chrono::hours(6));
  EXPECT_EQ(p.seasons_changed, 1);
  l = league(id);
  EXPECT_EQ(l.status, league_status::done);
  EXPECT_FALSE(l.next_id);  // not recurring
  const auto detail = s.db->read(leagues::detail, id);
  ASSERT_TRUE(detail);
  EXPECT_EQ(detail->fixtures.size(), 6u);
  for (const auto& f : detail->fixtures) {
    EXPECT_EQ(f.bout_status, bout_status::done);
    EXPECT_EQ(f.winner, soda::winner::left);
  }
  EXPECT_EQ(detail->rounds.back().due, "2030-01-01T23:00:00.000Z");
}

TEST_F(SeasonMachineTest, TooFewEntriesCancelAndARecurringSeasonIsFollowed) {
  const auto id = create(recurrence::weekly);
  enter(id, 1);
  // Two days late (the server was down): cancelled, and the next season
  // starts a whole week after the first start, the first such time ahead.
  const auto p = pass(start + std::chrono::hours(48));
  EXPECT_EQ(p.seasons_changed, 2);
  const auto l = league(id);
  EXPECT_EQ(l.status, league_status::cancelled);
  ASSERT_TRUE(l.reason);
  EXPECT_NE(l.reason->find("fewer than 2"), std::string::npos);
  ASSERT_TRUE(l.next_id);
  const auto next = league(*l.next_id);
  EXPECT_EQ(next.status, league_status::open);
  EXPECT_EQ(next.season, 2);
  EXPECT_EQ(next.series_id, id);
  EXPECT_EQ(next.start_at, "2030-01-08T18:00:00.000Z");
  EXPECT_EQ(next.entries, 1);  // the active entry carried over
  EXPECT_EQ(pass(start + std::chrono::hours(48)).seasons_changed, 0);  // followed once
  // Entries of a retired model are not carried into a later season.
  EXPECT_TRUE(s.retire_model(1));
  EXPECT_EQ(pass(*parse_utc(next.start_at)).seasons_changed, 2);
  EXPECT_EQ(league(*league(*l.next_id).next_id).entries, 0);
}

TEST_F(SeasonMachineTest, EachBoutKindIsWrittenByTheOneInsert) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  // A challenge, a ladder match's two legs, a placement match's and a league
  // round's: all read back as they were asked for, their text as the API's.
  bout_spec challenge{bout_kind::challenge, 1, 2, soda::ruleset::classic, 7, soda::direction::mirrored,
                      soda::direction::as_saved, owner, true};
  const auto cid = s.db->write(bouts::insert_within, new_bout{challenge, priority_challenge}, 1,
                               soda::server::utc_now_text());
  ASSERT_TRUE(cid);
  EXPECT_FALSE(s.db->write(bouts::insert_within, new_bout{challenge, priority_challenge}, 1,
                           soda::server::utc_now_text()));  // its requester's limit
  ASSERT_TRUE(s.book_pairing(1, 2, false, "e"));
  ASSERT_TRUE(s.book_pairing(3, 1, true, "e"));
  const auto lid = create(recurrence::none);
  enter(lid, 2);
  enter(lid, 3);
  EXPECT_EQ(pass(start).bouts_created, 1);

  const auto c = s.bout(*cid);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->spec.kind, bout_kind::challenge);
  EXPECT_EQ(c->spec.ruleset, soda::ruleset::classic);
  EXPECT_EQ(c->spec.left_dir, soda::direction::mirrored);
  EXPECT_EQ(c->spec.right_dir, soda::direction::as_saved);
  EXPECT_EQ(c->spec.requested_by, owner);
  EXPECT_TRUE(c->spec.live);
  EXPECT_EQ(c->status, bout_status::queued);
  EXPECT_FALSE(c->match_id);

  const auto all = s.db->read(bouts::list, std::nullopt, 0, 100);
  ASSERT_EQ(all.size(), 6u);
  int ladder = 0, placement = 0, league_bouts = 0;
  for (const auto& b : all) {
    if (b.spec.kind == bout_kind::ladder) {
      ++ladder;
      EXPECT_EQ(b.priority, priority_ladder);
      EXPECT_TRUE(b.match_id && b.leg);
    } else if (b.spec.kind == bout_kind::placement) {
      ++placement;
      EXPECT_EQ(b.priority, priority_placement);
      EXPECT_EQ(b.spec.left_id, *b.leg == 1 ? 3 : 1);
    } else if (b.spec.kind == bout_kind::league) {
      ++league_bouts;
      EXPECT_FALSE(b.match_id);
    }
    if (b.spec.kind != bout_kind::challenge) {
      EXPECT_EQ(b.spec.ruleset, soda::ruleset::arena);
      EXPECT_EQ(b.spec.left_dir, soda::direction::automatic);
    }
  }
  EXPECT_EQ(ladder, 2);
  EXPECT_EQ(placement, 2);
  EXPECT_EQ(league_bouts, 1);
  SQLite::Database raw(db, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("SELECT group_concat(kind || ' ' || ruleset || ' ' || left_dir, ',') FROM "
                           "(SELECT * FROM bouts ORDER BY id)")
                .getString(),
            "challenge classic mirrored,ladder arena auto,ladder arena auto,placement arena auto,"
            "placement arena auto,league arena auto");
}

}  // namespace
