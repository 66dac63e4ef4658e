// Issue 13's facts as the database keeps them, on a real SQLite file: one
// match per pairing even against raw SQL, the retry limit, stale facts after
// an engine change, the migration of an old database with repeated matches,
// and the ladder service's refit and progress over them.
#include <gtest/gtest.h>

#include <sstream>

#include <SQLiteCpp/Database.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "events/bus.hpp"
#include "ladder/ladder_service.hpp"
#include "store_fixture.hpp"
#include "storage/database.hpp"
#include "storage/migrations.hpp"

namespace {

using namespace soda::server::storage;
namespace ladder = soda::server::ladder;
namespace events = soda::server::events;

using store = soda::test::test_store;

struct LadderStoreTest : soda::test::store_fixture {
  static void add_models(store& s, int n) {
    const auto a = s.create_account("alice", "h");
    for (int i = 1; i <= n; ++i) s.insert_model(fake_model(a->id, i), std::nullopt);
  }
  // Plays whatever is queued: left wins by (left id - right id).
  static int play_all(store& s, const std::string& engine, ladder::ladder_service* service = nullptr) {
    int bouts = 0;
    while (auto b = s.claim_next_bout()) {
      const auto done = s.finish_bout(b->id, result(static_cast<int>(b->spec.left_id - b->spec.right_id)), engine);
      if (service && done && done->match_completed) service->match_settled(*b->match_id);
      ++bouts;
    }
    return bouts;
  }
};

TEST_F(LadderStoreTest, APairingIsBookedOnceEvenByRawSql) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  store s(db, {});
  add_models(s, 3);
  const auto match = s.book_pairing(1, 2, false, "e");
  ASSERT_TRUE(match);
  EXPECT_FALSE(s.book_pairing(1, 2, false, "e"));  // pending
  EXPECT_FALSE(s.book_pairing(2, 1, false, "e"));  // unordered
  EXPECT_TRUE(s.book_pairing(1, 2, false, "other engine"));
  EXPECT_TRUE(s.book_pairing(2, 3, false, "e"));

  SQLite::Database raw(db, SQLite::OPEN_READWRITE);
  const auto pairing = raw.execAndGet("SELECT pairing_id FROM matches WHERE id = " +
                                      std::to_string(*match)).getInt64();
  // A second pairing row for the same key, either order.
  EXPECT_THROW(raw.exec("INSERT INTO pairings(ruleset, seconds, engine_version, lo_id, hi_id) "
                        "VALUES ('arena', 60, 'e', 1, 2)"),
               SQLite::Exception);
  EXPECT_THROW(raw.exec("INSERT INTO pairings(ruleset, seconds, engine_version, lo_id, hi_id) "
                        "VALUES ('arena', 60, 'e', 2, 1)"),
               SQLite::Exception);
  // A second live match for the pairing, or a match with no pairing.
  EXPECT_THROW(raw.exec("INSERT INTO matches(kind, a_id, b_id, pairing_id) VALUES ('ladder', 2, 1, " +
                        std::to_string(pairing) + ")"),
               SQLite::Exception);
  EXPECT_THROW(raw.exec("INSERT INTO matches(kind, a_id, b_id) VALUES ('ladder', 1, 2)"),
               SQLite::Exception);
  EXPECT_THROW(raw.exec("INSERT INTO matches(kind, a_id, b_id, pairing_id) VALUES ('ladder', 1, 3, " +
                        std::to_string(pairing) + ")"),
               SQLite::Exception);

  EXPECT_EQ(play_all(s, "e"), 6);
  // Played: a fact, which neither the store nor raw SQL books or changes again.
  EXPECT_FALSE(s.book_pairing(1, 2, false, "e"));
  EXPECT_THROW(raw.exec("INSERT INTO matches(kind, a_id, b_id, pairing_id, status) VALUES "
                        "('ladder', 1, 2, " + std::to_string(pairing) + ", 'done')"),
               SQLite::Exception);
  EXPECT_THROW(raw.exec("UPDATE pairings SET outcome = 1 - outcome WHERE id = " + std::to_string(pairing)),
               SQLite::Exception);
  EXPECT_EQ(s.load_ladder().facts.size(), 3u);
}

TEST_F(LadderStoreTest, AFailingPairingIsRetriedUpToTheLimitThenCountsAsNothing) {
  ladder::ladder_settings ls;
  ls.max_attempts = 3;
  store s(db, ls);
  add_models(s, 2);
  for (int attempt = 1; attempt <= 3; ++attempt) {
    ASSERT_TRUE(s.book_pairing(1, 2, false, "e")) << "attempt " << attempt;
    const auto leg = s.claim_next_bout();
    ASSERT_TRUE(leg);
    EXPECT_TRUE(s.fail_bout(leg->id, "boom"));
    EXPECT_FALSE(s.claim_next_bout());  // its other leg is cancelled
    const auto state = s.load_ladder();
    ASSERT_EQ(state.pairings.size(), 1u);
    EXPECT_EQ(state.pairings[0].attempts, attempt);
    EXPECT_EQ(state.pairings[0].status, attempt < 3 ? pairing_status::open : pairing_status::failed);
  }
  EXPECT_FALSE(s.book_pairing(1, 2, false, "e"));
  EXPECT_TRUE(s.load_ladder().facts.empty());
}

TEST_F(LadderStoreTest, TheServiceFitsFactsAndGoesIdleWhenTheRoundRobinIsDone) {
  store s(db, {});
  add_models(s, 5);
  events::bus events;
  ladder::ladder_service service(*s.db, s.settings, events, {"e", true, {}, {}, {}});
  service.start();
  EXPECT_FALSE(service.idle());
  int booked = 0, bouts = 0;
  while (const int n = service.book(2)) {
    booked += n;
    bouts += play_all(s, "e", &service);
  }
  EXPECT_EQ(booked, 10);
  EXPECT_EQ(bouts, 20);
  EXPECT_TRUE(service.idle());
  EXPECT_EQ(service.book(2), 0);
  const auto progress = service.progress_json();
  EXPECT_EQ(progress["state"], "idle");
  EXPECT_EQ(progress["pairings_possible"], 10);
  EXPECT_EQ(progress["pairings_played"], 10);
  EXPECT_EQ(progress["pairings_wanted"], 0);

  // Left wins by (left - right) in both legs: the higher id wins every match.
  const auto table = s.ladder();
  ASSERT_EQ(table.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(table[i].model_id, static_cast<row_id>(5 - i));
    EXPECT_EQ(table[i].matches, 4);
  }
  EXPECT_EQ(table[0].wins, 4);
  EXPECT_GT(table[0].rating.rating, table[1].rating.rating);
  const auto facts = service.facts_json(5);
  ASSERT_TRUE(facts);
  EXPECT_EQ((*facts)["facts"].size(), 4u);
  EXPECT_EQ((*facts)["history"].size(), 4u);
  EXPECT_EQ((*facts)["best_wins"][0]["opponent"]["id"], 4);
  const auto matrix = service.matrix_json(3);
  EXPECT_EQ(matrix["models"][0]["id"], 5);
  EXPECT_EQ(matrix["cells"][0][1]["outcome"], 1.0);
  EXPECT_EQ(matrix["cells"][1][0]["outcome"], 0.0);
  EXPECT_TRUE(matrix["cells"][0][0].is_null());

  // An upload wakes it: the newcomer's four pairings, and nothing else.
  const auto owner = s.account_by_name("alice");
  s.insert_model(fake_model(owner->id, 6), std::nullopt);
  service.models_changed();
  booked = 0;
  while (const int n = service.book(2)) {
    booked += n;
    play_all(s, "e", &service);
  }
  EXPECT_EQ(booked, 5);
  EXPECT_TRUE(service.idle());
}

TEST_F(LadderStoreTest, FactsOfAnOlderEngineShowAsStaleUntilReplayed) {
  {
    store s(db, {});
    add_models(s, 3);
    events::bus events;
    ladder::ladder_service service(*s.db, s.settings, events, {"engine/1", true, {}, {}, {}});
    service.start();
    while (service.book(1)) play_all(s, "engine/1", &service);
    EXPECT_EQ(service.progress_json()["pairings_played"], 3);
  }
  store s(db, {});
  events::bus events;
  ladder::ladder_service service(*s.db, s.settings, events, {"engine/2", true, {}, {}, {}});
  service.start();
  auto progress = service.progress_json();
  EXPECT_EQ(progress["pairings_played"], 0);
  EXPECT_EQ(progress["pairings_stale"], 3);
  EXPECT_EQ(progress["state"], "busy");
  EXPECT_EQ(s.ladder()[0].stale_facts, 2);
  const auto before = s.ladder();
  auto facts = service.facts_json(3);
  EXPECT_EQ((*facts)["facts"].size(), 2u);
  EXPECT_TRUE((*facts)["facts"][0]["stale"].get<bool>());
  // Replayed one at a time, the old facts keep counting meanwhile.
  ASSERT_EQ(service.book(1), 1);
  play_all(s, "engine/2", &service);
  progress = service.progress_json();
  EXPECT_EQ(progress["pairings_played"], 1);
  EXPECT_EQ(progress["pairings_stale"], 2);
  while (service.book(1)) play_all(s, "engine/2", &service);
  EXPECT_TRUE(service.idle());
  EXPECT_EQ(s.ladder()[0].stale_facts, 0);
  facts = service.facts_json(3);
  EXPECT_EQ((*facts)["facts"].size(), 2u);
  EXPECT_FALSE((*facts)["facts"][0]["stale"].get<bool>());
  EXPECT_EQ(s.ladder()[0].model_id, before[0].model_id);  // same results, same table
}

TEST_F(LadderStoreTest, AnOldDatabaseCollapsesRepeatsToOneFactAndReportsDisagreements) {
  SODA_SQLITE_ONLY();  // an old SQLite file, migrated
  {
    // As a server before migration 0005 left it.
    const auto old = database::open(db, embedded_migrations().first(3));
    struct {
      database& d;
      void exec(const std::string& statement) {
        d.write([&](sql::transaction& t) { t.run(statement); });
      }
    } raw{*old};
    raw.exec("INSERT INTO accounts(id, name, token_hash) VALUES (1, 'house', x'00')");
    for (int i = 1; i <= 3; ++i) {
      raw.exec("INSERT INTO models(id, owner_id, name, xml, canonical_hash, masses, springs, muscles, "
               "rating, deviation, volatility) VALUES (" + std::to_string(i) + ", 1, 'm" +
               std::to_string(i) + "', '<xml/>', 'h" + std::to_string(i) + "', 3, 2, 1, 1500, 350, 0.06)");
    }
    int bout = 0;
    // (a, b, leg-1 score, leg-2 score): 1 v 2 three times alike, 2 v 3 once
    // reversed, 1 v 3 twice with different results, one pending match.
    const int rows[][4] = {{1, 2, 5, -3}, {2, 1, -3, 5}, {1, 2, 5, -3}, {3, 2, 4, 1},
                           {1, 3, 2, 0}, {1, 3, -2, 0}};
    int id = 0;
    for (const auto& r : rows) {
      ++id;
      const int points = r[2] - r[3];
      raw.exec("INSERT INTO matches(id, kind, a_id, b_id, status, a_points, outcome, finished) VALUES (" +
               std::to_string(id) + ", 'ladder', " + std::to_string(r[0]) + ", " + std::to_string(r[1]) +
               ", 'done', " + std::to_string(points) + ", " +
               (points > 0 ? "1" : points < 0 ? "0" : "0.5") + ", '2026-01-01T00:00:0" + std::to_string(id) + ".000Z')");
      for (int leg = 1; leg <= 2; ++leg) {
        raw.exec("INSERT INTO bouts(id, kind, match_id, leg, priority, left_id, right_id, ruleset, seconds, "
                 "left_dir, right_dir, status, engine_version, score, winner, frames, trajectory_hash) "
                 "VALUES (" + std::to_string(++bout) + ", 'ladder', " + std::to_string(id) + ", " +
                 std::to_string(leg) + ", 3, " + std::to_string(leg == 1 ? r[0] : r[1]) + ", " +
                 std::to_string(leg == 1 ? r[1] : r[0]) + ", 'arena', 60, 'auto', 'auto', 'done', 'e', " +
                 std::to_string(r[1 + leg]) + ", 'left', 10, '0')");
      }
    }
    raw.exec("INSERT INTO matches(id, kind, a_id, b_id) VALUES (7, 'ladder', 2, 3)");
    raw.exec("INSERT INTO bouts(kind, match_id, leg, priority, left_id, right_id, ruleset, seconds, "
             "left_dir, right_dir) VALUES ('ladder', 7, 1, 3, 2, 3, 'arena', 60, 'auto', 'auto')");
  }
  std::ostringstream log;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  spdlog::default_logger()->sinks().push_back(sink);
  store s(db, {});
  events::bus events;
  ladder::ladder_service service(*s.db, s.settings, events, {"e", true, {}, {}, {}});
  service.start();
  spdlog::default_logger()->sinks().pop_back();

  const auto state = s.load_ladder();
  ASSERT_EQ(state.facts.size(), 3u);  // one per pairing
  EXPECT_EQ(state.facts[0].match_id, 1);  // the first result
  EXPECT_EQ(state.facts[1].match_id, 4);
  EXPECT_EQ(state.facts[1].lo_id, 2);
  EXPECT_EQ(state.facts[1].lo_points, -3);  // 3 v 2 by 4 - 1: 3's +3
  EXPECT_EQ(state.facts[2].match_id, 5);
  EXPECT_EQ(s.unlinked_matches(), 3);
  const auto disagreements = s.repeat_disagreements();
  ASSERT_EQ(disagreements.size(), 1u);
  EXPECT_EQ(disagreements[0].repeat_match, 6);
  EXPECT_NE(log.str().find("disagreed"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("models 1 and 3"), std::string::npos) << log.str();
  EXPECT_EQ(log.str().find("models 1 and 2"), std::string::npos) << "1 v 2's repeats agree";
  EXPECT_EQ(s.queue_depth(), 0);  // the old pending match is gone
  EXPECT_EQ(s.bout(1)->result->score, 5);  // old bouts stay readable
  // Refitted, with a history point per fact.
  EXPECT_EQ(s.model(1)->matches, 2);
  EXPECT_EQ(s.rating_history(1).size(), 2u);
  EXPECT_NE(s.model(1)->rating.rating, 1500);
  EXPECT_TRUE(service.book(5) == 0 && service.idle());  // all three pairings are facts
}

}  // namespace
