// A league across a kill -9: the server binary is killed in the middle of a
// season, stays down while a round falls due, and is started again on the
// same database. The season must complete with every fixture played exactly
// once: one bout per fixture, one result per bout, no league bout without a
// fixture.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <thread>
#include <vector>

#include "utc_time.hpp"
#include "server_fixture.hpp"

namespace {

using namespace soda::test;
using nlohmann::json;

TEST(LeagueCrash, AKilledServerResumesTheSeasonAndPlaysNoFixtureTwice) {
  temp_dir dir;
  const auto db = dir.path() / "league.db";
  const std::vector<std::string> args = {"--workers", "1", "--no-ladder", "--placement-matches", "0",
                                         "--min-round-interval", "0", "--lease-seconds", "3"};
  std::int64_t id = 0;
  {
    server_process server(db, args);
    const auto token = register_account(server.port(), "alice");
    std::vector<std::int64_t> models;
    for (const char* name : {"inchworm", "caterpillar", "bulldozer", "jelly_blob"}) {
      const auto r = upload(server.port(), token, read_text(project_model_path(name)), name);
      ASSERT_EQ(r.status, 201u) << r.body;
      models.push_back(r.json()["id"].get<std::int64_t>());
    }
    const auto start = std::chrono::floor<std::chrono::milliseconds>(std::chrono::system_clock::now()) +
                       std::chrono::seconds(3);
    const auto c = http_post(server.port(), "/api/leagues",
                             json{{"name", "crash"}, {"seconds", 2}, {"round_interval", 2},
                                  {"start_at", soda::server::format_utc(start)}}
                                 .dump(),
                             bearer(token));
    ASSERT_EQ(c.status, 201u) << c.body;
    id = c.json()["id"].get<std::int64_t>();
    for (auto m : models) {
      ASSERT_EQ(http_post(server.port(), "/api/leagues/" + std::to_string(id) + "/entries",
                          json{{"model_id", m}}.dump(), bearer(token))
                    .status,
                201u);
    }
    // Two rounds in of six: kill it.
    ASSERT_TRUE(wait_for(
        [&] {
          return http_get(server.port(), "/api/leagues/" + std::to_string(id)).json()["current_round"] >= 2;
        },
        120));
    server.kill(SIGKILL);
    EXPECT_EQ(server.wait(), 128 + SIGKILL);
  }
  // Broadcast bouts are running for their whole length, so the kill usually
  // lands in one; bouts played straight are over in milliseconds and may not.
  std::vector<int> interrupted;
  {
    auto raw = open_raw(db);
    EXPECT_EQ(query_int(*raw, "SELECT status = 'running' FROM leagues WHERE id = " + std::to_string(id)), 1);
    EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM league_fixtures"), 12);
    for (const auto& r : raw->run("SELECT id FROM bouts WHERE kind = 'league' AND status = 'running'").rows)
      interrupted.push_back(static_cast<int>(r.int64(0)));
  }
  RecordProperty("interrupted_bouts", static_cast<int>(interrupted.size()));
  // Rounds fall due while nothing runs.
  std::this_thread::sleep_for(std::chrono::seconds(4));

  server_process again(db, args);
  ASSERT_TRUE(wait_for(
      [&] { return http_get(again.port(), "/api/leagues/" + std::to_string(id)).json()["status"] == "done"; },
      240))
      << again.log();
  const auto l = http_get(again.port(), "/api/leagues/" + std::to_string(id)).json();
  for (const auto& s : l["standings"]) EXPECT_EQ(s["played"], 6);
  again.kill(SIGTERM);
  EXPECT_EQ(again.wait(), 0) << again.log();

  auto raw = open_raw(db);
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM league_fixtures WHERE bout_id IS NULL"), 0);
  EXPECT_EQ(query_int(*raw, "SELECT count(DISTINCT bout_id) FROM league_fixtures"), 12);
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM bouts WHERE kind = 'league'"), 12);
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM bouts WHERE kind = 'league' AND status = 'done'"), 12);
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM bouts b WHERE kind = 'league' AND NOT EXISTS "
                       "(SELECT 1 FROM league_fixtures f WHERE f.bout_id = b.id)"),
            0);
  // An interrupted bout was played again under the same row and link.
  for (int bout : interrupted) {
    const auto b = std::to_string(bout);
    EXPECT_EQ(query_int(*raw, "SELECT attempts FROM bouts WHERE id = " + b), 2) << "bout " << b;
    EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM league_fixtures WHERE bout_id = " + b), 1) << "bout " << b;
  }
  // Each bout is the fixture it is linked to.
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM league_fixtures f JOIN bouts b ON b.id = f.bout_id "
                       "WHERE b.left_id <> f.left_id OR b.right_id <> f.right_id"),
            0);
}

}  // namespace
