// The events told after a write (events/bus.hpp): the bus's own promises, and
// bout_stored from the real worker pool playing real models on a real SQLite
// file, which must reach each subscriber once, in order, after the result is
// stored.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "bouts/bout_runner.hpp"
#include "bouts/model_cache.hpp"
#include "bouts/worker_pool.hpp"
#include "events/bus.hpp"
#include "metrics.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "store_fixture.hpp"

namespace {

using namespace soda::test;
namespace storage = soda::server::storage;
namespace bouts = soda::server::bouts;
namespace events = soda::server::events;
using storage::row_id;

struct EventsTest : store_fixture {};

// Plays the store's queue on one worker (it claims by priority then id, so
// the order is the queue's) until `done` holds; whether it did within 120 s.
bool play_until(test_store& s, events::bus& bus, const std::function<bool()>& done) {
  soda::server::metrics stats(std::vector<std::string>{});
  bouts::model_cache models(*s.db, bus);
  bouts::lease_keeper leases(*s.db, bus, {s.holder}, [] { return true; });
  bouts::worker_pool pool(*s.db, models, stats, bus, leases, {1, false, 0}, nullptr, nullptr);
  pool.start();
  const bool held = wait_for(done, 120);
  pool.stop();
  leases.stop();
  return held;
}

row_id add_project_model(test_store& s, row_id owner, const std::string& name) {
  const auto xml = read_text(project_model_path(name));
  const auto loaded = soda::load_model(xml).value();
  const storage::new_model m{owner,
                             name,
                             xml,
                             soda::canonical_hash(loaded),
                             static_cast<int>(loaded.masses.size()),
                             static_cast<int>(loaded.springs.size()),
                             static_cast<int>(loaded.muscles.size())};
  return std::get<storage::model_record>(s.insert_model(m, std::nullopt)).id;
}

TEST(EventBusTest, SubscribersOfAnEventRunInOrderAndTheRestRunWhenOneThrows) {
  std::vector<std::string> failures;
  events::bus bus([&](std::string_view event, std::string_view what) {
    failures.push_back(std::string(event) + ": " + std::string(what));
  });
  std::vector<int> calls;
  bus.subscribe<events::model_changed>([&](const events::model_changed& e) {
    calls.push_back(1);
    EXPECT_EQ(e.model_id, 7);
    EXPECT_EQ(e.change, events::model_change::retired);
  });
  bus.subscribe<events::model_changed>([&](const events::model_changed&) {
    calls.push_back(2);
    throw std::runtime_error("a bug in a listener");
  });
  bus.subscribe<events::model_changed>([&](const events::model_changed&) { calls.push_back(3); });
  bus.subscribe<events::league_changed>([&](const events::league_changed&) { calls.push_back(4); });

  bus.publish(events::model_changed{7, events::model_change::retired});
  EXPECT_EQ(calls, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(failures, (std::vector<std::string>{"model_changed: a bug in a listener"}));
}

TEST(EventBusTest, SubscriptionsCloseAtTheFirstPublish) {
  events::bus bus;
  bus.publish(events::bouts_queued{2});  // nobody listens: nothing happens
  EXPECT_THROW(bus.subscribe<events::bouts_queued>([](const events::bouts_queued&) {}),
               std::logic_error);
}

TEST(EventBusTest, AnEventFromAnotherNodeReachesTheSameSubscribers) {
  events::bus bus;
  std::vector<row_id> leagues;
  std::vector<events::origin> relayed;
  bus.subscribe<events::league_changed>([&](const events::league_changed& e) {
    leagues.push_back(e.league_id.value_or(0));
  });
  bus.subscribe_all([&](const events::event& e, events::origin from) {
    EXPECT_EQ(events::name_of(e), "league_changed");
    relayed.push_back(from);
  });
  bus.publish(events::league_changed{3, events::league_change::entered});
  bus.publish(events::league_changed{4, events::league_change::created}, events::origin::another_node);
  EXPECT_EQ(leagues, (std::vector<row_id>{3, 4}));
  EXPECT_EQ(relayed, (std::vector<events::origin>{events::origin::this_node,
                                                  events::origin::another_node}));
}

TEST_F(EventsTest, AStoredBoutReachesEachSubscriberOnceInOrderAfterItIsStored) {
  test_store s(db);
  const auto owner = s.create_account("alice", "hash")->id;
  const auto a = add_project_model(s, owner, "inchworm");
  const auto b = add_project_model(s, owner, "caterpillar");
  // XML that does not load: its bout fails, and that is stored and told too.
  const auto broken = std::get<storage::model_record>(s.insert_model(fake_model(owner, 1), std::nullopt)).id;
  std::vector<std::pair<row_id, row_id>> sides = {{a, b}, {b, a}, {broken, a}, {a, b}};
  std::vector<row_id> queued;
  for (const auto& [left, right] : sides) {
    storage::bout_spec spec;
    spec.left_id = left;
    spec.right_id = right;
    spec.seconds = 2;
    queued.push_back(s.enqueue_bout(spec, storage::priority_challenge));
  }

  events::bus bus;
  std::mutex mutex;
  std::vector<std::string> seen;
  std::vector<row_id> directions;
  // What the store holds when the subscriber is told, and what the event says.
  bus.subscribe<events::bout_stored>([&](const events::bout_stored& e) {
    const auto stored = s.bout(e.bout.id);
    std::scoped_lock lock(mutex);
    seen.push_back("first " + std::to_string(e.bout.id) + " " + std::string(storage::to_string(e.bout.status)) + " " +
                   (stored ? std::string(storage::to_string(stored->status)) : std::string("missing")) + (e.match_completed ? " match" : ""));
  });
  bus.subscribe<events::bout_stored>([&](const events::bout_stored& e) {
    std::scoped_lock lock(mutex);
    seen.push_back("second " + std::to_string(e.bout.id));
  });
  bus.subscribe<events::model_changed>([&](const events::model_changed& e) {
    std::scoped_lock lock(mutex);
    if (e.change == events::model_change::natural_direction) directions.push_back(e.model_id);
  });

  ASSERT_TRUE(play_until(s, bus, [&] {
    std::scoped_lock lock(mutex);
    return seen.size() >= 2 * queued.size();
  }));
  std::vector<std::string> expected;
  for (const auto id : queued) {
    const auto status = id == queued[2] ? "failed" : "done";
    expected.push_back("first " + std::to_string(id) + " " + status + " " + status);
    expected.push_back("second " + std::to_string(id));
  }
  EXPECT_EQ(seen, expected);
  // Each model's natural direction is found, stored and told once.
  std::sort(directions.begin(), directions.end());
  EXPECT_EQ(directions, (std::vector<row_id>{a, b}));
  EXPECT_TRUE(s.model(a)->natural_direction.has_value());
}

TEST_F(EventsTest, ABoutItsMatchCancelsIsToldAsStoredToo) {
  test_store s(db);
  const auto owner = s.create_account("alice", "hash")->id;
  const auto a = add_project_model(s, owner, "inchworm");
  const auto broken = std::get<storage::model_record>(s.insert_model(fake_model(owner, 1), std::nullopt)).id;
  // Its first leg fails (the XML does not load), which cancels the queued second.
  const auto match = s.book_pairing(broken, a, false, std::string(bouts::engine_version));
  ASSERT_TRUE(match);

  events::bus bus;
  std::mutex mutex;
  std::vector<std::string> seen;
  bus.subscribe<events::bout_stored>([&](const events::bout_stored& e) {
    std::scoped_lock lock(mutex);
    seen.push_back(std::to_string(*e.bout.leg) + " " + std::string(storage::to_string(e.bout.status)) + " " +
                   e.bout.error.value_or(""));
  });
  ASSERT_TRUE(play_until(s, bus, [&] {
    std::scoped_lock lock(mutex);
    return seen.size() >= 2;
  }));
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].substr(0, 9), "1 failed ");
  EXPECT_EQ(seen[1], "2 failed cancelled: the other bout of its match failed");
}

}  // namespace
