// The CLI's client commands without the real server: URL handling, the
// credentials file, tables, error sentences, and the HTTP transport against a
// throwaway in-test Beast server that returns canned answers. The canned
// answers follow the API contract as written; end-to-end tests against
// sodasumo-server itself live elsewhere.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "client_commands.hpp"
#include "credentials.hpp"
#include "http_client.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

namespace asio = boost::asio;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;
using nlohmann::json;

using result = test::cli_result;
using test::sodasumo;

// ---- a throwaway HTTP peer ------------------------------------------------------

struct canned {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;
  bool silent = false;  // read the request, then never answer
};

struct seen {
  std::string method, target, body;
  std::map<std::string, std::string> headers;  // lowercase names
};

// One connection at a time, one request per connection: enough for a client
// that sends Connection: close.
class fake_server {
 public:
  explicit fake_server(std::function<canned(const seen&)> handler)
      : handler_(std::move(handler)), acceptor_(ioc_, {asio::ip::make_address("127.0.0.1"), 0}) {
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this] { serve(); });
  }
  ~fake_server() {
    stopping_ = true;
    boost::system::error_code ec;
    tcp::socket wake(ioc_);
    wake.connect({asio::ip::make_address("127.0.0.1"), port_}, ec);
    thread_.join();
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  std::vector<seen> requests() {
    std::lock_guard lock(mutex_);
    return requests_;
  }

 private:
  void serve() {
    for (;;) {
      boost::system::error_code ec;
      tcp::socket socket(ioc_);
      acceptor_.accept(socket, ec);
      if (stopping_) return;
      if (ec) continue;
      boost::beast::flat_buffer buffer;
      bhttp::request<bhttp::string_body> req;
      bhttp::read(socket, buffer, req, ec);
      if (ec) continue;
      seen s{std::string(req.method_string()), std::string(req.target()), req.body(), {}};
      for (const auto& f : req) {
        std::string name(f.name_string());
        for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        s.headers[name] = std::string(f.value());
      }
      {
        std::lock_guard lock(mutex_);
        requests_.push_back(s);
      }
      const canned c = handler_(s);
      if (c.silent) {
        char byte;
        socket.read_some(asio::buffer(&byte, 1), ec);  // until the client gives up
        continue;
      }
      bhttp::response<bhttp::string_body> res{static_cast<bhttp::status>(c.status), 11};
      res.set(bhttp::field::content_type, c.content_type);
      for (const auto& [k, v] : c.headers) res.set(k, v);
      res.body() = c.body;
      res.keep_alive(false);
      res.prepare_payload();
      bhttp::write(socket, res, ec);
      socket.shutdown(tcp::socket::shutdown_both, ec);
    }
  }

  std::function<canned(const seen&)> handler_;
  asio::io_context ioc_;
  tcp::acceptor acceptor_;
  unsigned short port_ = 0;
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;
  std::vector<seen> requests_;
  std::thread thread_;
};

canned error_answer(int status, const std::string& code, const std::string& message, json extra = json::object()) {
  json e = {{"code", code}, {"message", message}};
  e.update(extra);
  return {status, json{{"error", e}}.dump(), "application/json", {}, false};
}

canned json_answer(int status, const json& j) { return {status, j.dump(), "application/json", {}, false}; }

// A port nothing listens on: bound, then released.
unsigned short closed_port() {
  asio::io_context ioc;
  tcp::acceptor a(ioc, {asio::ip::make_address("127.0.0.1"), 0});
  const auto port = a.local_endpoint().port();
  a.close();
  return port;
}

json model_object(int id, const std::string& name) {
  return {{"id", id},          {"name", name},        {"owner", {{"id", 1}, {"name", "alice"}}},
          {"masses", 12},      {"springs", 20},       {"muscles", 8},
          {"hash", std::string(32, 'a')},              {"created", "2026-12-13T10:00:00Z"},
          {"retired", false},  {"rating", 1500.0},    {"deviation", 350.0},
          {"volatility", 0.06}, {"matches", 0},       {"wins", 0},
          {"draws", 0},        {"losses", 0},         {"placement_remaining", 5},
          {"rank", nullptr}};
}

json done_bout(int id) {
  return {{"id", id},
          {"kind", "challenge"},
          {"match", nullptr},
          {"status", "done"},
          {"left", {{"id", 7}, {"name", "climber"}}},
          {"right", {{"id", 9}, {"name", "car"}}},
          {"ruleset", "arena"},
          {"seconds", 60},
          {"directions", {{"left", "auto"}, {"right", "auto"}}},
          {"created", "2026-12-13T10:00:00Z"},
          {"started", "2026-12-13T10:00:01Z"},
          {"finished", "2026-12-13T10:00:02Z"},
          {"result",
           {{"score", -37},
            {"winner", "right"},
            {"frames", 3001},
            {"contact", {{"frame", 120}, {"x", 431.5}}},
            {"trajectory_hash", "0123456789abcdef"},
            {"left", {{"flipped", true}, {"inverted", true}, {"mirrored", false}}},
            {"right", {{"flipped", false}, {"inverted", false}, {"mirrored", false}}},
            {"tunnelled", 0}}},
          {"error", nullptr}};
}

// Each test gets its own config folder and a clean environment.
class Client : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sodasumo-client-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    ::setenv("XDG_CONFIG_HOME", (dir_ / "config").c_str(), 1);
    ::unsetenv("SODASUMO_TOKEN");
    ::unsetenv("SODASUMO_SERVER");
  }
  void TearDown() override {
    ::unsetenv("XDG_CONFIG_HOME");
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path credentials() const { return dir_ / "config" / "sodasumo" / "credentials.json"; }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

// ---- URLs -------------------------------------------------------------------

TEST(ServerUrl, IsNormalizedSoOneServerHasOneKey) {
  const auto a = cli::http::parse_server_url("HTTP://LocalHost:8080/");
  EXPECT_EQ(a.base, "http://localhost:8080");
  EXPECT_EQ(a.host, "localhost");
  EXPECT_EQ(a.port, "8080");
  EXPECT_EQ(a.path_prefix, "");
  EXPECT_EQ(a.authority, "localhost:8080");
  EXPECT_EQ(cli::http::parse_server_url("http://example.org").base, "http://example.org:80");
  const auto p = cli::http::parse_server_url("http://example.org:9000/sumo/");
  EXPECT_EQ(p.path_prefix, "/sumo");
  EXPECT_EQ(p.base, "http://example.org:9000/sumo");
  const auto v6 = cli::http::parse_server_url("http://[::1]:8080");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.authority, "[::1]:8080");
}

TEST(ServerUrl, RefusesWhatItCannotUse) {
  for (const char* bad : {"127.0.0.1:8080", "https://example.org", "ftp://example.org", "http://", "http://h:0",
                          "http://h/?x=1", "not a url", "http://user:pw@h"}) {
    try {
      cli::http::parse_server_url(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const cli::cli_error& e) {
      EXPECT_EQ(e.code, cli::usage) << bad;
      const std::string what = e.what();
      EXPECT_EQ(what.back(), '.') << what;
      EXPECT_NE(what.find(bad), std::string::npos) << what;
    }
  }
}

TEST(ServerUrl, QueryValuesArePercentEncoded) {
  EXPECT_EQ(cli::http::query_value("climber-2_x.v~1"), "climber-2_x.v~1");
  EXPECT_EQ(cli::http::query_value("a b&c=d/é"), "a%20b%26c%3Dd%2F%C3%A9");
}

// ---- credentials --------------------------------------------------------------

TEST_F(Client, CredentialsPathFollowsXdgThenHome) {
  EXPECT_EQ(cli::credentials_path(), credentials());
  ::setenv("XDG_CONFIG_HOME", "relative/dir", 1);  // ignored, as the XDG spec says
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(cli::credentials_path(), std::filesystem::path(home) / ".config/sodasumo/credentials.json");
  }
}

TEST_F(Client, CredentialsAreStoredPrivatelyAndKeyedByServer) {
  const auto file = credentials();
  EXPECT_FALSE(cli::load_account(file, "http://a:1").has_value());
  cli::store_account(file, "http://a:1", {"sst_one", "alice", 1});
  cli::store_account(file, "http://b:2", {"sst_two", "bob", 2});
  cli::store_account(file, "http://a:1", {"sst_three", "carol", 3});
  const auto a = cli::load_account(file, "http://a:1");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->token, "sst_three");
  EXPECT_EQ(a->name, "carol");
  EXPECT_EQ(a->id, 3);
  EXPECT_EQ(cli::load_account(file, "http://b:2")->token, "sst_two");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat(file.parent_path().c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
  for (const auto& e : std::filesystem::directory_iterator(file.parent_path()))
    EXPECT_EQ(e.path().filename(), "credentials.json") << "left behind: " << e.path();
}

TEST_F(Client, ABrokenCredentialsFileIsNamedNotOverwritten) {
  std::filesystem::create_directories(credentials().parent_path());
  std::ofstream(credentials()) << "{ not json";
  try {
    cli::load_account(credentials(), "http://a:1");
    ADD_FAILURE();
  } catch (const cli::cli_error& e) {
    EXPECT_EQ(e.code, cli::io_error);
    EXPECT_NE(std::string(e.what()).find(credentials().string()), std::string::npos);
  }
  EXPECT_THROW(cli::store_account(credentials(), "http://a:1", {"t", "n", 1}), cli::cli_error);
  EXPECT_EQ(test::read_file(credentials()), "{ not json");
}

// ---- tables and sentences -------------------------------------------------------

TEST(ClientFormat, TablesAlignByCodePoints) {
  const auto t = cli::format_table({{"N", true}, {"NAME", false}, {"X", false}},
                                   {{"1", "é±", "a"}, {"100", "bob", ""}});
  EXPECT_EQ(t,
            "  N  NAME  X\n"
            "  1  é±    a\n"
            "100  bob\n");
}

// Shaped exactly like /work/LADDER_CONTRACT.md (docs/openapi.yaml).
json progress_object(int played, int possible, int wanted, const char* state, int failed = 0) {
  return {{"state", state},          {"active_models", 27},         {"pairings_possible", possible},
          {"pairings_played", played}, {"pairings_failed", failed}, {"pairings_wanted", wanted},
          {"round_robin_limit", 64}, {"ruleset", "arena"},        {"seconds", 60},
          {"engine_version", "2026.12-1"}};
}

json ladder_entry(int rank, int id, const std::string& name, const std::string& owner, double rating, double uncertainty,
                  int wins, int draws, int losses, bool provisional, int stale) {
  return {{"rank", rank},
          {"model", {{"id", id}, {"name", name}, {"owner", {{"id", 1}, {"name", owner}}}}},
          {"rating", rating},
          {"uncertainty", uncertainty},
          {"facts", wins + draws + losses},
          {"wins", wins},
          {"draws", draws},
          {"losses", losses},
          {"provisional", provisional},
          {"stale_facts", stale}};
}

TEST(ClientFormat, Ladder) {
  const json page = {{"ladder",
                      {ladder_entry(1, 3, "bulldozer", "house", 1712.44, 61.0, 20, 2, 4, false, 0),
                       ladder_entry(2, 9, "car", "bob", 987.0, 250.0, 0, 0, 2, true, 0),
                       ladder_entry(3, 5, "caterpillar", "house", 1490.2, 80.0, 10, 3, 13, false, 2)}},
                     {"total", 27},
                     {"offset", 0},
                     {"limit", 3},
                     {"generation", 812},
                     {"progress", progress_object(120, 351, 231, "busy")}};
  EXPECT_EQ(cli::format_ladder(page),
            "RANK  RATING           FACTS    W-D-L  NAME         OWNER\n"
            "   1  1712.4 ±  61.0      26   20-2-4  bulldozer    house\n"
            "   2   987.0 ± 250.0*      2    0-0-2  car          bob\n"
            "   3  1490.2 ±  80.0~     26  10-3-13  caterpillar  house\n"
            "* provisional: too few facts yet for the rating to settle\n"
            "~ some of its facts are from an older engine version and wait to be replayed\n"
            "showing 1-3 of 27; --offset 3 for more\n"
            "ladder (arena, 60 s): 120 of 351 pairings played, 231 wanted, busy\n");
  EXPECT_EQ(cli::format_ladder({{"ladder", json::array()}, {"total", 0}}), "the ladder is empty\n");
  // A server from before the facts: `deviation` and `matches` stand in.
  const json old = {{"ladder",
                     {{{"rank", 1},
                       {"model", {{"id", 7}, {"name", "climber"}, {"owner", {{"id", 1}, {"name", "alice"}}}}},
                       {"rating", 1612.34},
                       {"deviation", 80.1},
                       {"matches", 12},
                       {"wins", 8},
                       {"draws", 1},
                       {"losses", 3},
                       {"provisional", false}}}},
                    {"total", 1}};
  EXPECT_EQ(cli::format_ladder(old),
            "RANK  RATING          FACTS  W-D-L  NAME     OWNER\n"
            "   1  1612.3 ±  80.1     12  8-1-3  climber  alice\n");
}

TEST(ClientFormat, LadderProgress) {
  EXPECT_EQ(cli::format_ladder_progress(progress_object(351, 351, 0, "idle")),
            "ladder (arena, 60 s): all 351 pairings played, none wanted, idle\n");
  EXPECT_EQ(cli::format_ladder_progress(progress_object(340, 351, 9, "busy", 2)),
            "ladder (arena, 60 s): 340 of 351 pairings played, 9 wanted, 2 failed, busy\n");
  json one = progress_object(0, 0, 0, "idle");
  one["active_models"] = 1;
  EXPECT_EQ(cli::format_ladder_progress(one), "ladder (arena, 60 s): no pairings yet (1 active model), idle\n");
  // The empty ladder still says what the matchmaker is doing.
  EXPECT_EQ(cli::format_ladder({{"ladder", json::array()}, {"total", 0}, {"progress", one}}),
            "the ladder is empty\nladder (arena, 60 s): no pairings yet (1 active model), idle\n");
}

json matrix_cell(int match, double outcome, int points, double expected) {
  return {{"match", match}, {"outcome", outcome}, {"points", points}, {"expected", expected}};
}

TEST(ClientFormat, LadderMatrix) {
  const json m = {{"models",
                   {{{"id", 3}, {"name", "bulldozer"}, {"rating", 1712.4}, {"uncertainty", 61.0}},
                    {{"id", 5}, {"name", "caterpillar"}, {"rating", 1490.2}, {"uncertainty", 70.0}},
                    {{"id", 9}, {"name", "a_very_long_model_name_indeed"}, {"rating", 1400.0}, {"uncertainty", 90.0}}}},
                  {"cells",
                   {{nullptr, matrix_cell(17, 1, 40, 0.83), matrix_cell(18, 0, 10, 0.9)},
                    {matrix_cell(17, 0, 10, 0.17), nullptr, matrix_cell(19, 0.5, 25, 0.6)},
                    {matrix_cell(18, 1, 40, 0.1), matrix_cell(19, 0.5, 25, 0.4), nullptr}}}};
  EXPECT_EQ(cli::format_ladder_matrix(m),
            "head to head of the top 3, each row against each column:\n"
            "W win, D draw, L loss, . not played; ! an upset (against the fit's expectation)\n"
            "                    1  2  3\n"
            "1  bulldozer        -  W  L!\n"
            "2  caterpillar      L  -  D\n"
            "3  a_very_long_mo…  W! D  -\n"
            "3 of 3 pairings among them played\n");
}

TEST(ClientFormat, ModelFacts) {
  auto fact = [](int match, const std::string& opponent, double opp_rating, int left, int right, const char* outcome,
                 double expected, double surprise, bool stale) {
    return json{{"match", match},
                {"opponent", {{"id", match + 100}, {"name", opponent}, {"rating", opp_rating}}},
                {"legs",
                 {{{"bout", 2 * match}, {"side", "left"}, {"score", left}},
                  {{"bout", 2 * match + 1}, {"side", "right"}, {"score", right}}}},
                {"points", std::string(outcome) == "win" ? 40 : std::string(outcome) == "draw" ? 25 : 10},
                {"outcome", outcome},
                {"expected", expected},
                {"surprise", surprise},
                {"engine_version", "2026.12-1"},
                {"stale", stale},
                {"finished", "2026-12-17T04:00:00.000Z"}};
  };
  const json w = fact(17, "caterpillar", 1490.2, 25, 15, "win", 0.83, 0.17, false);
  const json d = fact(12, "inchworm", 1601.0, 0, -3, "draw", 0.41, 0.09, true);
  const json l = fact(9, "box_trotter", 1210.6, -30, 2, "loss", 0.71, -0.71, false);
  const json f = {{"model", {{"id", 3}, {"name", "bulldozer"}, {"rating", 1712.4}, {"uncertainty", 61.0}}},
                  {"facts", {w, d, l}},
                  {"best_wins", {w}},
                  {"worst_losses", {l}},
                  {"history",
                   {{{"match", 9}, {"finished", "2026-12-17T03:00:00.000Z"}, {"rating", 1480.0}, {"uncertainty", 200.0}},
                    {{"match", 12}, {"finished", "2026-12-17T03:30:00.000Z"}, {"rating", 1560.5}, {"uncertainty", 120.0}},
                    {{"match", 17}, {"finished", "2026-12-17T04:00:00.000Z"}, {"rating", 1712.4}, {"uncertainty", 61.0}}}}};
  EXPECT_EQ(cli::format_model_facts(f),
            "ladder facts (3, newest first; LEFT, RIGHT: its score playing on that side):\n"
            "MATCH  OPPONENT     RATING  LEFT  RIGHT  PTS  RESULT  EXPECTED  SURPRISE\n"
            "   17  caterpillar    1490   +25    +15   40  win         0.83     +0.17\n"
            "   12  inchworm       1601     0     -3   25  draw~       0.41     +0.09\n"
            "    9  box_trotter    1211   -30     +2   10  loss        0.71     -0.71\n"
            "~ from an older engine version: it will be replayed\n"
            "best wins (over the highest-rated):\n"
            "  beat caterpillar (1490): 40 points, expected 0.83, match 17\n"
            "worst losses (to the lowest-rated):\n"
            "  lost to box_trotter (1211): 10 points, expected 0.71, match 9\n"
            "rating history (after each of its 3 facts, oldest first):\n"
            "  ▁▃█\n"
            "  from 1480.0 ± 200.0 to 1712.4 ± 61.0\n"
            "  lowest 1480.0 (after match 9), highest 1712.4 (after match 17)\n");
  EXPECT_EQ(cli::format_model_facts({{"model", f["model"]}, {"facts", json::array()}, {"history", json::array()}}),
            "no ladder facts yet\n");
  // Every line fits 80 columns.
  std::istringstream lines(cli::format_model_facts(f));
  for (std::string line; std::getline(lines, line);) EXPECT_LE(cli::display_width(line), 80u) << line;
}

TEST(ClientFormat, AModelOfTheFactsLadder) {
  json m = model_object(4, "stilt_strider");
  m["uncertainty"] = 256.43;
  m["deviation"] = 256.43;
  m["volatility"] = 0.0;  // left over from Glicko-2: not shown beside an uncertainty
  m["rating"] = 1724.58;
  m["facts"] = 4;
  m["matches"] = 4;
  m["wins"] = 2;
  m["draws"] = 2;
  m["rank"] = 1;
  m["placement_remaining"] = 0;
  const json facts = {{"model", {{"id", 4}, {"name", "stilt_strider"}, {"rating", 1724.58}, {"uncertainty", 256.43}}},
                      {"facts", json::array()},
                      {"history", json::array()}};
  EXPECT_EQ(cli::format_model(m, facts),
            "model 4: stilt_strider by alice\n"
            "  size      12 masses, 20 springs, 8 muscles\n"
            "  rating    1724.6 ± 256.4, rank 1\n"
            "  record    4 facts, 2-2-0 (W-D-L)\n"
            "  uploaded  2026-12-13T10:00:00Z\n"
            "  hash      aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n"
            "no ladder facts yet\n");
}

TEST(ClientFormat, AWideMatrixFitsEightyColumns) {
  json m = {{"models", json::array()}, {"cells", json::array()}};
  const int n = 64;
  for (int i = 0; i < n; ++i) m["models"].push_back({{"id", i + 1}, {"name", "model_with_a_long_name_" + std::to_string(i)}});
  for (int i = 0; i < n; ++i) {
    json row = json::array();
    for (int j = 0; j < n; ++j) row.push_back(i == j ? json(nullptr) : matrix_cell(1, i < j ? 1 : 0, 40, 0.5));
    m["cells"].push_back(row);
  }
  m["cells"][0][1] = matrix_cell(1, 1, 40, 0.2);        // an upset: lower case
  m["cells"][1][0] = matrix_cell(1, 0, 10, 0.50000001);  // equals, give or take rounding: no upset
  const auto text = cli::format_ladder_matrix(m);
  std::istringstream lines(text);
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(cli::display_width(line), 80u) << line;
    all.push_back(line);
  }
  ASSERT_EQ(all.size(), 2u + 2u + n + 1u);
  EXPECT_EQ(all[4].substr(0, 22), " 1 model_with_… -wWW");
  EXPECT_EQ(all[5].substr(0, 22), " 2 model_with_… L-WW");
  EXPECT_EQ(all.back(), "2016 of 2016 pairings among them played");
}

TEST(ClientFormat, ModelsAndBouts) {
  json page = {{"models", {model_object(7, "climber")}}, {"total", 1}, {"offset", 0}, {"limit", 50}};
  page["models"][0]["retired"] = true;
  EXPECT_EQ(cli::format_models(page),
            "ID  NAME     OWNER  RANK          RATING  MATCHES  W-D-L  STATUS\n"
            " 7  climber  alice        1500.0 ± 350.0        0  0-0-0  retired\n");
  EXPECT_EQ(cli::format_bout(done_bout(123)),
            "bout 123 (challenge): climber vs car (arena, 60 s): done\n"
            "  climber (inverted) vs car: car wins by 37; first contact at frame 120, x = 431.50; 3001 frames\n");
  json queued = done_bout(5);
  queued["status"] = "queued";
  queued["result"] = nullptr;
  EXPECT_EQ(cli::format_bout(queued), "bout 5 (challenge): climber vs car (arena, 60 s): queued\n");
}

TEST(ClientErrors, UseTheServersMessageAsOneSentence) {
  const auto server = cli::http::parse_server_url("http://127.0.0.1:8080");
  cli::http::response r;
  r.status = 422;
  r.body = R"j({"error":{"code":"invalid_model","message":"Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist","where":"Spring#1 (line 30)"}})j";
  auto e = cli::api_error(r, server, "bad.xml");
  EXPECT_EQ(e.code, cli::bad_input);
  EXPECT_STREQ(e.what(), "bad.xml: Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist.");

  r.status = 502;
  r.reason = "Bad Gateway";
  r.body = "<html>proxy error</html>";
  e = cli::api_error(r, server);
  EXPECT_EQ(e.code, cli::server_error);
  EXPECT_STREQ(e.what(), "the server at http://127.0.0.1:8080 answered 502 Bad Gateway.");

  r.status = 429;
  r.headers = {{"retry-after", "30"}};
  r.body = R"({"error":{"code":"rate_limited","message":"Too many uploads."}})";
  EXPECT_STREQ(cli::api_error(r, server).what(), "Too many uploads (retry after 30 s).");
  r.body = R"({"error":{"code":"rate_limited","message":"try again in 30 s"}})";
  EXPECT_STREQ(cli::api_error(r, server).what(), "try again in 30 s.");
}

TEST(ClientErrors, TransportFailuresNameTheServer) {
  const auto s = cli::http::parse_server_url("http://example.org:8080");
  using cli::http::failure;
  const auto t = std::chrono::seconds(30);
  EXPECT_EQ(cli::http::describe_failure(s, failure::refused, t, ""),
            "the server at http://example.org:8080 refused the connection.");
  EXPECT_EQ(cli::http::describe_failure(s, failure::timed_out, t, ""),
            "the server at http://example.org:8080 did not answer within 30 seconds.");
  EXPECT_EQ(cli::http::describe_failure(s, failure::unresolved, t, ""),
            "the host 'example.org' of the server at http://example.org:8080 could not be found.");
  EXPECT_EQ(cli::http::describe_failure(s, failure::other, t, "Network is unreachable"),
            "the connection to the server at http://example.org:8080 failed: network is unreachable.");
}

// ---- transport ------------------------------------------------------------------

TEST_F(Client, ConnectionRefusedIsOneSentenceAndExitCode4) {
  const std::string url = "http://127.0.0.1:" + std::to_string(closed_port());
  const auto r = sodasumo({"ladder", "--server", url});
  EXPECT_EQ(r.code, cli::server_error);
  EXPECT_EQ(r.err, "sodasumo: the server at " + url + " refused the connection.\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(sodasumo({"--server", url, "ladder"}).err, r.err);
  ::setenv("SODASUMO_SERVER", url.c_str(), 1);
  EXPECT_EQ(sodasumo({"models"}).err, r.err);
  EXPECT_EQ(sodasumo({"bout", "12"}).err, r.err);
}

TEST_F(Client, ASilentServerTimesOut) {
  fake_server server([](const seen&) {
    canned c;
    c.silent = true;
    return c;
  });
  cli::http::client c(cli::http::parse_server_url(server.url()), std::chrono::milliseconds(300));
  try {
    c.get("/healthz");
    ADD_FAILURE();
  } catch (const cli::cli_error& e) {
    EXPECT_EQ(e.code, cli::server_error);
    EXPECT_EQ(std::string(e.what()), "the server at " + server.url() + " did not answer within 300 ms.");
  }
}

TEST_F(Client, SendsHeadersBodyAndPathPrefix) {
  fake_server server([](const seen&) { return json_answer(201, {{"ok", true}}); });
  cli::http::client c(cli::http::parse_server_url(server.url() + "/prefix/"));
  const auto r = c.post("/api/x?y=1", "<model/>", "application/xml", {{"Authorization", "Bearer t"}});
  EXPECT_EQ(r.status, 201);
  EXPECT_EQ(r.header("CONTENT-TYPE"), "application/json");
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 1u);
  EXPECT_EQ(reqs[0].method, "POST");
  EXPECT_EQ(reqs[0].target, "/prefix/api/x?y=1");
  EXPECT_EQ(reqs[0].body, "<model/>");
  EXPECT_EQ(reqs[0].headers.at("content-type"), "application/xml");
  EXPECT_EQ(reqs[0].headers.at("authorization"), "Bearer t");
  EXPECT_EQ(reqs[0].headers.at("host"), "127.0.0.1:" + server.url().substr(server.url().rfind(':') + 1));
}

// ---- commands against canned answers ----------------------------------------------

TEST_F(Client, RegisterPrintsAndStoresTheTokenOnce) {
  const std::string token = "sst_" + std::string(64, 'f');
  fake_server server([&](const seen& s) {
    if (s.method == "POST" && s.target == "/api/accounts") {
      const auto name = json::parse(s.body).at("name").get<std::string>();
      if (name == "taken") return error_answer(409, "name_taken", "The name 'taken' is already taken.");
      return json_answer(201, {{"id", 1}, {"name", name}, {"token", token}, {"created", "2026-12-13T10:00:00Z"}});
    }
    return error_answer(404, "not_found", "No such route.");
  });
  auto r = sodasumo({"register", "alice", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(token), std::string::npos);
  EXPECT_NE(r.out.find(credentials().string()), std::string::npos);
  const auto stored = cli::load_account(credentials(), server.url());
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->token, token);

  r = sodasumo({"register", "bob", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_NE(r.err.find("--force"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 1u) << "refused before creating a second account";

  r = sodasumo({"register", "taken", "--force", "--server", server.url()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: The name 'taken' is already taken.\n");

  r = sodasumo({"register", "carol", "--force", "--json", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out).at("name"), "carol");
  EXPECT_EQ(cli::load_account(credentials(), server.url())->name, "carol");
}

TEST_F(Client, UploadGoesOnPastABadFile) {
  fake_server server([](const seen& s) {
    if (s.headers.count("authorization") == 0 || s.headers.at("authorization") != "Bearer sst_t")
      return error_answer(401, "unauthorized", "The token is missing or not valid.");
    if (s.body.find("bad") != std::string::npos)
      return error_answer(422, "invalid_model", "Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist.",
                          {{"where", "Spring#1 (line 30)"}});
    const auto name = s.target.substr(s.target.find("name=") + 5);
    return json_answer(201, model_object(name == "good1" ? 7 : 8, name));
  });
  const std::string good1 = write("good1.xml", "<good/>"), good2 = write("good2.xml", "<good/>");
  const std::string bad = write("bad.xml", "<bad/>"), missing = (dir_ / "missing.xml").string();

  auto r = sodasumo({"upload", good1, bad, missing, good2, "--server", server.url(), "--token", "sst_t"});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: 2 of 4 files were not uploaded.\n");
  std::istringstream lines(r.out);
  std::string line;
  std::vector<std::string> got;
  while (std::getline(lines, line)) got.push_back(line);
  ASSERT_EQ(got.size(), 4u) << r.out;
  EXPECT_EQ(got[0], "[1/4] " + good1 + ": model 7 (good1, 12 masses, 20 springs, 8 muscles)");
  EXPECT_EQ(got[1], "[2/4] " + bad + ": error: Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist.");
  EXPECT_EQ(got[2].rfind("[3/4] " + missing + ": error: cannot read", 0), 0u) << got[2];
  EXPECT_EQ(got[3].rfind("[4/4] " + good2 + ": model 8", 0), 0u) << got[3];
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 3u);
  EXPECT_EQ(reqs[0].target, "/api/models?name=good1");
  EXPECT_EQ(reqs[0].headers.at("content-type"), "application/xml");

  // One file: its error is the one sentence.
  ::setenv("SODASUMO_TOKEN", "sst_t", 1);
  r = sodasumo({"upload", bad, "--server", server.url()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "sodasumo: " + bad + ": Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist.\n");

  r = sodasumo({"upload", good1, bad, "--server", server.url(), "--json"});
  EXPECT_EQ(r.code, cli::bad_input);
  const auto j = json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["model"]["id"], 7);
  EXPECT_EQ(j[1]["error"]["code"], "invalid_model");
  EXPECT_EQ(j[1]["error"]["where"], "Spring#1 (line 30)");

  // A wrong token stops at once: no file can go up.
  r = sodasumo({"upload", good1, good2, "--server", server.url(), "--token", "sst_wrong"});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: The token is missing or not valid.\n");
}

TEST_F(Client, UploadWaitsOutAShortRateLimit) {
  std::atomic<int> calls{0};
  fake_server server([&](const seen&) {
    if (calls++ == 0) {
      auto c = error_answer(429, "rate_limited", "Too many uploads; slow down.");
      c.headers = {{"Retry-After", "0"}};
      return c;
    }
    return json_answer(201, model_object(7, "good"));
  });
  const auto r = sodasumo({"upload", write("good.xml", "<m/>"), "--server", server.url(), "--token", "sst_t"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rate limited; retrying in 0 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("model 7"), std::string::npos) << r.out;
  EXPECT_EQ(calls, 2);
}

TEST_F(Client, NoTokenSaysHowToGetOne) {
  const auto r = sodasumo({"retire", "7", "--server", "http://127.0.0.1:1"});
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_EQ(r.err,
            "sodasumo: no token for http://127.0.0.1:1: run 'sodasumo register NAME' first, or pass --token or set "
            "SODASUMO_TOKEN.\n");
}

TEST_F(Client, ChallengeWaitShowsProgressThenTheResult) {
  std::atomic<int> polls{0};
  fake_server server([&](const seen& s) {
    if (s.method == "POST" && s.target == "/api/bouts") {
      const auto body = json::parse(s.body);
      if (body != json{{"left", 7}, {"right", 9}, {"ruleset", "arena"}, {"directions", {{"left", "inverted"}, {"right", "auto"}}}})
        return error_answer(400, "bad_request", "Unexpected body " + body.dump() + ".");
      auto c = json_answer(202, {{"id", 123}, {"status", "queued"}});
      c.headers = {{"Location", "/api/bouts/123"}};
      return c;
    }
    if (s.target == "/api/bouts/123") {
      json b = done_bout(123);
      const int n = polls++;
      if (n < 2) {
        b["status"] = n == 0 ? "queued" : "running";
        b["result"] = nullptr;
      }
      return json_answer(200, b);
    }
    return error_answer(404, "not_found", "There is no bout " + s.target.substr(s.target.rfind('/') + 1) + ".");
  });
  cli::store_account(credentials(), server.url(), {"sst_t", "alice", 1});
  auto r = sodasumo({"challenge", "7", "9", "--wait", "--ruleset", "arena", "--left", "inverted", "--server",
                     server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "bout 123: queued\n"
            "bout 123: running\n"
            "bout 123 (challenge): climber vs car (arena, 60 s): done\n"
            "  climber (inverted) vs car: car wins by 37; first contact at frame 120, x = 431.50; 3001 frames\n");
  EXPECT_EQ(server.requests()[0].headers.at("authorization"), "Bearer sst_t");

  r = sodasumo({"challenge", "7", "9", "--ruleset", "arena", "--left", "inverted", "--server", server.url(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out), (json{{"id", 123}, {"status", "queued"}}));

  r = sodasumo({"bout", "123", "--server", server.url(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out), done_bout(123));

  r = sodasumo({"bout", "124", "--server", server.url()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: There is no bout 124.\n");

  r = sodasumo({"bout", "123", "--replay", "x", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage);

  r = sodasumo({"challenge", "7", "x9", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_EQ(r.err, "sodasumo: 'x9' is not a model id; ids are positive whole numbers.\n");
  r = sodasumo({"challenge", "7", "9", "--ruleset", "sumo", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage);
}

TEST_F(Client, AFailedBoutIsAServerError) {
  fake_server server([](const seen& s) {
    if (s.method == "POST") return json_answer(202, {{"id", 5}, {"status", "queued"}});
    json b = done_bout(5);
    b["status"] = "failed";
    b["result"] = nullptr;
    b["error"] = "the worker ran out of memory";
    return json_answer(200, b);
  });
  const auto r = sodasumo({"challenge", "7", "9", "--wait", "--server", server.url(), "--token", "t"});
  EXPECT_EQ(r.code, cli::server_error);
  EXPECT_EQ(r.err, "sodasumo: bout 5 failed: the worker ran out of memory.\n");
}

TEST_F(Client, LadderModelsAndRetire) {
  fake_server server([](const seen& s) {
    if (s.target == "/api/ladder?offset=0&limit=50")
      return json_answer(200, {{"ladder", json::array()}, {"total", 0}, {"offset", 0}, {"limit", 50}});
    if (s.target == "/api/models?offset=10&limit=5")
      return json_answer(200, {{"models", {model_object(7, "climber")}}, {"total", 11}, {"offset", 10}, {"limit", 5}});
    if (s.target == "/api/models/7") {
      json m = model_object(7, "climber");
      m["recent_bouts"] = {done_bout(123)};
      return json_answer(200, m);
    }
    // A server from before the ladder's facts.
    if (s.target == "/api/models/7/facts") return error_answer(404, "not_found", "There is no such route.");
    if (s.method == "POST" && s.target == "/api/models/7/retire") {
      json m = model_object(7, "climber");
      m["retired"] = true;
      return json_answer(200, m);
    }
    if (s.target == "/api/models/8/retire") return error_answer(403, "forbidden", "Model 8 is not yours.");
    return canned{500, "oops", "text/plain", {}, false};
  });
  auto r = sodasumo({"ladder", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "the ladder is empty\n");
  r = sodasumo({"models", "--offset", "10", "--limit", "5", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("climber  alice"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("showing 11-11 of 11"), std::string::npos) << r.out;
  r = sodasumo({"models", "7", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("recent bouts:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("car by 37"), std::string::npos) << r.out;
  r = sodasumo({"retire", "7", "--server", server.url(), "--token", "t"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "retired model 7 (climber)\n");
  r = sodasumo({"retire", "8", "--server", server.url(), "--token", "t"});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: Model 8 is not yours.\n");
  r = sodasumo({"ladder", "--offset", "5", "--server", server.url()});
  EXPECT_EQ(r.code, cli::server_error);
  EXPECT_EQ(r.err, "sodasumo: the server at " + server.url() + " answered 500 Internal Server Error.\n");
}

TEST_F(Client, LadderMatrixAndModelFacts) {
  const json facts = {{"model", {{"id", 7}, {"name", "climber"}, {"rating", 1612.3}, {"uncertainty", 80.1}}},
                      {"facts",
                       {{{"match", 4},
                         {"opponent", {{"id", 9}, {"name", "car"}, {"rating", 1390.0}}},
                         {"legs",
                          {{{"bout", 7}, {"side", "left"}, {"score", 12}}, {{"bout", 8}, {"side", "right"}, {"score", 3}}}},
                         {"points", 40},
                         {"outcome", "win"},
                         {"expected", 0.77},
                         {"surprise", 0.23},
                         {"engine_version", "e1"},
                         {"stale", false},
                         {"finished", "2026-12-17T04:00:00.000Z"}}}},
                      {"best_wins", json::array()},
                      {"worst_losses", json::array()},
                      {"history", {{{"match", 4}, {"finished", "2026-12-17T04:00:00.000Z"}, {"rating", 1612.3}, {"uncertainty", 80.1}}}}};
  fake_server server([&](const seen& s) {
    if (s.target == "/api/ladder/matrix?top=2")
      return json_answer(200, {{"models", {{{"id", 7}, {"name", "climber"}}, {{"id", 9}, {"name", "car"}}}},
                               {"cells", {{nullptr, matrix_cell(4, 1, 40, 0.77)}, {matrix_cell(4, 0, 10, 0.23), nullptr}}}});
    if (s.target == "/api/models/7") return json_answer(200, model_object(7, "climber"));
    if (s.target == "/api/models/7/facts") return json_answer(200, facts);
    return canned{500, "oops", "text/plain", {}, false};
  });
  auto r = sodasumo({"ladder", "--matrix", "--top", "2", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1  climber  -  W\n2  car      L  -\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 1 pairings among them played"), std::string::npos) << r.out;
  r = sodasumo({"models", "7", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("model 7: climber by alice"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    4  car         1390   +12     +3   40  win         0.77     +0.23"), std::string::npos) << r.out;
  r = sodasumo({"models", "7", "--json", "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["ladder_facts"], facts);
  r = sodasumo({"ladder", "--top", "5", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage) << r.out;
  r = sodasumo({"ladder", "--matrix", "--top", "65", "--server", server.url()});
  EXPECT_EQ(r.code, cli::usage) << r.out;
}

TEST_F(Client, ReplayDownloadsTheBinaryFile) {
  const auto names = test::project_model_names();
  ASSERT_GE(names.size(), 2u);
  const std::string local = (dir_ / "local.replay").string();
  auto r = sodasumo({"bout", (test::project_models_dir() / (names[0] + ".xml")).string(),
                     (test::project_models_dir() / (names[1] + ".xml")).string(), "--seconds", "2", "--replay", local});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string bytes = test::read_file(local);
  fake_server server([&](const seen& s) {
    if (s.target == "/api/bouts/123/replay") return canned{200, bytes, "application/octet-stream", {}, false};
    return error_answer(409, "not_finished", "Bout 124 has not finished yet.");
  });
  const std::string out = (dir_ / "down.replay").string();
  r = sodasumo({"replay", "123", "-o", out, "--server", server.url()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_file(out), bytes);
  EXPECT_NE(r.out.find(names[0] + " vs " + names[1]), std::string::npos) << r.out;
  r = sodasumo({"replay", "124", "-o", out, "--server", server.url()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_EQ(r.err, "sodasumo: Bout 124 has not finished yet.\n");
  r = sodasumo({"replay", out});
  EXPECT_EQ(r.code, cli::usage);
}

}  // namespace
}  // namespace soda
