// A fleet on one PostgreSQL database, as separate server processes: two api
// nodes and two workers (docs/scale.md), with the ladder and a league running.
// Workers serve only their ops endpoints; the api nodes, which play nothing
// queued, see what the workers store through relayed events. An api node
// killed with kill -9 mid-broadcast leaves its viewer to reconnect to the
// other, which plays the bout itself from the stored start and shows it
// through to the stored result. A worker killed mid-bout loses nothing: its
// bouts' leases end and the other worker plays them. The league completes;
// no bout is stored twice; a new api node shows the same ladder.
// PostgreSQL only (a SQLite file is one process's).
#include <gtest/gtest.h>

#include <signal.h>

#include <set>
#include <sstream>

#include "bouts/bout_runner.hpp"
#include "server_fixture.hpp"
#include "soda/replay.hpp"
#include "test_websocket.hpp"
#include "utc_time.hpp"

namespace {

using namespace soda::test;

std::int64_t fleet_count(const std::filesystem::path& db, const std::string& sql) {
  return query_int(*open_raw(db), sql);
}

// The done bouts this process counted (its /metrics).
long done_bouts(unsigned short port) {
  const auto text = http_get(port, "/metrics").body;
  long total = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("sodasumo_bouts_total{") && line.find("status=\"done\"} ") != std::string::npos) {
      total += std::stol(line.substr(line.rfind(' ') + 1));
    }
  }
  return total;
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// What a viewer saw of a bout: its `bout` message, the first and last frame
// records, and the positions decoded up to the trailer.
struct viewed {
  std::optional<nlohmann::json> hello, result;
  int first_frame = 0, last_frame = 0, frame_records = 0;
  bool trailer = false;
  soda::replay_stream_decoder decoder;
  std::string error;
  std::chrono::system_clock::time_point result_at;
};

// Reads until the result, or until `stop_after` frame records when given.
void view(ws_viewer& v, viewed& seen, std::optional<int> stop_after = std::nullopt) {
  while (auto m = v.read(std::chrono::seconds(30))) {
    if (!m->binary) {
      const auto j = m->json();
      if (j.value("type", "") == "bout") seen.hello = j;
      if (j.value("type", "") == "result") {
        seen.result = j;
        seen.result_at = std::chrono::system_clock::now();
        return;
      }
      continue;
    }
    std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(m->data.data()), m->data.size());
    if (!seen.decoder.has_header()) {
      if (auto ok = seen.decoder.accept_header(bytes); !ok) seen.error = ok.error().to_string();
      continue;
    }
    const auto kind = seen.decoder.accept_record(bytes);
    if (!kind) {
      seen.error = kind.error().to_string();
      return;
    }
    if (*kind == soda::record_kind::trailer) {
      seen.trailer = true;
      continue;
    }
    if (seen.frame_records++ == 0) seen.first_frame = seen.decoder.frame();
    seen.last_frame = seen.decoder.frame();
    if (stop_after && seen.frame_records >= *stop_after) return;
  }
}

TEST(Fleet, TwoApiNodesAndTwoWorkersRunTheLadderAndALeagueThroughAKilledWorkerAndApiNode) {
  if (!testing_postgres()) GTEST_SKIP() << "a fleet needs PostgreSQL (SODASUMO_TEST_POSTGRES)";
  temp_dir dir;
  const auto db = dir.path() / "fleet.db";
  // Long ladder bouts (600 s, some hundred ms of play), so a kill lands inside one.
  const std::vector<std::string> common = {"--seconds", "600", "--placement-matches", "2", "--lease-seconds", "3",
                                           "--min-round-interval", "0"};
  auto api1 = std::make_unique<server_process>(db, with(common, {"--role", "api", "--node-name", "api-1"}));
  server_process api2(db, with(common, {"--role", "api", "--node-name", "api-2"}));
  auto w1 = std::make_unique<server_process>(db, with(common, {"--role", "worker", "--workers", "1",
                                                               "--node-name", "worker-1"}));
  server_process w2(db, with(common, {"--role", "worker", "--workers", "1", "--node-name", "worker-2"}));

  // A worker answers its orchestrator only.
  const auto refused = http_get(w2.port(), "/api/ladder");
  EXPECT_EQ(refused.status, 404u);
  EXPECT_EQ(refused.json()["error"]["code"], "worker_node") << refused.body;
  EXPECT_EQ(http_get(w2.port(), "/healthz").status, 200u);

  // Models uploaded on one api node; a league made and entered on the other.
  const auto token = register_account(api1->port(), "alice");
  std::vector<long long> models;
  for (const char* name : {"inchworm", "caterpillar", "bulldozer", "jelly_blob", "crab_scuttler", "big_wheel"}) {
    const auto r = upload(api1->port(), token, read_text(project_model_path(name)), name);
    ASSERT_EQ(r.status, 201u) << r.body;
    models.push_back(r.json()["id"].get<long long>());
  }
  const auto start = std::chrono::floor<std::chrono::milliseconds>(std::chrono::system_clock::now()) +
                     std::chrono::seconds(3);
  const auto made = http_post(api2.port(), "/api/leagues",
                              nlohmann::json{{"name", "fleet"}, {"seconds", 2}, {"round_interval", 2},
                                             {"start_at", soda::server::format_utc(start)}}
                                  .dump(),
                              bearer(token));
  ASSERT_EQ(made.status, 201u) << made.body;
  const auto league = "/api/leagues/" + std::to_string(made.json()["id"].get<long long>());
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(http_post(api2.port(), league + "/entries", nlohmann::json{{"model_id", models[i]}}.dump(),
                        bearer(token))
                  .status,
              201u);
  }

  // Both workers play (one matchmaker books for both); the api nodes play nothing.
  ASSERT_TRUE(wait_for([&] { return done_bouts(w1->port()) >= 2 && done_bouts(w2.port()) >= 2; }, 120))
      << api1->log();
  EXPECT_EQ(done_bouts(api1->port()) + done_bouts(api2.port()), 0);

  // Kill api-1 while its viewer watches a league bout's broadcast, just begun;
  // the viewer reconnects to api-2 and sees it through to the stored result.
  std::string league_bout;
  ASSERT_TRUE(wait_for(
      [&] {
        const auto r = open_raw(db)->run(
            "SELECT id, broadcast_start FROM bouts WHERE kind = 'league' AND status = 'running' AND "
            "broadcast_start IS NOT NULL ORDER BY broadcast_start DESC LIMIT 1");
        if (r.empty()) return false;
        const auto began = soda::server::parse_utc(r.front().text(1));
        if (!began || std::chrono::system_clock::now() - *began > std::chrono::milliseconds(400)) return false;
        league_bout = std::to_string(r.front().int64(0));
        return true;
      },
      120))
      << api1->log();
  viewed on_api1, on_api2;
  {
    ws_viewer v(api1->port(), "/api/bouts/" + league_bout + "/live");
    view(v, on_api1, 10);
  }
  ASSERT_EQ(on_api1.frame_records, 10) << on_api1.error;
  EXPECT_EQ((*on_api1.hello)["mode"], "live");
  api1->kill(SIGKILL);
  EXPECT_EQ(api1->wait(), 128 + SIGKILL);
  api1.reset();
  {
    ws_viewer v(api2.port(), "/api/bouts/" + league_bout + "/live");
    view(v, on_api2);
  }
  ASSERT_TRUE(on_api2.result.has_value()) << on_api2.error << api2.log();
  EXPECT_EQ((*on_api2.hello)["mode"], "live");
  EXPECT_TRUE(on_api2.trailer);
  const auto league_result = http_get(api2.port(), "/api/bouts/" + league_bout).json();
  EXPECT_EQ((*on_api2.result)["bout"]["result"], league_result["result"]);
  EXPECT_EQ(on_api2.last_frame, league_result["result"]["frames"]);

  // Kill worker-1 while it holds a bout.
  const std::string held_by_w1 = "SELECT count(*) FROM bouts WHERE status = 'running' AND lease_holder LIKE 'worker-1/%'";
  ASSERT_TRUE(wait_for([&] { return fleet_count(db, held_by_w1) > 0; }, 120));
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
    const auto done = "SELECT count(*) FROM bouts WHERE status = 'done' AND id = " + std::to_string(id);
    EXPECT_TRUE(wait_for([&] { return fleet_count(db, done) == 1; }, 60)) << "bout " << id;
    EXPECT_EQ(fleet_count(db, "SELECT attempts FROM bouts WHERE id = " + std::to_string(id)), 2);
  }

  // A challenge asked of an api node is played by the worker left.
  const auto asked = http_post(api2.port(), "/api/bouts",
                               nlohmann::json{{"left", models[4]}, {"right", models[5]}, {"seconds", 5}}.dump(),
                               bearer(token));
  ASSERT_EQ(asked.status, 202u) << asked.body;
  const auto bout = "/api/bouts/" + std::to_string(asked.json()["id"].get<long long>());
  EXPECT_TRUE(wait_for([&] { return http_get(api2.port(), bout).json()["status"] == "done"; }, 60));

  // The league completes: every fixture played once, whoever played it.
  ASSERT_TRUE(wait_for([&] { return http_get(api2.port(), league).json()["status"] == "done"; }, 240))
      << http_get(api2.port(), league).body;
  for (const auto& standing : http_get(api2.port(), league).json()["standings"]) EXPECT_EQ(standing["played"], 6);
  EXPECT_EQ(fleet_count(db, "SELECT count(DISTINCT bout_id) FROM league_fixtures"), 12);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM bouts WHERE kind = 'league' AND status = 'done'"), 12);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM bouts WHERE kind = 'league'"), 12);

  // Each api node's ladder shows what the workers stored: every done match
  // counted once for each of its two models.
  w2.kill(SIGTERM);
  EXPECT_EQ(w2.wait(), 0);
  const auto done_matches = fleet_count(db, "SELECT count(*) FROM matches WHERE status = 'done'");
  EXPECT_GT(done_matches, 0);
  // A new api node (api-1's replacement) shows the same ladder as api-2.
  server_process api3(db, with(common, {"--role", "api", "--node-name", "api-3"}));
  for (auto* api : {&api2, &api3}) {
    long shown = 0;
    EXPECT_TRUE(wait_for(
        [&] {
          shown = 0;
          const auto body = http_get(api->port(), "/api/ladder?limit=50").json();
          for (const auto& m : body["ladder"]) shown += m["matches"].get<long>();
          return shown == 2 * done_matches;
        },
        30))
        << shown << " model matches shown, " << done_matches << " matches done";
    api->kill(SIGTERM);
    EXPECT_EQ(api->wait(), 0);
  }

  // Nothing running, nothing stored twice.
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM bouts WHERE status = 'running'"), 0);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM matches m WHERE status = 'done' AND "
                            "(SELECT count(*) FROM bouts b WHERE b.match_id = m.id AND b.status = 'done') <> 2"),
            0);
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM (SELECT pairing_id FROM matches WHERE status = 'done' "
                            "GROUP BY pairing_id HAVING count(*) > 1) AS twice"),
            0);
}

TEST(Fleet, AViewerWhoseApiNodeDiesMidBroadcastSeesItThroughOnTheOther) {
  if (!testing_postgres()) GTEST_SKIP() << "a fleet needs PostgreSQL (SODASUMO_TEST_POSTGRES)";
  temp_dir dir;
  const auto db = dir.path() / "fleet.db";
  const std::vector<std::string> common = {"--lease-seconds", "3", "--no-ladder"};
  auto api1 = std::make_unique<server_process>(db, with(common, {"--role", "api", "--node-name", "api-1"}));
  server_process api2(db, with(common, {"--role", "api", "--node-name", "api-2"}));
  server_process worker(db, with(common, {"--role", "worker", "--workers", "1", "--node-name", "worker"}));

  const auto token = register_account(api1->port(), "carol");
  std::vector<long long> models;
  for (const char* name : {"inchworm", "caterpillar"}) {
    const auto r = upload(api1->port(), token, read_text(project_model_path(name)), name);
    ASSERT_EQ(r.status, 201u) << r.body;
    models.push_back(r.json()["id"].get<long long>());
  }
  // Both api nodes' TVs, idle until the bout starts.
  ws_viewer tv1(api1->port(), "/api/tv");
  ws_viewer tv2(api2.port(), "/api/tv");
  const int seconds = 6;
  const auto asked = http_post(api1->port(), "/api/bouts",
                               nlohmann::json{{"left", models[0]}, {"right", models[1]}, {"seconds", seconds},
                                              {"live", true}}
                                   .dump(),
                               bearer(token));
  ASSERT_EQ(asked.status, 202u) << asked.body;
  const auto id = std::to_string(asked.json()["id"].get<long long>());

  // A second and a half of it on api-1, which no worker runs on: it plays the
  // bout itself from the start the worker stored.
  viewed before;
  {
    ws_viewer v(api1->port(), "/api/bouts/" + id + "/live", 0, token);
    view(v, before, 75);
  }
  ASSERT_TRUE(before.error.empty()) << before.error;
  ASSERT_TRUE(before.hello.has_value());
  EXPECT_EQ((*before.hello)["mode"], "live");
  ASSERT_EQ(before.frame_records, 75) << api1->log();
  // Each TV chose it, as each node knows of the same broadcasts.
  for (auto* tv : {&tv1, &tv2}) {
    std::optional<nlohmann::json> shows;
    while (auto m = tv->read(std::chrono::seconds(10))) {
      if (!m->binary && m->json().value("type", "") == "bout") {
        shows = m->json();
        break;
      }
    }
    ASSERT_TRUE(shows.has_value());
    EXPECT_EQ(std::to_string((*shows)["bout"]["id"].get<long long>()), id);
  }
  api1->kill(SIGKILL);
  EXPECT_EQ(api1->wait(), 128 + SIGKILL);
  api1.reset();

  // The other api node shows it from where it is now, to the worker's result.
  viewed after;
  {
    ws_viewer v(api2.port(), "/api/bouts/" + id + "/live");
    view(v, after);
  }
  ASSERT_TRUE(after.error.empty()) << after.error;
  ASSERT_TRUE(after.hello.has_value()) << api2.log();
  EXPECT_EQ((*after.hello)["mode"], "live");
  ASSERT_TRUE(after.result.has_value()) << api2.log();
  EXPECT_TRUE(after.trailer);
  // It went on: from the keyframe before where the bout had got to, not from frame 1.
  EXPECT_GE(after.first_frame, before.last_frame - soda::default_keyframe_interval);
  EXPECT_GT(after.first_frame, 1);

  const auto stored = http_get(api2.port(), "/api/bouts/" + id).json();
  ASSERT_EQ(stored["status"], "done") << stored.dump();
  const int frames = stored["result"]["frames"].get<int>();
  EXPECT_EQ(after.last_frame, frames);
  EXPECT_EQ((*after.result)["bout"]["result"], stored["result"]);
  ASSERT_TRUE(after.decoder.result().has_value());
  EXPECT_EQ(soda::server::bouts::hash_hex(after.decoder.result()->trajectory_hash),
            stored["result"]["trajectory_hash"]);
  // api-2's own frames are the bout's: its last frame is the replay's.
  const auto file = http_get(api2.port(), "/api/bouts/" + id + "/replay");
  ASSERT_EQ(file.status, 200u) << file.body;
  const auto replay = soda::decode_replay(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(file.body.data()), file.body.size()));
  ASSERT_TRUE(replay.has_value());
  const auto last = replay->at(frames);
  const auto shown = after.decoder.positions();
  EXPECT_TRUE(std::equal(last.left.x.begin(), last.left.x.end(), shown.left_x.begin(), shown.left_x.end()));
  EXPECT_TRUE(std::equal(last.right.y.begin(), last.right.y.end(), shown.right_y.begin(), shown.right_y.end()));

  // Played once, by the worker; and its result came with the last frame's time.
  EXPECT_EQ(fleet_count(db, "SELECT attempts FROM bouts WHERE id = " + id), 1);
  const auto start = soda::server::parse_utc(
      open_raw(db)->run("SELECT broadcast_start FROM bouts WHERE id = " + id).front().text(0));
  ASSERT_TRUE(start.has_value());
  EXPECT_GE(after.result_at, *start + std::chrono::milliseconds(20 * frames) - std::chrono::milliseconds(100));
  EXPECT_EQ(fleet_count(db, "SELECT count(*) FROM bouts WHERE status = 'running'"), 0);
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
