// The storage module on a real SQLite file: migrations, uploads, the queue,
// results written once, and a match's fact in one transaction.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include <SQLiteCpp/Database.h>

#include "store_fixture.hpp"
#include "storage/database.hpp"
#include "tokens.hpp"

namespace {

using namespace soda::server::storage;

using StoreTest = soda::test::store_fixture;
using store = soda::test::test_store;

TEST_F(StoreTest, MigratesToTheNewestVersionOnceAndRefusesANewerFile) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  EXPECT_EQ(database::open(db)->schema_version(), embedded_migrations().back().version);
  {
    SQLite::Database raw(db, SQLite::OPEN_READWRITE);
    EXPECT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), embedded_migrations().back().version);
    EXPECT_EQ(raw.execAndGet("PRAGMA journal_mode").getString(), "wal");
    raw.exec("PRAGMA user_version = 999");
  }
  EXPECT_THROW(store(db, {}), std::runtime_error);
}

TEST_F(StoreTest, AccountsHaveUniqueNamesAndAreFoundByTokenHash) {
  store s(db, {});
  const auto a = s.create_account("alice", soda::server::token_hash("t1"));
  ASSERT_TRUE(a);
  EXPECT_FALSE(s.create_account("alice", soda::server::token_hash("t2")));
  EXPECT_EQ(s.account_by_token(soda::server::token_hash("t1"))->id, a->id);
  EXPECT_FALSE(s.account_by_token(soda::server::token_hash("nope")));
}

TEST_F(StoreTest, DuplicatesAndQuotaAreRefused) {
  store s(db, {});
  const auto a = s.create_account("alice", "h");
  const upload_quota quota{2, std::chrono::hours(1)};
  ASSERT_TRUE(std::holds_alternative<model_record>(s.insert_model(fake_model(a->id, 1), quota)));
  auto dup = s.insert_model(fake_model(a->id, 1), quota);
  ASSERT_TRUE(std::holds_alternative<upload_refusal>(dup));
  EXPECT_TRUE(std::holds_alternative<duplicate_model>(std::get<upload_refusal>(dup)));
  ASSERT_TRUE(std::holds_alternative<model_record>(s.insert_model(fake_model(a->id, 2), quota)));
  auto over = s.insert_model(fake_model(a->id, 3), quota);
  ASSERT_TRUE(std::holds_alternative<upload_refusal>(over));
  const auto wait = std::get<over_quota>(std::get<upload_refusal>(over)).retry_after;
  EXPECT_GT(wait.count(), 3500);
  EXPECT_LE(wait.count(), 3600);
  EXPECT_TRUE(std::holds_alternative<model_record>(s.insert_model(fake_model(a->id, 3), std::nullopt)));
}

// On PostgreSQL the units of work run on several connections at once: a
// check and the insert it allows must still be one step.
TEST_F(StoreTest, UploadsAtTheSameMomentKeepTheQuotaAndStoreACreatureOnce) {
  store s(db, {});
  const auto a = s.create_account("alice", "h");
  const upload_quota quota{3, std::chrono::hours(1)};
  constexpr int threads = 8;
  std::atomic<int> stored{0}, over{0}, duplicates{0};
  const auto tally = [&](const std::variant<model_record, upload_refusal>& r) {
    if (std::holds_alternative<model_record>(r)) {
      ++stored;
    } else if (std::holds_alternative<over_quota>(std::get<upload_refusal>(r))) {
      ++over;
    } else {
      ++duplicates;
    }
  };
  {
    std::vector<std::jthread> uploaders;
    for (int i = 0; i < threads; ++i)
      uploaders.emplace_back([&, i] { tally(s.insert_model(fake_model(a->id, 10 + i), quota)); });
  }
  EXPECT_EQ(stored, 3);
  EXPECT_EQ(over, threads - 3);
  EXPECT_EQ(duplicates, 0);
  stored = 0;
  // One creature from many accounts at once: stored once, the rest duplicates.
  std::vector<row_id> owners;
  for (int i = 0; i < threads; ++i) owners.push_back(s.create_account("u" + std::to_string(i), "t" + std::to_string(i))->id);
  {
    std::vector<std::jthread> uploaders;
    for (int i = 0; i < threads; ++i)
      uploaders.emplace_back([&, i] { tally(s.insert_model(fake_model(owners[static_cast<std::size_t>(i)], 99), std::nullopt)); });
  }
  EXPECT_EQ(stored, 1);
  EXPECT_EQ(duplicates, threads - 1);
}

TEST_F(StoreTest, AResultIsWrittenOnceAndAMatchBecomesItsPairingsFact) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  store s(db, {});
  const auto a = s.create_account("alice", "h");
  s.insert_model(fake_model(a->id, 1), std::nullopt);
  s.insert_model(fake_model(a->id, 2), std::nullopt);
  EXPECT_FALSE(s.claim_next_bout());  // an upload books nothing itself
  ASSERT_TRUE(s.book_pairing(2, 1, false, "e"));
  auto leg1 = s.claim_next_bout();
  auto leg2 = s.claim_next_bout();
  ASSERT_TRUE(leg1 && leg2);
  EXPECT_FALSE(s.claim_next_bout());
  EXPECT_EQ(leg1->spec.left_id, 2);
  EXPECT_EQ(leg2->spec.left_id, 1);

  auto first = s.finish_bout(leg1->id, result(30), "e");
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->match_completed);
  EXPECT_FALSE(s.finish_bout(leg1->id, result(-99), "e"));  // already written
  EXPECT_EQ(s.bout(leg1->id)->result->score, 30);
  EXPECT_EQ(s.model(2)->matches, 0);

  // Leg 2: model 1 on the left wins by 10; model 2 still has 30 - 10 = +20.
  auto second = s.finish_bout(leg2->id, result(10), "e");
  ASSERT_TRUE(second && second->match_completed);
  const auto state = s.load_ladder();
  ASSERT_EQ(state.facts.size(), 1u);
  EXPECT_EQ(state.facts[0].lo_id, 1);
  EXPECT_EQ(state.facts[0].lo_points, -20);
  EXPECT_EQ(state.facts[0].lo_score, 0);
  EXPECT_EQ(state.facts[0].engine_version, "e");
  EXPECT_EQ(state.facts[0].leg1_bout, leg1->id);
  EXPECT_TRUE(state.pairings.empty());
  const auto history = s.matches_of(2, 10);
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].a_points, 20);

  // The trigger holds even against a direct UPDATE.
  SQLite::Database raw(db, SQLite::OPEN_READWRITE);
  EXPECT_THROW(raw.exec("UPDATE bouts SET score = 0 WHERE id = " + std::to_string(leg1->id)),
               SQLite::Exception);
}

TEST_F(StoreTest, RunningBoutsGoBackToTheQueueAfterACrash) {
  {
    store s(db, {});
    const auto a = s.create_account("alice", "h");
    s.insert_model(fake_model(a->id, 1), std::nullopt);
    s.enqueue_bout({bout_kind::challenge, 1, 1, soda::ruleset::arena, 5, soda::direction::automatic,
                    soda::direction::automatic, a->id},
                   priority_challenge);
    ASSERT_TRUE(s.claim_next_bout());
    EXPECT_FALSE(s.claim_next_bout());
  }
  store s(db, {});
  EXPECT_EQ(s.requeue_running(), 1);
  const auto again = s.claim_next_bout();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->attempts, 2);
}

TEST_F(StoreTest, RetiringVoidsPendingMatchesAndLeavesTheLadder) {
  store s(db, {});
  const auto a = s.create_account("alice", "h");
  s.insert_model(fake_model(a->id, 1), std::nullopt);
  s.insert_model(fake_model(a->id, 2), std::nullopt);
  ASSERT_TRUE(s.book_pairing(1, 2, false, "e"));
  EXPECT_EQ(s.queue_depth(), 2);
  const auto retired = s.retire_model(1);
  ASSERT_TRUE(retired && retired->model.retired);
  EXPECT_EQ(s.queue_depth(), 0);
  // The two queued legs come back as stored, for their events.
  ASSERT_EQ(retired->cancelled.size(), 2u);
  for (const auto& b : retired->cancelled) {
    EXPECT_EQ(b.status, bout_status::failed);
    EXPECT_EQ(b.error, "cancelled: a model in this match was retired");
  }
  EXPECT_FALSE(s.book_pairing(1, 2, false, "e"));  // a retired model plays no more
  const auto ladder = s.ladder();
  ASSERT_EQ(ladder.size(), 1u);
  EXPECT_EQ(ladder[0].model_id, 2);
}

}  // namespace
