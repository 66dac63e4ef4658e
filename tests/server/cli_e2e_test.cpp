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

// The ladder of issue 13 through the CLI: four small creatures play their six
// pairings and the ladder goes idle; `ladder`, `ladder --matrix` and
// `models ID` show what the server holds.
TEST(CliLadderE2e, TheLadderCompletesAndTheCliShowsItsFacts) {
  temp_dir dir;
  auto c = test_config(dir.path() / "ladder.db");
  c.ladder_settings.seconds = 1;
  running_server server(std::move(c));
  const auto port = server.port();
  const std::string url = "http://127.0.0.1:" + std::to_string(port);
  const auto token = register_account(port, "alice");
  for (const auto* name : {"inchworm", "caterpillar", "box_trotter", "pocket_tripod"})
    ASSERT_EQ(upload(port, token, read_text(project_model_path(name))).status, 201u) << name;
  const std::string done = "ladder (arena, 1 s): all 6 pairings played, none wanted, idle\n";
  cli_result ladder;
  ASSERT_TRUE(wait_for(
      [&] {
        ladder = run_cli(dir.path(), url, "ladder");
        return ladder.code == 0 && ladder.out.ends_with(done);
      },
      120))
      << ladder.out << ladder.err;
  EXPECT_NE(ladder.out.find("RANK  RATING"), std::string::npos) << ladder.out;
  const auto page = http_get(port, "/api/ladder").json();
  ASSERT_EQ(page["ladder"].size(), 4u);
  for (const auto& e : page["ladder"]) {
    // Each row: its name and its record of three facts.
    const std::string wdl = std::to_string(e["wins"].get<int>()) + "-" + std::to_string(e["draws"].get<int>()) + "-" +
                            std::to_string(e["losses"].get<int>());
    const auto row = ladder.out.find(wdl + "  " + e["model"]["name"].get<std::string>());
    EXPECT_NE(row, std::string::npos) << wdl << "\n" << ladder.out;
  }

  const auto matrix = run_cli(dir.path(), url, "ladder --matrix --top 4");
  ASSERT_EQ(matrix.code, 0) << matrix.err;
  EXPECT_NE(matrix.out.find("head to head of the top 4"), std::string::npos) << matrix.out;
  EXPECT_NE(matrix.out.find("6 of 6 pairings among them played"), std::string::npos) << matrix.out;

  const auto first = page["ladder"][0]["model"]["id"].get<int>();
  const auto model = run_cli(dir.path(), url, "models " + std::to_string(first));
  ASSERT_EQ(model.code, 0) << model.err;
  EXPECT_NE(model.out.find("ladder facts (3, newest first"), std::string::npos) << model.out;
  EXPECT_NE(model.out.find("rating history (after each of its 3 facts"), std::string::npos) << model.out;
  const auto facts = http_get(port, "/api/models/" + std::to_string(first) + "/facts").json();
  for (const auto& f : facts["facts"])
    EXPECT_NE(model.out.find(f["opponent"]["name"].get<std::string>()), std::string::npos) << model.out;
  const auto as_json = run_cli(dir.path(), url, "models " + std::to_string(first) + " --json");
  ASSERT_EQ(as_json.code, 0) << as_json.err;
  EXPECT_EQ(nlohmann::json::parse(as_json.out)["ladder_facts"]["facts"].size(), 3u);
}

}  // namespace
