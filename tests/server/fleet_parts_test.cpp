// The parts a fleet shares through PostgreSQL, each on the real engine with
// two "nodes" in one process (two databases opened on one schema): a node
// lock is held by one node at a time and passes on when its holder lets go
// or loses its session; the relay carries one node's events to the other and
// never back. Multi-process behaviour is fleet_test.cpp's.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "events/postgres_relay.hpp"
#include "postgres_fixture.hpp"
#include "storage/database.hpp"
#include "storage/node_lock.hpp"

namespace {

using namespace soda::server;
using namespace std::chrono_literals;
using FleetPartsTest = soda::test::postgres_fixture;

TEST_F(FleetPartsTest, ANodeLockIsOneNodesAndPassesOnWhenItsHolderGoesAway) {
  auto a_db = storage::database::open(schema->url());
  auto b_db = storage::database::open(schema->url());
  storage::node_lock a(*a_db, 0x50da'7001, "test part", 100ms);
  storage::node_lock b(*b_db, 0x50da'7001, "test part", 100ms);
  bool taken = false;
  EXPECT_TRUE(a.held(&taken));
  EXPECT_TRUE(taken);
  EXPECT_FALSE(b.held(&taken));
  EXPECT_FALSE(taken);
  // Another key is another part.
  storage::node_lock other(*b_db, 0x50da'7002, "other part", 100ms);
  EXPECT_TRUE(other.held());

  a.release();
  EXPECT_FALSE(a.held());
  EXPECT_TRUE(soda::test::wait_for([&] { return b.held(); }, 5));

  // b's session ends under it (the server kills it): b finds out at its next
  // check, and a third node takes the part over.
  storage::node_lock c(*a_db, 0x50da'7001, "test part", 100ms);
  EXPECT_FALSE(c.held());
  auto admin = connect();
  admin->run_script("SELECT pg_terminate_backend(pid) FROM pg_locks WHERE locktype = 'advisory' AND "
                    "classid = " + std::to_string(0x50da'7001) + " AND pid <> pg_backend_pid()");
  EXPECT_TRUE(soda::test::wait_for([&] { return !b.held(); }, 5));
  EXPECT_TRUE(soda::test::wait_for([&] { return c.held(); }, 5));
}

TEST_F(FleetPartsTest, TheRelayCarriesOneNodesEventsToTheOtherAndNeverBack) {
  auto a_db = storage::database::open(schema->url());
  auto b_db = storage::database::open(schema->url());
  events::bus a_bus, b_bus;
  std::vector<std::pair<int, events::origin>> a_heard, b_heard;
  std::mutex m;
  a_bus.subscribe_all([&](const events::event& e, events::origin o) {
    if (const auto* q = std::get_if<events::bouts_queued>(&e)) {
      std::scoped_lock lock(m);
      a_heard.emplace_back(q->count, o);
    }
  });
  b_bus.subscribe_all([&](const events::event& e, events::origin o) {
    if (const auto* q = std::get_if<events::bouts_queued>(&e)) {
      std::scoped_lock lock(m);
      b_heard.emplace_back(q->count, o);
    }
  });
  events::postgres_relay a(*a_db, a_bus, schema->url(), "node-a/1/01");
  events::postgres_relay b(*b_db, b_bus, schema->url(), "node-b/2/02");
  a.start();
  b.start();
  // The listeners are up once a notification goes round; until then, send again.
  ASSERT_TRUE(soda::test::wait_for(
      [&] {
        a_bus.publish(events::bouts_queued{7});
        std::this_thread::sleep_for(50ms);
        std::scoped_lock lock(m);
        return !b_heard.empty();
      },
      10));
  a.stop();
  b.stop();
  std::scoped_lock lock(m);
  for (const auto& [count, from] : b_heard) {
    EXPECT_EQ(count, 7);
    EXPECT_EQ(from, events::origin::another_node);
  }
  // a heard only its own (this_node): nothing came back from b.
  for (const auto& [count, from] : a_heard) EXPECT_EQ(from, events::origin::this_node);
}

}  // namespace
