// Leagues on the real server in-process over real HTTP: a whole season from
// entries to standings, the refusals, cancellation and the next season of a
// recurring league. Bouts are 1 s long so the tests pass whether league bouts
// are played straight or broadcast at real-time pace.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <map>
#include <set>
#include <tuple>

#include "utc_time.hpp"
#include "server_fixture.hpp"

namespace {

using namespace soda::test;
using nlohmann::json;

std::string in_seconds(int s) {
  const auto t = std::chrono::floor<std::chrono::milliseconds>(std::chrono::system_clock::now()) +
                 std::chrono::seconds(s);
  return soda::server::format_utc(t);
}

struct LeagueTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;

  void start(int max_leagues = 5) {
    auto c = test_config(dir.path() / "leagues.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    c.min_round_interval = 1;
    c.max_leagues_per_account = max_leagues;
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }
  std::int64_t model(const std::string& token, const std::string& name) {
    const auto r = upload(port, token, read_text(project_model_path(name)), name);
    EXPECT_EQ(r.status, 201u) << r.body;
    return r.json().at("id").get<std::int64_t>();
  }
  http_result create(const std::string& token, json body) {
    return http_post(port, "/api/leagues", body.dump(), bearer(token));
  }
  http_result enter(const std::string& token, std::int64_t league, std::int64_t model_id) {
    return http_post(port, "/api/leagues/" + std::to_string(league) + "/entries",
                     json{{"model_id", model_id}}.dump(), bearer(token));
  }
  json league(std::int64_t id) { return http_get(port, "/api/leagues/" + std::to_string(id)).json(); }
  bool status_is(std::int64_t id, const std::string& s) { return league(id)["status"] == s; }
};

void expect_league_error(const http_result& r, unsigned status, const std::string& code,
                  const std::string& where = {}) {
  EXPECT_EQ(r.status, status) << r.body;
  const auto j = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["error"]["code"], code) << r.body;
  EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
  if (!where.empty()) {
    EXPECT_EQ(j["error"]["where"], where) << r.body;
  }
}

TEST_F(LeagueTest, ASeasonOfSixRunsToCompletionWithTheRightFixturesAndStandings) {
  start();
  const auto alice = register_account(port, "alice");
  const auto bob = register_account(port, "bob");
  std::vector<std::int64_t> ids;
  for (const char* name : {"inchworm", "caterpillar", "bulldozer", "jelly_blob", "box_trotter",
                           "tumbling_cube"}) {
    ids.push_back(model(alice, name));
  }
  const auto bobs = model(bob, "hoop_roller");
  const auto c = create(alice, {{"name", "six"}, {"ruleset", "arena"}, {"seconds", 1},
                                {"start_at", in_seconds(6)}, {"round_interval", 1},
                                {"max_entries", 6}});
  ASSERT_EQ(c.status, 201u) << c.body;
  const auto id = c.json()["id"].get<std::int64_t>();
  EXPECT_EQ(c.header("location"), "/api/leagues/" + std::to_string(id));
  EXPECT_EQ(c.json()["status"], "open");

  expect_league_error(enter(bob, id, ids[0]), 403, "forbidden", "model_id");
  for (auto m : ids) ASSERT_EQ(enter(alice, id, m).status, 201u);
  expect_league_error(enter(alice, id, ids[0]), 409, "already_entered", "model_id");
  expect_league_error(enter(bob, id, bobs), 409, "league_full");
  expect_league_error(enter(alice, id, 999), 404, "not_found", "model_id");
  expect_league_error(enter(alice, 999, ids[0]), 404, "not_found");
  expect_league_error(http_post(port, "/api/leagues/1/entries", R"({"model_id":1})"), 401, "unauthorized");

  ASSERT_TRUE(wait_for([&] { return !status_is(id, "open"); }, 30));
  const auto late = model(alice, "crab_scuttler");
  expect_league_error(enter(alice, id, late), 409, "league_started");

  ASSERT_TRUE(wait_for([&] { return status_is(id, "done"); }, 300)) << league(id).dump(2);
  const auto l = league(id);
  EXPECT_EQ(l["rounds"], 10);
  EXPECT_EQ(l["next_round_due"], nullptr);
  EXPECT_EQ(l["entries"].size(), 6u);
  const auto& schedule = l["schedule"];
  ASSERT_EQ(schedule.size(), 10u);

  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  std::set<std::int64_t> bouts;
  std::map<std::int64_t, std::array<int, 5>> table;  // played, points, wins, draws, score difference
  std::string previous_round_finished;
  for (const auto& round : schedule) {
    EXPECT_EQ(round["status"], "done");
    std::set<std::int64_t> playing;
    std::string finished_last;
    ASSERT_EQ(round["fixtures"].size(), 3u);
    for (const auto& f : round["fixtures"]) {
      const auto left = f["left"]["id"].get<std::int64_t>(), right = f["right"]["id"].get<std::int64_t>();
      EXPECT_TRUE(pairs.insert({left, right}).second);
      EXPECT_TRUE(playing.insert(left).second);
      EXPECT_TRUE(playing.insert(right).second);
      ASSERT_TRUE(f["bout"].is_number_integer()) << f.dump();
      EXPECT_TRUE(bouts.insert(f["bout"].get<std::int64_t>()).second);
      // The bout is the fixture, and its result is the fixture's.
      const auto b = http_get(port, "/api/bouts/" + f["bout"].dump()).json();
      EXPECT_EQ(b["kind"], "league");
      EXPECT_EQ(b["status"], "done");
      EXPECT_EQ(b["seconds"], 1);
      EXPECT_EQ(b["left"]["id"], left);
      EXPECT_EQ(b["right"]["id"], right);
      EXPECT_EQ(b["result"]["score"], f["result"]["score"]);
      EXPECT_EQ(b["result"]["winner"], f["result"]["winner"]);
      // A round's bouts exist only once it is due and the round before is over.
      EXPECT_GE(b["created"].get<std::string>(), round["due"].get<std::string>());
      EXPECT_GE(b["created"].get<std::string>(), previous_round_finished);
      finished_last = std::max(finished_last, b["finished"].get<std::string>());

      const int score = f["result"]["score"].get<int>();
      const std::string winner = f["result"]["winner"];
      for (auto [m, mine, margin] : {std::tuple{left, winner == "left" ? 3 : winner == "draw" ? 1 : 0, score},
                                     std::tuple{right, winner == "right" ? 3 : winner == "draw" ? 1 : 0, -score}}) {
        auto& row = table[m];
        row[0] += 1;
        row[1] += mine;
        row[2] += mine == 3;
        row[3] += mine == 1;
        row[4] += margin;
      }
    }
    previous_round_finished = finished_last;
  }
  EXPECT_EQ(pairs.size(), 30u);
  EXPECT_EQ(bouts.size(), 30u);
  const auto& standings = l["standings"];
  ASSERT_EQ(standings.size(), 6u);
  int last_points = 1 << 30;
  for (const auto& s : standings) {
    const auto m = s["model"]["id"].get<std::int64_t>();
    const auto& row = table.at(m);
    EXPECT_EQ(s["played"], 10);
    EXPECT_EQ(s["played"], row[0]);
    EXPECT_EQ(s["points"], row[1]);
    EXPECT_EQ(s["wins"], row[2]);
    EXPECT_EQ(s["draws"], row[3]);
    EXPECT_EQ(s["score_difference"], row[4]);
    EXPECT_LE(s["points"].get<int>(), last_points);
    last_points = s["points"].get<int>();
  }

  const auto list = http_get(port, "/api/leagues?status=done").json();
  EXPECT_EQ(list["total"], 1);
  EXPECT_EQ(list["leagues"][0]["id"], id);
  EXPECT_EQ(http_get(port, "/api/leagues?status=open").json()["total"], 0);
}

TEST_F(LeagueTest, BadInputIsA400NamingTheField) {
  start(2);
  const auto alice = register_account(port, "alice");
  const json good = {{"name", "ok"}, {"start_at", in_seconds(600)}, {"round_interval", 60}};
  auto with = [&](const char* key, json value) {
    auto b = good;
    b[key] = std::move(value);
    return b;
  };
  expect_league_error(create(alice, with("name", "")), 400, "bad_parameter", "name");
  expect_league_error(create(alice, with("name", std::string(65, 'x'))), 400, "bad_parameter", "name");
  expect_league_error(create(alice, with("start_at", "tomorrow")), 400, "bad_parameter", "start_at");
  expect_league_error(create(alice, with("start_at", "2020-01-01T00:00:00Z")), 400, "bad_parameter", "start_at");
  expect_league_error(create(alice, with("round_interval", 0)), 400, "bad_parameter", "round_interval");
  expect_league_error(create(alice, with("seconds", 301)), 400, "bad_parameter", "seconds");
  expect_league_error(create(alice, with("max_entries", 1)), 400, "bad_parameter", "max_entries");
  expect_league_error(create(alice, with("max_entries", 65)), 400, "bad_parameter", "max_entries");
  expect_league_error(create(alice, with("recurrence", "monthly")), 400, "bad_parameter", "recurrence");
  expect_league_error(create(alice, with("ruleset", "judo")), 400, "bad_parameter", "ruleset");
  expect_league_error(http_post(port, "/api/leagues", good.dump()), 401, "unauthorized");
  expect_league_error(http_get(port, "/api/leagues?status=soon"), 400, "bad_parameter", "status");
  expect_league_error(http_get(port, "/api/leagues/77"), 404, "not_found");
  ASSERT_EQ(create(alice, good).status, 201u);
  ASSERT_EQ(create(alice, good).status, 201u);
  expect_league_error(create(alice, good), 409, "too_many_leagues");
  const auto list = http_get(port, "/api/leagues?limit=1").json();
  EXPECT_EQ(list["total"], 2);
  EXPECT_EQ(list["leagues"].size(), 1u);
  EXPECT_EQ(list["leagues"][0]["next_round_due"], list["leagues"][0]["start_at"]);
}

TEST_F(LeagueTest, ARecurringLeagueOpensItsNextSeasonWithTheSameEntries) {
  start();
  const auto alice = register_account(port, "alice");
  const auto a = model(alice, "inchworm"), b = model(alice, "caterpillar");
  const auto c = create(alice, {{"name", "daily"}, {"seconds", 1}, {"start_at", in_seconds(3)},
                                {"round_interval", 1}, {"recurrence", "daily"}});
  ASSERT_EQ(c.status, 201u) << c.body;
  const auto id = c.json()["id"].get<std::int64_t>();
  ASSERT_EQ(enter(alice, id, a).status, 201u);
  ASSERT_EQ(enter(alice, id, b).status, 201u);
  ASSERT_TRUE(wait_for([&] { return status_is(id, "done"); }, 120)) << league(id).dump(2);
  const auto first = league(id);
  EXPECT_EQ(first["rounds"], 2);
  ASSERT_TRUE(first["next"].is_number_integer()) << first.dump(2);
  const auto next = league(first["next"].get<std::int64_t>());
  EXPECT_EQ(next["status"], "open");
  EXPECT_EQ(next["season"], 2);
  EXPECT_EQ(next["previous"], id);
  EXPECT_EQ(next["series"], id);
  EXPECT_EQ(next["recurrence"], "daily");
  const auto start1 = soda::server::parse_utc(first["start_at"].get<std::string>());
  const auto start2 = soda::server::parse_utc(next["start_at"].get<std::string>());
  ASSERT_TRUE(start1 && start2);
  EXPECT_EQ(*start2 - *start1, std::chrono::hours(24));
  ASSERT_EQ(next["entries"].size(), 2u);
  EXPECT_EQ(next["entries"][0]["model"]["id"], a);
  EXPECT_EQ(next["entries"][1]["model"]["id"], b);
  // Owners may add entries until the next season starts.
  const auto more = model(alice, "bulldozer");
  EXPECT_EQ(enter(alice, next["id"].get<std::int64_t>(), more).status, 201u);
}

TEST_F(LeagueTest, TooFewEntriesCancelTheSeasonAndARecurringOneStillGoesOn) {
  start();
  const auto alice = register_account(port, "alice");
  const auto a = model(alice, "inchworm");
  const auto once = create(alice, {{"name", "lonely"}, {"start_at", in_seconds(2)}, {"round_interval", 1}});
  const auto weekly = create(alice, {{"name", "weekly"}, {"start_at", in_seconds(2)}, {"round_interval", 1},
                                     {"recurrence", "weekly"}});
  ASSERT_EQ(once.status, 201u) << once.body;
  ASSERT_EQ(weekly.status, 201u) << weekly.body;
  const auto w = weekly.json()["id"].get<std::int64_t>();
  ASSERT_EQ(enter(alice, w, a).status, 201u);
  const auto o = once.json()["id"].get<std::int64_t>();
  ASSERT_TRUE(wait_for([&] { return status_is(o, "cancelled") && status_is(w, "cancelled"); }, 60));
  EXPECT_NE(league(o)["reason"].get<std::string>().find("fewer than 2"), std::string::npos);
  EXPECT_EQ(league(o)["next"], nullptr);
  const auto next = league(w)["next"];
  ASSERT_TRUE(next.is_number_integer());
  const auto n = league(next.get<std::int64_t>());
  EXPECT_EQ(n["status"], "open");
  EXPECT_EQ(n["entries"].size(), 1u);
  const auto s1 = soda::server::parse_utc(league(w)["start_at"].get<std::string>());
  const auto s2 = soda::server::parse_utc(n["start_at"].get<std::string>());
  EXPECT_EQ(*s2 - *s1, std::chrono::hours(24 * 7));
}

}  // namespace
