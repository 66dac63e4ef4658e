// `sodasumo evolve --opponents URL --upload` against the real server binary on
// loopback (issue 15): the opponents come from the server's ladder and the
// champion goes back to it, with the token `sodasumo register` stored. Small
// creatures, a population of 4, two generations of 2-second bouts: the test
// checks the plumbing in a few seconds, not the GA's quality.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <boost/asio.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"

namespace {

namespace fs = std::filesystem;
using namespace soda::test;

// Small creatures, uploaded in this order, so with no match played the ladder
// (rating, then deviation, then id) lists them in this order too.
constexpr const char* ladder_models[] = {"pocket_tripod", "tumbling_cube", "inchworm"};
constexpr const char* seed_model = "box_trotter";

std::string evolve_args(const std::string& opponents, const fs::path& out) {
  return "evolve " + project_model_path(seed_model).string() + " --opponents " + opponents +
         " --top 2 --population 4 --generations 2 --seconds 2 --seed 5 --threads 1 --quiet --json --out '" +
         out.string() + "'";
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

std::string canonical_hash_of(const std::string& xml) {
  const auto m = soda::load_model(xml);
  if (!m) return "refused: " + m.error().to_string();
  return soda::canonical_hash(*m);
}

// A loopback port nothing listens on: one the kernel just handed out and
// took back.
unsigned short closed_port() {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

struct EvolveE2e : ::testing::Test {
  temp_dir dir;
  server_process server{dir.path() / "evolve.db", {"--no-ladder"}};
  std::string url = "http://127.0.0.1:" + std::to_string(server.port());
};

TEST_F(EvolveE2e, TheOpponentsComeFromTheLadderAndTheChampionGoesBackToIt) {
  const auto reg = run_cli(dir.path(), url, "register alice");
  ASSERT_EQ(reg.code, 0) << reg.err;
  std::string files;
  for (const char* name : ladder_models) files += " " + project_model_path(name).string();
  const auto up = run_cli(dir.path(), url, "upload" + files);
  ASSERT_EQ(up.code, 0) << up.err;

  // No --server: the champion goes where the opponents came from, with the
  // token stored for that server.
  const fs::path out = dir.path() / "run";
  const auto run = run_cli(dir.path(), "", evolve_args(url, out) + " --upload");
  ASSERT_EQ(run.code, 0) << run.err << server.log();
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["opponents"], 2) << run.out;  // --top 2 of the 3
  EXPECT_EQ(summary["generations"], 2);

  const std::string champion_xml = read_text(out / "champion.xml");
  const std::string champion_hash = summary["champion_hash"];
  EXPECT_EQ(canonical_hash_of(champion_xml), champion_hash);
  const std::string id = summary["uploaded_model_id"];
  const auto model = http_get(server.port(), "/api/models/" + id);
  ASSERT_EQ(model.status, 200u) << model.body;
  EXPECT_EQ(model.json()["hash"], champion_hash) << model.body;
  EXPECT_EQ(model.json()["name"], "evolved-" + champion_hash.substr(0, 8)) << model.body;
  const auto stored = http_get(server.port(), "/api/models/" + id + "/xml");
  ASSERT_EQ(stored.status, 200u) << stored.body;
  EXPECT_EQ(canonical_hash_of(stored.body), champion_hash);
  const auto listed = http_get(server.port(), "/api/models").json();
  EXPECT_EQ(listed["total"], 4) << listed.dump();

  // The same run against a folder of the ladder's top two gives the same
  // champion: the server's opponents were those two, and only those.
  const fs::path folder = dir.path() / "top2";
  fs::create_directories(folder);
  for (int i = 0; i < 2; ++i)
    fs::copy_file(project_model_path(ladder_models[i]), folder / (std::string(ladder_models[i]) + ".xml"));
  const auto offline = run_cli(dir.path(), url, evolve_args(folder.string(), dir.path() / "offline"));
  ASSERT_EQ(offline.code, 0) << offline.err;
  EXPECT_EQ(nlohmann::json::parse(offline.out)["champion_hash"], champion_hash);
}

TEST_F(EvolveE2e, ABadUrlOrAMissingTokenIsOneSentenceBeforeAnyBout) {
  const auto token = register_account(server.port(), "bob");
  ASSERT_EQ(upload(server.port(), token, read_text(project_model_path(ladder_models[0]))).status, 201u);

  struct failing {
    std::string opponents, token_option, expected;
    int code;
  };
  const failing cases[] = {
      {"http://127.0.0.1:" + std::to_string(closed_port()), " --token " + token, "refused the connection", 4},
      {"http://", " --token " + token, "is not a usable server URL", 2},
      // No one registered in this test's config home, nor set a token.
      {url, "", "no token for " + url, 2},
  };
  int n = 0;
  for (const auto& c : cases) {
    const fs::path out = dir.path() / ("run" + std::to_string(n++));
    const auto r = run_cli(dir.path(), "", evolve_args(c.opponents, out) + " --upload" + c.token_option);
    EXPECT_EQ(r.code, c.code) << c.opponents << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.opponents << ": " << r.err;
    EXPECT_TRUE(r.err.starts_with("sodasumo: ")) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out / "fitness.csv")) << c.opponents << ": evolved before failing";
  }
}

}  // namespace
