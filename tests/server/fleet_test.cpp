// A fleet on one PostgreSQL database, as separate server processes: an api
// node and two workers (docs/scale.md). Workers serve only their ops
// endpoints; the api node, which plays nothing, sees the ladder the workers
// play through relayed events; a worker killed with kill -9 mid-bout loses
// nothing, since its bouts' leases end and the other worker plays them; no
// bout is stored twice. PostgreSQL only (a SQLite file is one process's).
#include <gtest/gtest.h>

#include <signal.h>

#include <regex>
#include <set>

#include "server_fixture.hpp"

namespace {

using namespace soda::test;

std::int64_t fleet_count(const std::filesystem::path& db, const std::string& sql) {
  return query_int(*open_raw(db), sql);
}

// The done bouts this process counted (its /metrics).
long done_bouts(unsigned short port) {
  const auto text = http_get(port, "/metrics").body;
  static const std::regex line(R"re(sodasumo_bouts_total\{kind="[a-z]+",status="done"\} (\d+))re");
  long total = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
    total += std::stol((*it)[1].str());
  }
  return total;
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(Fleet, AnApiNodeAndTwoWorkersShareTheLadderAndAKilledWorkerLosesNothing) {
  if (!testing_postgres()) GTEST_SKIP() << "a fleet needs PostgreSQL (SODASUMO_TEST_POSTGRES)";
  temp_dir dir;
  const auto db = dir.path() / "fleet.db";
  // Long bouts (600 s, some hundred ms of play), so the kill lands inside one.
  const std::vector<std::string> common = {"--seconds", "600", "--placement-matches", "2", "--lease-seconds", "3",
                                           "--seed-models", SODA_PROJECT_MODELS};
  server_process api(db, with(common, {"--role", "api", "--node-name", "api-1"}));
  auto w1 = std::make_unique<server_process>(db, with(common, {"--role", "worker", "--workers", "1",
                                                               "--node-name", "worker-1"}));
  server_process w2(db, with(common, {"--role", "worker", "--workers", "1", "--node-name", "worker-2"}));

  // A worker answers its orchestrator only.
  const auto refused = http_get(w2.port(), "/api/ladder");
  EXPECT_EQ(refused.status, 404u);
  EXPECT_EQ(refused.json()["error"]["code"], "worker_node") << refused.body;
  EXPECT_EQ(http_get(w2.port(), "/healthz").status, 200u);
  ASSERT_TRUE(wait_for([&] { return http_get(api.port(), "/api/ladder").json()["total"] == 13; }, 60));

  // Both workers play (one matchmaker books for both).
  ASSERT_TRUE(wait_for([&] { return done_bouts(w1->port()) >= 2 && done_bouts(w2.port()) >= 2; }, 120))
      << api.log();
  EXPECT_EQ(done_bouts(api.port()), 0);

  // Kill worker-1 while it holds a bout.
  ASSERT_TRUE(wait_for(
      [&] {
        return fleet_count(db, "SELECT count(*) FROM bouts WHERE status = 'running' AND lease_holder LIKE 'worker-1/%'") > 0;
      },
      120));
  w1->kill(SIGKILL);
  EXPECT_EQ(w1->wait(), 128 + SIGKILL);
  std::set<std::int64_t> interrupted;
  for (const auto& r :
       open_raw(db)->run("SELECT id FROM bouts WHERE status = 'running' AND lease_holder LIKE 'worker-1/%'").rows) {
    interrupted.insert(r.int64(0));
  }
  ASSERT_FALSE(interrupted.empty()) << "the kill landed between two bouts";
  w1.reset();
  // Its bouts come back when their leases end, and worker-2 plays them.
  for (const auto id : interrupted) {
    EXPECT_TRUE(wait_for([&] { return fleet_count(db, "SELECT count(*) FROM bouts WHERE status = 'done' AND id = " +
                                                    std::to_string(id)) == 1; },
                         60))
        << "bout " << id;
    EXPECT_EQ(fleet_count(db, "SELECT attempts FROM bouts WHERE id = " + std::to_string(id)), 2);
  }

  // A challenge asked of the api node is played by the worker left.
  const auto token = register_account(api.port(), "alice");
  const auto a = http_get(api.port(), "/api/ladder").json()["ladder"][0]["model"]["id"];
  const auto b = http_get(api.port(), "/api/ladder").json()["ladder"][1]["model"]["id"];
  const auto asked = http_post(api.port(), "/api/bouts", nlohmann::json{{"left", a}, {"right", b}, {"seconds", 5}}.dump(),
                               bearer(token));
  ASSERT_EQ(asked.status, 202u) << asked.body;
  const auto id = asked.json()["id"].get<long long>();
  EXPECT_TRUE(wait_for([&] { return http_get(api.port(), "/api/bouts/" + std::to_string(id)).json()["status"] == "done"; },
                       60));

  // The api node's ladder shows what the workers stored: every done match
  // counted once for each of its two models.
  w2.kill(SIGTERM);
  EXPECT_EQ(w2.wait(), 0);
  const auto done_matches = fleet_count(db, "SELECT count(*) FROM matches WHERE status = 'done'");
  EXPECT_GT(done_matches, 0);
  long shown = 0;
  std::string last;
  EXPECT_TRUE(wait_for(
      [&] {
        shown = 0;
        const auto page = http_get(api.port(), "/api/ladder?limit=50");
        last = page.body.substr(0, 300);
        const auto body = page.json();
        for (const auto& m : body["ladder"]) {
          shown += m["matches"].get<long>();
        }
        return shown == 2 * done_matches;
      },
      30))
      << shown << " model matches shown, " << done_matches << " matches done, "
      << fleet_count(db, "SELECT CAST(sum(matches) AS bigint) FROM models") << " stored: " << last;
  api.kill(SIGTERM);
  EXPECT_EQ(api.wait(), 0);

  // Nothing running, nothing stored twice.
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM bouts WHERE status = 'running'"), 0);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM matches m WHERE status = 'done' AND "
                      "(SELECT count(*) FROM bouts b WHERE b.match_id = m.id AND b.status = 'done') <> 2"),
            0);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM (SELECT pairing_id FROM matches WHERE status = 'done' "
                      "GROUP BY pairing_id HAVING count(*) > 1) AS twice"),
            0);
}

TEST(Fleet, ARoleOtherThanAllNeedsPostgres) {
  temp_dir dir;
  const std::string binary = SODA_SERVER_BINARY;
  const std::string command = binary + " --db " + (dir.path() / "one.db").string() + " --role worker 2>" +
                              (dir.path() / "err").string();
  const int rc = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(read_text(dir.path() / "err").find("needs a postgresql:// database"), std::string::npos);
}

}  // namespace
