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
  b.spec = {storage::bout_kind::ladder, 3, 4, soda::ruleset::classic, 60, soda::direction::inverted,
            soda::direction::automatic, 11, true};
  b.match_id = 5;
  b.leg = 2;
  b.priority = 3;
  b.left_name = "a\"b";
  b.right_name = "ünïcode";
  b.status = storage::bout_status::done;
  b.attempts = 2;
  b.created = "2026-12-22T12:00:00.000Z";
  b.started = "2026-12-22T12:00:01.000Z";
  b.result = storage::stored_result{-3, soda::winner::right, 3001, 17, 0.1 + 0.2, "00ff00ff00ff00ff",
                                    true, false, false, true, 2};
  // The whole record travels: the receiver reads nothing back.
  const auto stored = std::get<events::bout_stored>(round_trip(events::bout_stored{b, true}));
  EXPECT_EQ(stored.bout.id, 7);
  EXPECT_EQ(stored.bout.spec.ruleset, soda::ruleset::classic);
  EXPECT_EQ(stored.bout.spec.left_dir, soda::direction::inverted);
  EXPECT_EQ(stored.bout.spec.requested_by, 11);
  EXPECT_TRUE(stored.bout.spec.live);
  EXPECT_EQ(stored.bout.match_id, 5);
  EXPECT_EQ(stored.bout.leg, 2);
  EXPECT_EQ(stored.bout.left_name, "a\"b");
  EXPECT_EQ(stored.bout.right_name, "ünïcode");
  EXPECT_EQ(stored.bout.attempts, 2);
  EXPECT_FALSE(stored.bout.finished.has_value());
  ASSERT_TRUE(stored.bout.result.has_value());
  EXPECT_EQ(stored.bout.result->winner, soda::winner::right);
  EXPECT_EQ(stored.bout.result->contact_x, 0.1 + 0.2);  // bit for bit
  EXPECT_EQ(stored.bout.result->trajectory_hash, "00ff00ff00ff00ff");
  EXPECT_TRUE(stored.bout.result->right_mirrored);
  EXPECT_EQ(stored.bout.result->tunnelled, 2);
  EXPECT_TRUE(stored.match_completed);
  // A record too long for one notification goes as its id: read back.
  storage::bout_record failed;
  failed.id = 7;
  failed.status = storage::bout_status::failed;
  failed.error = std::string(9000, 'x');
  const auto payload = events::encode(events::bout_stored{failed, false}, "node-a/1/ff");
  EXPECT_LT(payload.size(), 8000u);
  const auto long_one = std::get<events::bout_stored>(round_trip(events::bout_stored{failed, false}));
  EXPECT_EQ(long_one.bout.status, storage::bout_status::done);  // as read back, not as sent
  EXPECT_FALSE(long_one.bout.error.has_value());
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
  storage::bout_record live;
  live.id = 9;
  live.status = storage::bout_status::running;
  live.broadcast_start = "2026-12-22T12:30:00.000Z";
  const auto started = std::get<events::broadcast_started>(round_trip(events::broadcast_started{live}));
  EXPECT_EQ(started.bout.id, 9);
  EXPECT_EQ(started.bout.broadcast_start, "2026-12-22T12:30:00.000Z");  // as sent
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
                          // a record that does not parse is read back: bout 8 is not stored
                          R"({"node":"n","event":"bout_stored","bout":8,"match_completed":false,"record":{"id":8}})",
                          R"({"node":"n","event":"league_changed","league":"4","change":"created"})"}) {
    EXPECT_FALSE(events::decode(bad, stored_bout).has_value()) << bad;
  }
}

}  // namespace
