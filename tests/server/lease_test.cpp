// Bout leases (storage/bouts.hpp, ladder::recover_abandoned) on the real
// database, both engines: claims never share a bout, a result counts only
// from the lease's holder, and a bout whose lease ran out goes back to the
// queue, or fails once it has been abandoned too often.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <thread>
#include <vector>

#include "store_fixture.hpp"

namespace {

using namespace soda::server::storage;
using LeaseTest = soda::test::store_fixture;
using store = soda::test::test_store;

constexpr const char* now = "2026-12-17T11:00:00.000Z";
constexpr const char* deadline = "2026-12-17T11:00:30.000Z";
constexpr const char* after_deadline = "2026-12-17T11:00:31.000Z";

void queue_challenges(store& s, int n) {
  const auto a = s.create_account("alice", "h");
  s.insert_model(LeaseTest::fake_model(a->id, 1), std::nullopt);
  s.insert_model(LeaseTest::fake_model(a->id, 2), std::nullopt);
  for (int i = 0; i < n; ++i) {
    s.enqueue_bout({bout_kind::challenge, 1, 2, soda::ruleset::arena, 5, soda::direction::automatic,
                    soda::direction::automatic, std::nullopt},
                   priority_challenge);
  }
}

std::optional<bout_record> claim(store& s, const std::string& holder, const std::string& until = deadline) {
  return s.db->write([&](sql::transaction& t) { return bouts::claim_next(t, true, {holder, until}, now); });
}

bool finish(store& s, row_id id, const std::string& holder) {
  return s.db
      ->write([&](sql::transaction& t) { return bouts::finish(t, id, holder, LeaseTest::result(4), "e", now); })
      .has_value();
}

TEST_F(LeaseTest, ClaimsFromConcurrentWorkersNeverShareABout) {
  constexpr int queued = 200, workers = 4;
  store s(db, {});
  queue_challenges(s, queued);
  std::vector<std::vector<row_id>> claimed(workers);
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      while (const auto b = claim(s, "node/" + std::to_string(w))) claimed[static_cast<std::size_t>(w)].push_back(b->id);
    });
  }
  for (auto& t : threads) t.join();
  std::map<row_id, std::string> by_claim;
  for (int w = 0; w < workers; ++w) {
    for (const row_id id : claimed[static_cast<std::size_t>(w)]) {
      EXPECT_TRUE(by_claim.emplace(id, "node/" + std::to_string(w)).second) << "bout " << id << " twice";
    }
  }
  EXPECT_EQ(by_claim.size(), static_cast<std::size_t>(queued));
  const auto stored = s.db->read([](sql::transaction& t) {
    std::map<row_id, std::string> out;
    for (const auto& r : t.run("SELECT id, lease_holder FROM bouts WHERE status = 'running' AND attempts = 1 "
                               "AND lease_deadline = '2026-12-17T11:00:30.000Z'")
                             .rows) {
      out.emplace(r.int64(0), r.text(1));
    }
    return out;
  });
  EXPECT_EQ(stored, by_claim);
}

TEST_F(LeaseTest, OnlyTheHolderRenewsFinishesOrFailsAndALateResultIsRefused) {
  store s(db, {});
  queue_challenges(s, 2);
  const auto first = claim(s, "node/a");
  const auto second = claim(s, "node/b");
  ASSERT_TRUE(first && second);
  EXPECT_FALSE(claim(s, "node/c"));

  EXPECT_EQ(s.db->write(bouts::renew_leases, std::string("node/c"), std::string("2026-12-17T11:05:00.000Z")), 0);
  EXPECT_EQ(s.db->write(bouts::renew_leases, std::string("node/a"), std::string("2026-12-17T11:05:00.000Z")), 1);
  EXPECT_FALSE(finish(s, first->id, "node/b"));
  EXPECT_FALSE(s.db->write(bouts::fail, first->id, std::string("node/b"), std::string("boom"), std::string(now)));
  EXPECT_TRUE(finish(s, first->id, "node/a"));
  EXPECT_FALSE(finish(s, first->id, "node/a"));  // written once

  // b's lease ended at 11:00:30 and a's was renewed: only b's bout goes
  // back, b's late result is refused, and the next claim plays it again.
  const std::optional<std::string> later(after_deadline);
  const auto gone = s.db->read(bouts::abandoned, later, 0);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].id, second->id);
  EXPECT_EQ(gone[0].holder, "node/b");
  EXPECT_EQ(s.db->write(bouts::requeue_abandoned, later), 1);
  EXPECT_FALSE(finish(s, second->id, "node/b"));
  const auto again = claim(s, "node/c");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, second->id);
  EXPECT_EQ(again->attempts, 2);
  EXPECT_TRUE(finish(s, again->id, "node/c"));

  const auto done = s.bout(first->id);
  EXPECT_EQ(done->status, bout_status::done);
  EXPECT_EQ(done->result->score, 4);
  EXPECT_EQ(s.db->read([](sql::transaction& t) {
    return t.run("SELECT count(*) FROM bouts WHERE lease_holder IS NOT NULL OR lease_deadline IS NOT NULL")
        .front()
        .int64(0);
  }),
            0);
}

TEST_F(LeaseTest, AGracefulStopHandsBackOnlyItsOwnBouts) {
  store s(db, {});
  queue_challenges(s, 3);
  const auto mine = claim(s, "node/a");
  const auto theirs = claim(s, "node/b");
  ASSERT_TRUE(mine && theirs);
  EXPECT_EQ(s.db->write(bouts::release_leases, std::string("node/a")), 1);
  EXPECT_EQ(s.bout(mine->id)->status, bout_status::queued);
  EXPECT_EQ(s.bout(theirs->id)->status, bout_status::running);
  EXPECT_FALSE(finish(s, mine->id, "node/a"));
}

// A broadcast's start: written by the holder only, once; a requeued
// broadcast keeps it, so every node's copy goes on from where it was.
TEST_F(LeaseTest, ABroadcastStartIsTheHoldersAndOutlivesARequeue) {
  store s(db, {});
  const auto a = s.create_account("alice", "h");
  s.insert_model(fake_model(a->id, 1), std::nullopt);
  s.insert_model(fake_model(a->id, 2), std::nullopt);
  s.enqueue_bout({bout_kind::challenge, 1, 2, soda::ruleset::arena, 5, soda::direction::automatic,
                  soda::direction::automatic, std::nullopt, true},
                 priority_challenge);
  const auto b = claim(s, "node/a");
  ASSERT_TRUE(b && b->spec.live);
  EXPECT_FALSE(b->broadcast_start.has_value());
  const auto start = [&](const std::string& holder, const std::string& at) {
    return s.db->write(bouts::start_broadcast, b->id, holder, at);
  };
  EXPECT_FALSE(start("node/b", now).has_value());
  EXPECT_EQ(start("node/a", now), now);
  EXPECT_EQ(start("node/a", deadline), now);  // once
  ASSERT_EQ(s.db->read(bouts::broadcasting, 10).size(), 1u);
  EXPECT_EQ(s.db->read(bouts::broadcasting, 10).front().broadcast_start, now);

  EXPECT_EQ(s.db->write(bouts::requeue_abandoned, std::optional<std::string>(after_deadline)), 1);
  EXPECT_TRUE(s.db->read(bouts::broadcasting, 10).empty());  // not running: nobody holds its result
  const auto again = claim(s, "node/b");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->broadcast_start, now);
  EXPECT_EQ(start("node/b", deadline), now);
}

TEST_F(LeaseTest, ABoutAbandonedTooOftenFailsAndVoidsItsMatchTheRestGoBack) {
  soda::server::ladder::ladder_settings settings;
  store s(db, settings);
  const auto a = s.create_account("alice", "h");
  s.insert_model(fake_model(a->id, 1), std::nullopt);
  s.insert_model(fake_model(a->id, 2), std::nullopt);
  s.insert_model(fake_model(a->id, 3), std::nullopt);
  const auto match = s.book_pairing(1, 2, false, "e");
  ASSERT_TRUE(match);
  const std::optional<std::string> later(after_deadline);
  // Leg 1 is claimed and abandoned twice (its players died mid-bout).
  for (int i = 0; i < 2; ++i) {
    const auto leg1 = claim(s, "node/" + std::to_string(i));
    ASSERT_TRUE(leg1);
    ASSERT_EQ(leg1->leg, 1);
    if (i == 0) {
      EXPECT_EQ(s.db->write(bouts::requeue_abandoned, later), 1);
    }
  }
  s.enqueue_bout({bout_kind::challenge, 1, 3, soda::ruleset::arena, 5, soda::direction::automatic,
                  soda::direction::automatic, std::nullopt},
                 priority_challenge);
  const auto challenge = claim(s, "node/x");  // the challenge outranks leg 2 of the ladder match
  ASSERT_TRUE(challenge);
  ASSERT_EQ(challenge->spec.kind, bout_kind::challenge);

  const auto r = soda::server::ladder::recover_abandoned(*s.db, later, 2, settings.max_attempts);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_EQ(r.failed[0].leg, 1);
  EXPECT_EQ(r.failed[0].status, bout_status::failed);
  EXPECT_EQ(r.failed[0].error, "crashed the server 2 times");
  ASSERT_EQ(r.cancelled.size(), 1u);  // leg 2, queued, goes with its match
  EXPECT_EQ(r.cancelled[0].leg, 2);
  EXPECT_EQ(r.requeued, 1);  // the challenge, abandoned once
  EXPECT_EQ(s.bout(challenge->id)->status, bout_status::queued);
  // The pairing is open again for another match.
  EXPECT_TRUE(s.book_pairing(1, 2, false, "e"));
}

TEST_F(LeaseTest, ABoutRequeuedAndTakenByAnotherNodeIsNotFailedByALateRecovery) {
  store s(db, {});
  queue_challenges(s, 1);
  const std::optional<std::string> later(after_deadline);
  ASSERT_TRUE(claim(s, "node/a"));
  const auto seen = s.db->read(bouts::abandoned, later, 1);  // a recovery reads ...
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(s.db->write(bouts::requeue_abandoned, later), 1);  // ... another node requeues it
  const auto taken = claim(s, "node/b", "2026-12-17T11:10:00.000Z");
  ASSERT_TRUE(taken);
  // The first recovery fails what it read, as its holder: nothing changes.
  EXPECT_FALSE(s.db->write(bouts::fail, seen[0].id, seen[0].holder, std::string("crashed"), std::string(now)));
  EXPECT_EQ(s.bout(taken->id)->status, bout_status::running);
  EXPECT_TRUE(finish(s, taken->id, "node/b"));
}

}  // namespace
