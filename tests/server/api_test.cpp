// The real server in-process on a loopback port, driven over real HTTP.
#include <gtest/gtest.h>

#include <SQLiteCpp/Database.h>

#include <atomic>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "server_fixture.hpp"
#include "soda/model_xml.hpp"
#include "soda/replay.hpp"

namespace {

using namespace soda::test;

// A model that differs from `base` only in one mass's position: a new creature.
std::string variant(const std::string& base, int n) {
  auto m = soda::load_model(base).value();
  m.masses.at(static_cast<std::size_t>(n) % m.masses.size()).y += 0.25 * (n + 1);
  return soda::export_model(m);
}

struct ApiTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;

  void start(soda::server::config c) {
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }
  void start() {
    auto c = test_config(dir.path() / "api.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    start(std::move(c));
  }
  std::string xml(const std::string& name) { return read_text(project_model_path(name)); }
};

void expect_api_error(const http_result& r, unsigned status, const std::string& code) {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.header("content-type"), "application/json");
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["error"]["code"], code) << r.body;
  EXPECT_TRUE(j["error"]["message"].is_string());
  EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
}

TEST_F(ApiTest, HealthAndJsonErrorsForUnknownRoutesAndMethods) {
  start();
  const auto h = http_get(port, "/healthz");
  EXPECT_EQ(h.status, 200u);
  EXPECT_EQ(h.json()["status"], "ok");
  expect_api_error(http_get(port, "/api/nothing"), 404, "not_found");
  connection c(port);
  expect_api_error(c.request("DELETE", "/api/models"), 405, "method_not_allowed");
  expect_api_error(http_get(port, "/api/models/abc"), 404, "not_found");
  // HEAD wherever GET is: GET's status and Content-Length, no body, and the
  // connection goes on (no stray body bytes in it).
  for (const char* target : {"/healthz", "/api/ladder", "/api/models/abc"}) {
    SCOPED_TRACE(target);
    const auto get = c.request("GET", target);
    const auto head = c.request("HEAD", target);
    EXPECT_EQ(head.status, get.status);
    EXPECT_EQ(head.body, "");
    EXPECT_EQ(head.header("content-length"), std::to_string(get.body.size()));
    EXPECT_EQ(head.header("content-type"), get.header("content-type"));
  }
  EXPECT_EQ(c.request("GET", "/healthz").json()["status"], "ok");
  expect_api_error(http_get(port, "/api/ladder?limit=0"), 400, "bad_parameter");
  EXPECT_EQ(http_get(port, "/api/ladder?limit=0").json()["error"]["where"], "limit");
}

TEST_F(ApiTest, Accounts) {
  start();
  const auto r = http_post(port, "/api/accounts", R"({"name":"alice"})");
  ASSERT_EQ(r.status, 201u) << r.body;
  const auto token = r.json()["token"].get<std::string>();
  EXPECT_EQ(token.size(), 4u + 64u);
  expect_api_error(http_post(port, "/api/accounts", R"({"name":"alice"})"), 409, "name_taken");
  expect_api_error(http_post(port, "/api/accounts", R"({"name":"no spaces"})"), 400, "bad_name");
  expect_api_error(http_post(port, "/api/accounts", "not json"), 400, "bad_request");
  expect_api_error(http_get(port, "/api/accounts/me"), 401, "unauthorized");
  expect_api_error(http_get(port, "/api/accounts/me", bearer("sst_wrong")), 401, "unauthorized");
  const auto me = http_get(port, "/api/accounts/me", bearer(token));
  EXPECT_EQ(me.status, 200u);
  EXPECT_EQ(me.json()["name"], "alice");
  EXPECT_EQ(me.json()["models"], 0);
}

TEST_F(ApiTest, UploadsGoodBadDuplicateOversizeUnauthenticatedAndOverQuota) {
  auto c = test_config(dir.path() / "api.db");
  c.ladder = false;
  c.upload_quota.models = 3;
  start(std::move(c));
  const auto token = register_account(port, "alice");

  const auto good = upload(port, token, xml("inchworm"));
  ASSERT_EQ(good.status, 201u) << good.body;
  const auto m = good.json();
  EXPECT_EQ(m["name"], soda::load_model(xml("inchworm"))->name);  // the file's own name without ?name=
  EXPECT_EQ(m["owner"]["name"], "alice");
  EXPECT_EQ(m["hash"].get<std::string>().size(), 32u);
  EXPECT_EQ(m["rating"], 1500.0);
  EXPECT_GT(m["masses"].get<int>(), 0);
  EXPECT_EQ(good.header("location"), "/api/models/" + std::to_string(m["id"].get<int>()));

  const auto shown = http_get(port, "/api/models/" + std::to_string(m["id"].get<int>()));
  EXPECT_EQ(shown.status, 200u);
  EXPECT_EQ(shown.json()["id"], m["id"]);
  const auto back = http_get(port, "/api/models/" + std::to_string(m["id"].get<int>()) + "/xml");
  EXPECT_EQ(back.body, xml("inchworm"));

  // Bad: a spring that refers to a mass that does not exist, with its line.
  std::string broken = xml("inchworm");
  const auto at = broken.find("refid=\"Mass#5\"");
  ASSERT_NE(at, std::string::npos);
  broken.replace(at, 14, "refid=\"Mass#999\"");
  const auto bad = upload(port, token, broken, "broken");
  expect_api_error(bad, 422, "invalid_model");
  EXPECT_NE(bad.json()["error"]["message"].get<std::string>().find("Mass#999"), std::string::npos)
      << bad.body;
  EXPECT_NE(bad.json()["error"]["where"].get<std::string>().find("line"), std::string::npos)
      << bad.body;
  expect_api_error(upload(port, token, "<html><body>hi</body></html>"), 422, "invalid_model");
  expect_api_error(upload(port, token, ""), 422, "invalid_model");

  const auto dup = upload(port, token, xml("inchworm"), "again");
  expect_api_error(dup, 409, "duplicate_model");
  EXPECT_EQ(dup.json()["error"]["existing_id"], m["id"]);

  expect_api_error(upload(port, token, std::string((1 << 20) + 1, ' ')), 413, "payload_too_large");
  expect_api_error(upload(port, "sst_nobody", xml("caterpillar")), 401, "unauthorized");
  {
    header_map h;
    h["Content-Type"] = "application/xml";
    expect_api_error(http_post(port, "/api/models", xml("caterpillar"), h), 401, "unauthorized");
  }

  ASSERT_EQ(upload(port, token, xml("caterpillar")).status, 201u);
  ASSERT_EQ(upload(port, token, xml("box_trotter")).status, 201u);
  const auto over = upload(port, token, xml("big_wheel"));
  expect_api_error(over, 429, "rate_limited");
  EXPECT_GT(std::stoi(over.header("retry-after")), 0);

  // Nothing was lost along the way, and the server still serves.
  const auto list = http_get(port, "/api/models").json();
  EXPECT_EQ(list["total"], 3);
  EXPECT_EQ(http_get(port, "/healthz").status, 200u);
}

TEST_F(ApiTest, ConcurrentUploadsAllLandOnce) {
  auto c = test_config(dir.path() / "api.db");
  c.ladder = false;
  c.ladder_settings.placement_matches = 0;
  c.upload_quota.models = 1000;
  start(std::move(c));
  const auto base = xml("inchworm");
  constexpr int threads = 8, each = 5;
  std::vector<std::string> tokens;
  for (int t = 0; t < threads; ++t) tokens.push_back(register_account(port, "u" + std::to_string(t)));
  std::atomic<int> created{0};
  std::vector<std::thread> pool;
  std::mutex ids_mutex;
  std::set<int> ids;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int i = 0; i < each; ++i) {
        // Every thread also uploads the same shared creature: exactly one wins.
        const auto same = upload(port, tokens[static_cast<std::size_t>(t)], base);
        const auto r = upload(port, tokens[static_cast<std::size_t>(t)], variant(base, t * each + i));
        if (r.status == 201) {
          ++created;
          std::scoped_lock lock(ids_mutex);
          ids.insert(r.json()["id"].get<int>());
        }
        if (same.status == 201) ++created;
      }
    });
  }
  for (auto& th : pool) th.join();
  EXPECT_EQ(created.load(), threads * each + 1);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(threads * each));
  EXPECT_EQ(http_get(port, "/api/models").json()["total"], threads * each + 1);
}

TEST_F(ApiTest, TheLadderFillsIn) {
  auto c = test_config(dir.path() / "api.db");
  c.ladder_settings.placement_matches = 2;
  start(std::move(c));
  const auto token = register_account(port, "alice");
  const std::vector<std::string> names = {"inchworm", "caterpillar", "box_trotter", "big_wheel"};
  for (const auto& n : names) ASSERT_EQ(upload(port, token, xml(n)).status, 201u);

  const bool filled = wait_for(
      [&] {
        const auto l = http_get(port, "/api/ladder").json();
        if (l["total"] != 4) return false;
        for (const auto& e : l["ladder"]) {
          if (e["provisional"].get<bool>() || e["matches"].get<int>() < 3) return false;
        }
        return true;
      },
      120);
  ASSERT_TRUE(filled) << http_get(port, "/api/ladder").body;
  const auto l = http_get(port, "/api/ladder").json();
  double previous = 1e9;
  int rank = 1;
  for (const auto& e : l["ladder"]) {
    EXPECT_EQ(e["rank"], rank++);
    EXPECT_LE(e["rating"].get<double>(), previous);
    previous = e["rating"].get<double>();
    EXPECT_EQ(e["wins"].get<int>() + e["draws"].get<int>() + e["losses"].get<int>(),
              e["matches"].get<int>());
    EXPECT_LT(e["deviation"].get<double>(), 350);
  }
  const auto page = http_get(port, "/api/ladder?offset=1&limit=2").json();
  ASSERT_EQ(page["ladder"].size(), 2u);
  EXPECT_EQ(page["ladder"][0]["rank"], 2);

  const auto id = l["ladder"][0]["model"]["id"].get<int>();
  const auto model = http_get(port, "/api/models/" + std::to_string(id)).json();
  EXPECT_EQ(model["rank"], 1);
  EXPECT_FALSE(model["recent_bouts"].empty());
  EXPECT_FALSE(model["matches_history"].empty());

  // Retiring: only the owner; the model leaves the ladder but keeps its page.
  const auto other = register_account(port, "bob");
  expect_api_error(http_post(port, "/api/models/" + std::to_string(id) + "/retire", "", bearer(other)),
               403, "forbidden");
  const auto retired = http_post(port, "/api/models/" + std::to_string(id) + "/retire", "", bearer(token));
  ASSERT_EQ(retired.status, 200u) << retired.body;
  EXPECT_EQ(retired.json()["retired"], true);
  EXPECT_EQ(http_get(port, "/api/ladder").json()["total"], 3);
  EXPECT_EQ(http_get(port, "/api/models/" + std::to_string(id)).status, 200u);
}

TEST_F(ApiTest, ChallengeRunsOnTheWorkersAndItsReplayMatchesItsHash) {
  start();
  const auto token = register_account(port, "alice");
  const auto a = upload(port, token, xml("inchworm"), "inchworm").json()["id"].get<int>();
  const auto b = upload(port, token, xml("caterpillar"), "caterpillar").json()["id"].get<int>();
  expect_api_error(http_post(port, "/api/bouts", nlohmann::json{{"left", a}, {"right", b}}.dump()), 401,
               "unauthorized");
  expect_api_error(http_post(port, "/api/bouts", nlohmann::json{{"left", a}, {"right", 999}}.dump(),
                         bearer(token)),
               404, "not_found");
  expect_api_error(http_post(port, "/api/bouts",
                         nlohmann::json{{"left", a}, {"right", b}, {"seconds", 0}}.dump(), bearer(token)),
               400, "bad_parameter");
  expect_api_error(http_post(port, "/api/bouts",
                         nlohmann::json{{"left", a}, {"right", b}, {"ruleset", "judo"}}.dump(),
                         bearer(token)),
               400, "bad_parameter");

  const auto r = http_post(port, "/api/bouts",
                           nlohmann::json{{"left", a},
                                          {"right", b},
                                          {"ruleset", "classic"},
                                          {"seconds", 8},
                                          {"directions", {{"left", "as-saved"}, {"right", "inverted"}}}}
                               .dump(),
                           bearer(token));
  ASSERT_EQ(r.status, 202u) << r.body;
  const auto id = r.json()["id"].get<int>();
  EXPECT_EQ(r.header("location"), "/api/bouts/" + std::to_string(id));
  ASSERT_TRUE(wait_for([&] { return http_get(port, "/api/bouts/" + std::to_string(id)).json()["status"] == "done"; }, 60));
  const auto bout = http_get(port, "/api/bouts/" + std::to_string(id)).json();
  EXPECT_EQ(bout["kind"], "challenge");
  EXPECT_EQ(bout["ruleset"], "classic");
  EXPECT_EQ(bout["result"]["frames"], 8 * 50 + 1);
  EXPECT_EQ(bout["result"]["right"]["inverted"], true);
  EXPECT_EQ(bout["left"]["name"], "inchworm");

  const auto replay = http_get(port, "/api/bouts/" + std::to_string(id) + "/replay");
  ASSERT_EQ(replay.status, 200u) << replay.body;
  const std::vector<std::uint8_t> bytes(replay.body.begin(), replay.body.end());
  const auto decoded = soda::decode_replay(bytes);
  ASSERT_TRUE(decoded) << decoded.error().to_string();
  EXPECT_EQ(decoded->result.score, bout["result"]["score"].get<int>());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(decoded->result.trajectory_hash));
  EXPECT_EQ(bout["result"]["trajectory_hash"], hex);
  EXPECT_EQ(decoded->header.left.name, "inchworm");
  EXPECT_EQ(http_get(port, "/api/bouts/" + std::to_string(id) + "/replay").body, replay.body);

  const auto list = http_get(port, "/api/bouts?model=" + std::to_string(a)).json();
  ASSERT_EQ(list["bouts"].size(), 1u);
  expect_api_error(http_get(port, "/api/bouts/999/replay"), 404, "not_found");
}

TEST_F(ApiTest, BoutListsPageByOffsetNewestFirst) {
  start();
  const auto token = register_account(port, "alice");
  const auto a = upload(port, token, xml("inchworm")).json()["id"].get<int>();
  const auto b = upload(port, token, xml("bulldozer")).json()["id"].get<int>();
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(http_post(port, "/api/bouts", nlohmann::json{{"left", a}, {"right", b}, {"seconds", 1}}.dump(),
                        bearer(token))
                  .status,
              202u);
  }
  const auto ids = [&](const std::string& target) {
    std::vector<int> out;
    const auto page = http_get(port, target).json();
    for (const auto& bout : page["bouts"]) out.push_back(bout["id"].get<int>());
    return out;
  };
  for (const std::string& filter : {"model=" + std::to_string(a) + "&", std::string()}) {
    // Placement bouts may still be added meanwhile: compare against a list that did not move.
    bool compared = false;
    for (int attempt = 0; attempt < 20 && !compared; ++attempt) {
      const auto all = ids("/api/bouts?" + filter + "limit=200");
      const auto second = ids("/api/bouts?" + filter + "offset=1&limit=2");
      const auto past_end = ids("/api/bouts?" + filter + "offset=" + std::to_string(all.size()) + "&limit=2");
      if (ids("/api/bouts?" + filter + "limit=200") != all) continue;
      ASSERT_GE(all.size(), 3u);
      EXPECT_EQ(second, std::vector<int>(all.begin() + 1, all.begin() + 3)) << filter;
      EXPECT_TRUE(past_end.empty()) << filter;
      compared = true;
    }
    EXPECT_TRUE(compared) << "the bout list never held still: " << filter;
  }
}

TEST_F(ApiTest, ATamperedResultIsAnErrorNotADifferentReplay) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  start();
  const auto token = register_account(port, "alice");
  const auto a = upload(port, token, xml("inchworm")).json()["id"].get<int>();
  const auto r = http_post(port, "/api/bouts", nlohmann::json{{"left", a}, {"right", a}, {"seconds", 2}}.dump(),
                           bearer(token));
  const auto id = r.json()["id"].get<int>();
  ASSERT_TRUE(wait_for([&] { return http_get(port, "/api/bouts/" + std::to_string(id)).json()["status"] == "done"; }, 60));
  {
    SQLite::Database raw((dir.path() / "api.db").string(), SQLite::OPEN_READWRITE);
    raw.exec("DROP TRIGGER bouts_finished_once");
    raw.exec("UPDATE bouts SET trajectory_hash = '0000000000000000' WHERE id = " + std::to_string(id));
  }
  expect_api_error(http_get(port, "/api/bouts/" + std::to_string(id) + "/replay"), 500, "replay_mismatch");
}

TEST_F(ApiTest, MetricsCountRequestsByRouteAndStatus) {
  start();
  http_get(port, "/healthz");
  http_get(port, "/api/models/77");
  const auto m = http_get(port, "/metrics");
  EXPECT_EQ(m.status, 200u);
  EXPECT_NE(m.body.find("sodasumo_http_requests_total{route=\"GET /healthz\",status=\"200\"} 1"),
            std::string::npos)
      << m.body;
  EXPECT_NE(m.body.find("sodasumo_http_requests_total{route=\"GET /api/models/{id}\",status=\"404\"} 1"),
            std::string::npos);
  EXPECT_NE(m.body.find("sodasumo_http_request_duration_seconds_bucket{route=\"GET /healthz\",le=\"+Inf\"} 1"),
            std::string::npos);
  EXPECT_NE(m.body.find("sodasumo_queue_depth 0"), std::string::npos);
  EXPECT_NE(m.body.find("sodasumo_websocket_viewers 0"), std::string::npos);
}

TEST_F(ApiTest, SlowAndOversizedHeadersAreCutOffWithoutHurtingOthers) {
  auto c = test_config(dir.path() / "api.db");
  c.ladder = false;
  c.request_timeout = std::chrono::seconds(1);
  start(std::move(c));
  // A client that sends half a request and stalls is dropped after the timeout
  // (Beast's tcp_stream closes the socket when its deadline passes).
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket s(ioc);
  s.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  boost::asio::write(s, boost::asio::buffer(std::string("GET /healthz HTTP/1.1\r\nHost: x\r\n")));
  EXPECT_EQ(http_get(port, "/healthz").status, 200u);  // others are served meanwhile
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  char buf[512];
  boost::system::error_code ec;
  s.read_some(boost::asio::buffer(buf), ec);
  EXPECT_EQ(ec, boost::asio::error::eof);

  // A refused body is drained, not reset: the client that is still sending
  // its 2 MiB after our 413 went out reads the 413 rather than a broken pipe.
  {
    boost::asio::ip::tcp::socket up(ioc);
    up.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    const std::size_t size = 2u << 20;
    boost::asio::write(up, boost::asio::buffer("POST /api/models HTTP/1.1\r\nHost: x\r\n"
                                               "Content-Length: " + std::to_string(size) +
                                               "\r\n\r\n"));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    boost::system::error_code wec;
    boost::asio::write(up, boost::asio::buffer(std::string(size, ' ')), wec);
    EXPECT_FALSE(wec) << wec.message();
    std::string got;
    boost::system::error_code rec;
    boost::asio::read(up, boost::asio::dynamic_buffer(got), rec);
    EXPECT_EQ(rec, boost::asio::error::eof) << rec.message();
    EXPECT_EQ(got.rfind("HTTP/1.1 413", 0), 0u) << got.substr(0, 200);
  }

  header_map big;
  big["X-Big"] = std::string(10000, 'a');
  const auto r = http_get(port, "/healthz", big);
  expect_api_error(r, 431, "headers_too_large");
}

TEST_F(ApiTest, TheWebRootServesThePageAndNothingElseOfTheFolder) {
  // A web root laid out like web/: the page's files beside its tests and
  // packages, which must not be served.
  const auto root = dir.path() / "web";
  for (const char* sub : {"css", "js/pages", "templates", "test", "node_modules/ws"}) {
    std::filesystem::create_directories(root / sub);
  }
  const std::vector<std::pair<const char*, const char*>> files{
      {"index.html", "<!doctype html><title>shell</title>"}, {"css/app.css", "body{}"},
      {"js/pages/tv.js", "export {};"}, {"templates/tripod.xml", "<object/>"}, {"test/e2e.test.mjs", "secret"},
      {"node_modules/ws/package.json", "{}"}, {"package.json", "{}"}};
  for (const auto& [name, text] : files) {
    std::ofstream(root / name) << text;
  }
  auto c = test_config(dir.path() / "api.db");
  c.ladder = false;
  c.web_root = root.string();
  start(std::move(c));

  EXPECT_EQ(http_get(port, "/").body, "<!doctype html><title>shell</title>");
  EXPECT_EQ(http_get(port, "/css/app.css").body, "body{}");
  EXPECT_EQ(http_get(port, "/js/pages/tv.js").body, "export {};");
  const auto tpl = http_get(port, "/templates/tripod.xml");  // the editor's starting models
  EXPECT_EQ(tpl.body, "<object/>");
  EXPECT_EQ(tpl.header("content-type"), "application/xml");
  const auto route = http_get(port, "/models/3");  // a client-side route gets the shell
  EXPECT_EQ(route.status, 200u);
  EXPECT_EQ(route.body, "<!doctype html><title>shell</title>");
  for (const char* hidden : {"/test/e2e.test.mjs", "/node_modules/ws/package.json", "/package.json",
                             "/js/missing.js"}) {
    SCOPED_TRACE(hidden);
    expect_api_error(http_get(port, hidden), 404, "not_found");
  }
  expect_api_error(http_get(port, "/js/../package.json"), 400, "bad_request");
  connection keep(port);
  const auto head = keep.request("HEAD", "/css/app.css");
  EXPECT_EQ(head.status, 200u);
  EXPECT_EQ(head.body, "");
  EXPECT_EQ(head.header("content-length"), "6");
  EXPECT_EQ(keep.request("GET", "/css/app.css").body, "body{}");
}

}  // namespace
