// The answers docs/openapi.yaml documents that no behavioural test happened
// to provoke: refusals of the admin token, of strangers and of retired
// models, the per-address rate and connection limits, the viewer
// limit on both WebSocket routes, and writes while another process holds the
// database's write lock. Each asserts its status and code here; the
// contract tests (web/test/contract/) check the bodies against the document
// and list what is still unexercised (web/test/contract/unexercised.txt).
#include <gtest/gtest.h>

#include <SQLiteCpp/SQLiteCpp.h>

#include <chrono>
#include <ctime>
#include <thread>

#include "server_fixture.hpp"
#include "test_websocket.hpp"

namespace {

using namespace soda::test;

void expect_code(const http_result& r, unsigned status, const std::string& code) {
  EXPECT_EQ(r.status, status) << r.body;
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["error"]["code"], code) << r.body;
}

// A league start a day from now: within the year a season may be booked ahead.
std::string league_body(const std::string& name) {
  return nlohmann::json{{"name", name}, {"start_at", tomorrow()}}.dump();
}

struct ContractCoverage : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;
  const std::string admin = "sst_" + std::string(64, 'c');

  void start(int costly_per_minute = 120, int max_viewers = 10000, int max_connections = 64) {
    auto c = test_config(dir.path() / "coverage.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    c.admin_token = admin;
    c.costly_per_minute = costly_per_minute;
    c.max_viewers = max_viewers;
    c.max_connections_per_address = max_connections;
    // A locked database (the busy test) answers after this wait, not SQLite's default 5 s.
    c.busy_timeout = std::chrono::milliseconds(300);
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }
  long long upload_id(const std::string& token, const std::string& name) {
    const auto r = upload(port, token, read_text(project_model_path(name)));
    EXPECT_EQ(r.status, 201u) << r.body;
    return r.json()["id"].get<long long>();
  }
};

TEST_F(ContractCoverage, TheAdminTokenOwnsNothingAndStrangersRetireNothing) {
  start();
  expect_code(upload(port, admin, read_text(project_model_path("pocket_tripod"))), 403, "forbidden");
  expect_code(http_post(port, "/api/leagues", R"({"name":"friday","start_at":"2030-01-01T18:00:00Z"})",
                        bearer(admin)),
              403, "forbidden");
  expect_code(http_get(port, "/api/models/999/xml"), 404, "not_found");
  expect_code(http_post(port, "/api/models/1/retire", ""), 401, "unauthorized");
  expect_code(http_post(port, "/api/models/999/retire", "", bearer(admin)), 404, "not_found");
}

TEST_F(ContractCoverage, ARetiredModelIsChallengedByNobody) {
  start();
  const auto token = register_account(port, "alice");
  const auto a = upload_id(token, "pocket_tripod");
  const auto b = upload_id(token, "tumbling_cube");
  ASSERT_EQ(http_post(port, "/api/models/" + std::to_string(b) + "/retire", "", bearer(token)).status, 200u);
  expect_code(http_post(port, "/api/bouts",
                        nlohmann::json{{"left", a}, {"right", b}, {"seconds", 1}}.dump(), bearer(token)),
              409, "model_retired");
}

TEST_F(ContractCoverage, EveryCostlyRouteIsUnderTheAddressLimit) {
  start(/*costly_per_minute=*/1);
  const auto token = register_account(port, "alice");
  EXPECT_EQ(http_get(port, "/api/tv").status, 426u);  // the one costly request this minute
  expect_code(http_get(port, "/api/tv"), 429, "rate_limited");
  expect_code(http_get(port, "/api/bouts/1/live"), 429, "rate_limited");
  expect_code(http_post(port, "/api/leagues", R"({"name":"friday","start_at":"2030-01-01T18:00:00Z"})",
                        bearer(token)),
              429, "rate_limited");
  expect_code(http_post(port, "/api/leagues/1/entries", R"({"model_id":1})", bearer(token)), 429,
              "rate_limited");
  expect_code(http_post(port, "/api/models/import", R"({"url":"https://example.org/walker.xml"})",
                        bearer(token)),
              429, "rate_limited");
}

TEST_F(ContractCoverage, AnyRouteAnswersBeyondTheConnectionCap) {
  start(/*costly_per_minute=*/120, /*max_viewers=*/10000, /*max_connections=*/2);
  connection first(port), second(port);  // both held open, neither has asked anything
  expect_code(http_get(port, "/healthz"), 429, "too_many_connections");
}

TEST_F(ContractCoverage, BothWebSocketRoutesRefuseAViewerOverTheLimit) {
  start(/*costly_per_minute=*/120, /*max_viewers=*/1);
  const auto token = register_account(port, "alice");
  const auto a = upload_id(token, "pocket_tripod");
  const auto b = upload_id(token, "tumbling_cube");
  const auto r = http_post(port, "/api/bouts", nlohmann::json{{"left", a}, {"right", b}, {"seconds", 1}}.dump(),
                           bearer(token));
  ASSERT_EQ(r.status, 202u) << r.body;
  const auto bout = "/api/bouts/" + std::to_string(r.json()["id"].get<long long>()) + "/live";
  ws_viewer first(port, "/api/tv");
  EXPECT_THROW(ws_viewer(port, "/api/tv"), boost::system::system_error);
  EXPECT_THROW(ws_viewer(port, bout), boost::system::system_error);
}

TEST_F(ContractCoverage, WritesAnswerBusyWhileAnotherProcessHoldsTheDatabase) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  start();
  const auto token = register_account(port, "alice");
  const auto a = upload_id(token, "pocket_tripod");
  const auto b = upload_id(token, "tumbling_cube");
  const auto league = http_post(port, "/api/leagues", league_body("friday"), bearer(token));
  ASSERT_EQ(league.status, 201u) << league.body;
  const auto league_id = league.json()["id"].get<long long>();

  // Another writer (a backup, an operator's sqlite3 shell) holds the lock
  // past the server's busy timeout (300 ms here, start()).
  SQLite::Database other((dir.path() / "coverage.db").string(), SQLite::OPEN_READWRITE);
  other.setBusyTimeout(10000);  // the server may be mid-write (a refit, a booking) as it starts
  other.exec("BEGIN IMMEDIATE");
  const auto challenge = nlohmann::json{{"left", a}, {"right", b}, {"seconds", 1}}.dump();
  const auto entry = nlohmann::json{{"model_id", a}}.dump();
  const std::vector<std::pair<std::string, std::string>> writes = {
      {"/api/models/" + std::to_string(a) + "/retire", ""},
      {"/api/bouts", challenge},
      {"/api/leagues", league_body("saturday")},
      {"/api/leagues/" + std::to_string(league_id) + "/entries", entry},
  };
  std::vector<http_result> answers(writes.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < writes.size(); ++i) {
    threads.emplace_back([&, i] { answers[i] = http_post(port, writes[i].first, writes[i].second, bearer(token)); });
  }
  for (auto& t : threads) t.join();
  other.exec("ROLLBACK");
  for (std::size_t i = 0; i < writes.size(); ++i) {
    SCOPED_TRACE(writes[i].first);
    expect_code(answers[i], 503, "busy");
    EXPECT_FALSE(answers[i].header("retry-after").empty());
  }
  // Nothing was half-written: the same writes go through once the lock is gone.
  EXPECT_EQ(http_post(port, writes[1].first, writes[1].second, bearer(token)).status, 202u);
}

}  // namespace
