// `sodasumo league create|enter|show` against the real server on loopback:
// what a user types, the table it prints, --json, and one-sentence errors.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <fstream>

#include "server_fixture.hpp"

namespace {

using namespace soda::test;

struct LeagueCli : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;

  void SetUp() override {
    auto c = test_config(dir.path() / "cli.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    c.min_round_interval = 0;
    server = std::make_unique<running_server>(std::move(c));
  }

  cli_result run(const std::string& args, const std::string& server_url = {}) {
    return run_cli(dir.path(),
                   server_url.empty() ? "http://127.0.0.1:" + std::to_string(server->port())
                                      : server_url,
                   args);
  }
};

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST_F(LeagueCli, CreateEnterAndShowStandingsAndFixtures) {
  ASSERT_EQ(run("register alice").code, 0);
  const std::string models = SODA_PROJECT_MODELS;
  ASSERT_EQ(run("upload " + models + "/inchworm.xml " + models + "/caterpillar.xml " + models +
                "/bulldozer.xml")
                .code,
            0);

  const auto created = run("league create friday --start +3 --interval 0 --seconds 1 --max-entries 3");
  ASSERT_EQ(created.code, 0) << created.err;
  EXPECT_NE(created.out.find("league 1 (friday), season 1: open"), std::string::npos) << created.out;
  EXPECT_NE(created.out.find("sodasumo league enter 1 MODEL"), std::string::npos) << created.out;

  for (int m = 1; m <= 3; ++m) {
    const auto e = run("league enter 1 " + std::to_string(m));
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("entered in league 1"), std::string::npos) << e.out;
  }
  const auto again = run("league enter 1 1");
  EXPECT_EQ(again.code, 1);
  EXPECT_EQ(lines(again.err), 1) << again.err;
  EXPECT_NE(again.err.find("already in league 1"), std::string::npos) << again.err;

  ASSERT_TRUE(wait_for(
      [&] {
        const auto j = nlohmann::json::parse(run("league show 1 --json").out, nullptr, false);
        return !j.is_discarded() && j["status"] == "done";
      },
      120));
  const auto shown = run("league show 1");
  ASSERT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("league 1 (friday), season 1: done"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("standings:"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("RANK  MODEL"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("fixtures:"), std::string::npos) << shown.out;
  for (const char* name : {"inchworm", "caterpillar", "bulldozer"}) {
    EXPECT_NE(shown.out.find(name), std::string::npos) << shown.out;
  }
  // 3 entrants (a bye each round): 6 rounds of one bout, so 6 fixture lines.
  const auto fixtures = shown.out.substr(shown.out.find("fixtures:"));
  EXPECT_EQ(lines(fixtures), 1 + 1 + 6) << fixtures;

  const auto j = nlohmann::json::parse(run("league show 1 --json").out);
  EXPECT_EQ(j["standings"].size(), 3u);
  EXPECT_EQ(j["schedule"].size(), 6u);
}

TEST_F(LeagueCli, ErrorsAreOneSentenceWithTheRightExitCode) {
  const auto no_token = run("league create x --start +60");
  EXPECT_EQ(no_token.code, 2);
  EXPECT_EQ(lines(no_token.err), 1) << no_token.err;
  ASSERT_EQ(run("register alice").code, 0);
  const auto past = run("league create x --start 2020-01-01T00:00:00Z");
  EXPECT_EQ(past.code, 1);
  EXPECT_NE(past.err.find("start_at is in the past."), std::string::npos) << past.err;
  const auto missing = run("league show 9");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("there is no league 9"), std::string::npos) << missing.err;
  EXPECT_EQ(lines(missing.err), 1);
  const auto bad_id = run("league show nine");
  EXPECT_EQ(bad_id.code, 2);
  // Nothing listens on port 1.
  const auto down = run("league show 1", "http://127.0.0.1:1");
  EXPECT_EQ(down.code, 4);
  EXPECT_EQ(lines(down.err), 1) << down.err;
}

}  // namespace
