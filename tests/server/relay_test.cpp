// The relay's wire form (events/postgres_relay.hpp): every event a node sends
// decodes on another node to the same event, and a payload that is not one
// is refused, not guessed at.
#include <gtest/gtest.h>

#include "events/postgres_relay.hpp"

namespace {

namespace events = soda::server::events;
namespace storage = soda::server::storage;

std::optional<storage::bout_record> stored_bout(storage::row_id id) {
  storage::bout_record b;
  b.id = id;
  if (id == 7) {
    b.status = storage::bout_status::done;
  } else if (id == 9) {
    b.status = storage::bout_status::running;
    b.broadcast_start = "2026-12-22T12:00:00.000Z";
  } else if (id != 10) {  // 10: running, not broadcast
    return std::nullopt;
  }
  return b;
}

events::event round_trip(const events::event& e) {
  const auto r = events::decode(events::encode(e, "node-a/1/ff"), stored_bout);
  EXPECT_TRUE(r.has_value());
  if (!r) return events::bouts_queued{};
  EXPECT_EQ(r->node, "node-a/1/ff");
  return r->what;
}

TEST(RelayWire, EveryEventDecodesToItself) {
  storage::bout_record b;
  b.id = 7;
  const auto stored = std::get<events::bout_stored>(round_trip(events::bout_stored{b, true}));
  EXPECT_EQ(stored.bout.id, 7);
  EXPECT_EQ(stored.bout.status, storage::bout_status::done);  // as read back, not as sent
  EXPECT_TRUE(stored.match_completed);
  EXPECT_EQ(std::get<events::bouts_queued>(round_trip(events::bouts_queued{3})).count, 3);
  const auto model = std::get<events::model_changed>(
      round_trip(events::model_changed{12, events::model_change::natural_direction}));
  EXPECT_EQ(model.model_id, 12);
  EXPECT_EQ(model.change, events::model_change::natural_direction);
  const auto league =
      std::get<events::league_changed>(round_trip(events::league_changed{4, events::league_change::entered}));
  EXPECT_EQ(league.league_id, 4);
  EXPECT_EQ(league.change, events::league_change::entered);
  const auto pass = std::get<events::league_changed>(
      round_trip(events::league_changed{std::nullopt, events::league_change::advanced}));
  EXPECT_FALSE(pass.league_id.has_value());
  b.id = 9;
  const auto started = std::get<events::broadcast_started>(round_trip(events::broadcast_started{b}));
  EXPECT_EQ(started.bout.id, 9);
  EXPECT_EQ(started.bout.broadcast_start, "2026-12-22T12:00:00.000Z");  // as read back
  EXPECT_EQ(std::get<events::ladder_changed>(round_trip(events::ladder_changed{events::ladder_change::booked})).change,
            events::ladder_change::booked);
}

TEST(RelayWire, APayloadThatIsNotAnEventIsRefused) {
  for (const char* bad : {"", "{", "[]", R"({"event":"bouts_queued","count":1})",
                          R"({"node":"n","event":"nope"})", R"({"node":"n","event":"bouts_queued","count":0})",
                          R"({"node":"n","event":"model_changed","model":5,"change":"eaten"})",
                          R"({"node":"n","event":"model_changed","model":-5,"change":"uploaded"})",
                          R"({"node":"n","event":"bout_stored","bout":8,"match_completed":false})",
                          R"({"node":"n","event":"bout_stored","bout":7})",
                          R"({"node":"n","event":"broadcast_started","bout":8})",
                          R"({"node":"n","event":"broadcast_started","bout":10})",
                          R"({"node":"n","event":"league_changed","league":"4","change":"created"})"}) {
    EXPECT_FALSE(events::decode(bad, stored_bout).has_value()) << bad;
  }
}

}  // namespace
