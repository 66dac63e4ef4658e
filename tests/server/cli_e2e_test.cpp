// The sodasumo CLI binary against the real server on loopback: what a user
// types, with exit codes and one-sentence errors.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>

#include "server_fixture.hpp"

namespace {

using namespace soda::test;

struct CliE2e : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;

  void SetUp() override {
    auto c = test_config(dir.path() / "cli.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    server = std::make_unique<running_server>(std::move(c));
  }

  cli_result run(const std::string& args) {
    return run_cli(dir.path(), "http://127.0.0.1:" + std::to_string(server->port()), args);
  }
};

TEST_F(CliE2e, RegisterUploadChallengeAndDownloadTheReplay) {
  const auto reg = run("register alice");
  ASSERT_EQ(reg.code, 0) << reg.err;
  EXPECT_NE(reg.out.find("sst_"), std::string::npos);

  const std::string models = SODA_PROJECT_MODELS;
  const auto bad = (dir.path() / "bad.xml").string();
  std::ofstream(bad) << "<html>not a model</html>";
  const auto up = run("upload " + models + "/inchworm.xml " + models + "/caterpillar.xml " + bad);
  EXPECT_EQ(up.code, 1);  // one of three failed
  EXPECT_NE(up.out.find("model 1"), std::string::npos) << up.out;
  EXPECT_NE(up.out.find("bad.xml: error"), std::string::npos) << up.out;
  EXPECT_NE(up.err.find("1 of 3 files were not uploaded"), std::string::npos) << up.err;

  const auto again = run("upload " + models + "/inchworm.xml");
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.err.find("already on the server as model 1"), std::string::npos) << again.err;

  const auto ladder = run("ladder");
  EXPECT_EQ(ladder.code, 0) << ladder.err;
  EXPECT_NE(ladder.out.find("inchworm"), std::string::npos);
  EXPECT_NE(ladder.out.find("caterpillar"), std::string::npos);

  const auto bout = run("challenge 1 2 --seconds 5 --wait");
  ASSERT_EQ(bout.code, 0) << bout.err;
  EXPECT_NE(bout.out.find("done"), std::string::npos) << bout.out;
  EXPECT_NE(bout.out.find("251 frames"), std::string::npos) << bout.out;

  const auto file = (dir.path() / "bout.replay").string();
  const auto replay = run("replay 1 -o " + file);
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_GT(std::filesystem::file_size(file), 1000u);
  const auto svg = run("replay " + file + " --svg " + (dir.path() / "bout.svg").string());
  EXPECT_EQ(svg.code, 0) << svg.err;

  const auto json = run("bout 1 --json");
  ASSERT_EQ(json.code, 0);
  EXPECT_EQ(nlohmann::json::parse(json.out)["status"], "done");
}

TEST_F(CliE2e, ErrorsAreOneSentenceWithANonZeroExitCode) {
  const auto no_token = run("upload " + std::string(SODA_PROJECT_MODELS) + "/inchworm.xml");
  EXPECT_NE(no_token.code, 0);
  EXPECT_EQ(std::count(no_token.err.begin(), no_token.err.end(), '\n'), 1) << no_token.err;
  const auto missing = run("bout 99");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("there is no bout 99"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
}

}  // namespace
