// The server binary as a child process: kill -9 and SIGTERM in the middle of
// bouts, then a restart on the same database. No result may be lost or
// written twice, and the ladder's counters must agree with its matches.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <set>
#include <sstream>

#include "server_fixture.hpp"

namespace {

using namespace soda::test;

// The ladder's invariants, checked straight on the rows.
// After a kill -9 bouts may be left running (on SQLite the next start
// requeues them, on PostgreSQL their leases' end does);
// after a clean stop none is.
void expect_consistent_ladder(const std::filesystem::path& db_path, bool stopped_cleanly) {
  auto raw = open_raw(db_path);
  auto& db = *raw;
  if (stopped_cleanly) {
    EXPECT_EQ(query_int(db, "SELECT count(*) FROM bouts WHERE status = 'running'"), 0);
  }
  // Every rated match has exactly its two legs done.
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM matches m WHERE status = 'done' AND "
                      "(SELECT count(*) FROM bouts b WHERE b.match_id = m.id AND b.status = 'done') <> 2"),
            0);
  // Each pairing has one fact at most, and every done match is its pairing's.
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM (SELECT pairing_id FROM matches WHERE status = 'done' "
                      "GROUP BY pairing_id HAVING count(*) > 1) AS twice"),
            0);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM matches m WHERE status = 'done' AND NOT EXISTS "
                      "(SELECT 1 FROM pairings p WHERE p.match_id = m.id AND p.status = 'done')"),
            0);
  // A crash may land between a fact and its refit (the next start refits);
  // after a clean stop each model's counters are exactly its done matches.
  if (!stopped_cleanly) return;
  const auto rows = db.run(
                      "SELECT id, matches, wins, draws, losses, "
                      "(SELECT count(*) FROM matches x WHERE x.status = 'done' AND (x.a_id = m.id OR x.b_id = m.id)), "
                      "(SELECT count(*) FROM matches x WHERE x.status = 'done' AND "
                      "((x.a_id = m.id AND x.outcome = 1) OR (x.b_id = m.id AND x.outcome = 0))) "
                      "FROM models m").rows;
  int models = 0;
  for (const auto& q : rows) {
    ++models;
    const auto matches = q.int64(1);
    EXPECT_EQ(matches, q.int64(5)) << "model " << q.int64(0);
    EXPECT_EQ(q.int64(2), q.int64(6)) << "model " << q.int64(0);
    EXPECT_EQ(q.int64(2) + q.int64(3) + q.int64(4), matches);
  }
  EXPECT_GT(models, 0);
}

TEST(Crash, KillNineInTheMiddleOfBoutsLosesNoResultAndWritesNoneTwice) {
  temp_dir dir;
  const auto db = dir.path() / "crash.db";
  constexpr int bouts = 8;
  std::vector<int> ids;
  {
    server_process server(db, {"--workers", "1", "--no-ladder", "--placement-matches", "0", "--lease-seconds", "3"});
    const auto token = register_account(server.port(), "alice");
    const auto a = upload(server.port(), token, read_text(project_model_path("inchworm"))).json()["id"];
    const auto b = upload(server.port(), token, read_text(project_model_path("caterpillar"))).json()["id"];
    // The longest bouts there are, so a kill lands inside one, not between two.
    for (int i = 0; i < bouts; ++i) {
      const auto r = http_post(server.port(), "/api/bouts",
                               nlohmann::json{{"left", a}, {"right", b}, {"seconds", 600}}.dump(),
                               bearer(token));
      ASSERT_EQ(r.status, 202u) << r.body;
      ids.push_back(r.json()["id"].get<int>());
    }
    server.kill(SIGKILL);
    server.wait();
  }
  // Kill the server while a bout runs. The kill can still land in the
  // microseconds between two bouts, so try up to three times.
  std::set<int> interrupted;
  for (int attempt = 0; attempt < 3 && interrupted.empty(); ++attempt) {
    server_process server(db, {"--workers", "1", "--no-ladder", "--lease-seconds", "3"});
    ASSERT_TRUE(wait_for(
        [&] {
          const auto list = http_get(server.port(), "/api/bouts?limit=50").json()["bouts"];
          int done = 0;
          bool running = false;
          for (const auto& bout : list) {
            done += bout["status"] == "done";
            running = running || bout["status"] == "running";
          }
          return done > attempt && running;
        },
        300));
    server.kill(SIGKILL);
    EXPECT_EQ(server.wait(), 128 + SIGKILL);
    for (const auto& r : open_raw(db)->run("SELECT id FROM bouts WHERE status = 'running'").rows)
      interrupted.insert(static_cast<int>(r.int64(0)));
  }
  // On PostgreSQL a bout the first kill interrupted may still be running
  // (its lease not yet over) when a later kill comes.
  ASSERT_GE(interrupted.size(), 1u);

  server_process again(db, {"--workers", "2", "--no-ladder", "--lease-seconds", "3"});
  ASSERT_TRUE(wait_for(
      [&] {
        for (int id : ids) {
          if (http_get(again.port(), "/api/bouts/" + std::to_string(id)).json()["status"] != "done") return false;
        }
        return true;
      },
      180));
  // The same settings give the same bout: every result agrees, the re-run one included.
  std::set<std::string> hashes;
  for (int id : ids) {
    const auto bout = http_get(again.port(), "/api/bouts/" + std::to_string(id)).json();
    hashes.insert(bout["result"]["trajectory_hash"].get<std::string>());
  }
  EXPECT_EQ(hashes.size(), 1u);
  again.kill(SIGTERM);
  EXPECT_EQ(again.wait(), 0) << again.log();

  auto raw = open_raw(db);
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM bouts WHERE status = 'done'"), bouts);
  for (int id : interrupted) {
    EXPECT_GE(query_int(*raw, "SELECT attempts FROM bouts WHERE id = " + std::to_string(id)), 2);
  }
}

TEST(Crash, TheLadderSurvivesKillNineAndStopsCleanlyOnSigterm) {
  temp_dir dir;
  const auto db = dir.path() / "ladder.db";
  const std::vector<std::string> args = {"--workers", "2", "--seconds", "15", "--placement-matches", "2",
                                         "--lease-seconds", "3", "--seed-models", SODA_PROJECT_MODELS};
  std::int64_t before = 0, interrupted = 0;
  {
    server_process server(db, args);
    ASSERT_TRUE(wait_for([&] { return http_get(server.port(), "/api/ladder").json()["total"] == 13; }, 30));
    // Let some matches finish, then crash mid-ladder.
    ASSERT_TRUE(wait_for(
        [&] {
          auto raw = open_raw(db);
          return query_int(*raw, "SELECT count(*) FROM matches WHERE status = 'done'") >= 4;
        },
        120));
    server.kill(SIGKILL);
    server.wait();
    auto raw = open_raw(db);
    before = query_int(*raw, "SELECT count(*) FROM matches WHERE status = 'done'");
    // Headless bouts take milliseconds, so the kill may land between two.
    interrupted = query_int(*raw, "SELECT count(*) FROM bouts WHERE status = 'running'");
  }
  RecordProperty("interrupted_bouts", static_cast<int>(interrupted));
  expect_consistent_ladder(db, false);
  {
    server_process server(db, args);
    if (interrupted > 0) {
      EXPECT_TRUE(wait_for([&] { return server.log().find("back in the queue") != std::string::npos; }, 30))
          << server.log();
    }
    ASSERT_TRUE(wait_for(
        [&] {
          auto raw = open_raw(db);
          return query_int(*raw, "SELECT count(*) FROM matches WHERE status = 'done'") >= before + 4;
        },
        120));
    server.kill(SIGTERM);
    EXPECT_EQ(server.wait(), 0) << server.log();
    EXPECT_NE(server.log().find("stopped"), std::string::npos);
  }
  expect_consistent_ladder(db, true);
  auto raw = open_raw(db);
  // The seed ran twice but uploaded each creature once.
  EXPECT_EQ(query_int(*raw, "SELECT count(*) FROM models"), 13);
}

}  // namespace
