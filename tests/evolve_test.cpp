// The GA (cli/src/evolve/ga.hpp) and `sodasumo evolve`: determinism across
// thread counts, the files it writes, the breeder protocol, and the issue's
// quality figure against the real models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "evolve/breeder.hpp"
#include "evolve/ga.hpp"
#include "soda/bout_batch.hpp"
#include "soda/model_hash.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

namespace fs = std::filesystem;

evolve::ga_settings small(int threads) {
  evolve::ga_settings s;
  s.population = 6;
  s.generations = 3;
  s.seed = 42;
  s.threads = threads;
  s.bout.seconds = 4;
  s.hall_of_fame = 2;
  return s;
}

std::vector<model> project(std::initializer_list<const char*> names) {
  std::vector<model> out;
  for (const char* n : names) out.push_back(test::project_model(n));
  return out;
}

std::vector<std::string> hashes(const evolve::generation_report& r) {
  std::vector<std::string> out;
  for (const auto& i : r.population) out.push_back(i.hash);
  return out;
}

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("soda_evolve_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(BoutBatch, ResultsComeBackInJobOrderWhateverTheThreads) {
  const auto models = project({"caterpillar", "bulldozer", "inchworm", "jelly_blob"});
  bout_settings s;
  s.rules = ruleset::arena;
  s.seconds = 3;
  std::vector<bout_job> jobs;
  for (const auto& a : models)
    for (const auto& b : models) jobs.push_back({&a, &b, s});
  const auto one = run_bouts(jobs, 1);
  const auto two = run_bouts(jobs, 2);
  ASSERT_EQ(one.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(one[i].trajectory_hash, two[i].trajectory_hash) << i;
    EXPECT_EQ(one[i].trajectory_hash, run_bout(*jobs[i].left, *jobs[i].right, s).trajectory_hash) << i;
  }
}

TEST(Evolve, TheSameSeedGivesTheSameChampionWhateverTheThreads) {
  const auto seeds = project({"inchworm"});
  const auto opponents = project({"caterpillar", "bulldozer", "pocket_tripod"});
  std::vector<std::vector<std::string>> gens1, gens2;
  evolve::callbacks cb1, cb2;
  cb1.on_generation = [&](const evolve::generation_report& r) { gens1.push_back(hashes(r)); };
  cb2.on_generation = [&](const evolve::generation_report& r) { gens2.push_back(hashes(r)); };
  const auto one = evolve::run(seeds, opponents, small(1), cb1);
  const auto two = evolve::run(seeds, opponents, small(2), cb2);
  EXPECT_EQ(one.population[one.champion].hash, two.population[two.champion].hash);
  EXPECT_EQ(one.best, two.best);
  EXPECT_EQ(gens1, gens2);
  ASSERT_EQ(gens1.size(), 3u);
  EXPECT_NE(gens1[0], gens1[2]) << "the population should change";

  auto other = small(2);
  other.seed = 43;
  EXPECT_NE(hashes(evolve::run(seeds, opponents, other)), hashes(two));
}

TEST(Evolve, FitnessIsTheMatchPointsAgainstEveryOpponent) {
  const auto seeds = project({"inchworm", "caterpillar"});
  const auto opponents = project({"bulldozer", "pocket_tripod"});
  auto s = small(2);
  s.generations = 1;
  s.hall_of_fame = 0;
  const auto r = evolve::run(seeds, opponents, s);
  for (std::size_t i = 0; i < 2; ++i) {
    double expected = 0;
    for (const auto& o : opponents) expected += evolve::match_points(r.population[i].creature, o, s.bout);
    EXPECT_EQ(r.population[i].fitness, expected);
    EXPECT_EQ(r.population[i].opponent_points, expected);
    EXPECT_EQ(r.population[i].origin, "seed");
  }
}

TEST(EvolveCommand, WritesChampionsCsvAndPlot) {
  const fs::path out = temp_dir("files");
  const std::string models = SODA_PROJECT_MODELS;
  const auto r = test::sodasumo({"evolve", models + "/inchworm.xml", "--opponents", models, "--population", "4",
                                 "--generations", "2", "--seconds", "2", "--threads", "2", "--seed", "7", "--out",
                                 out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "champions" / "gen-000.xml"));
  EXPECT_TRUE(fs::is_regular_file(out / "champions" / "gen-001.xml"));
  EXPECT_TRUE(fs::is_regular_file(out / "champion.xml"));
  const std::string csv = test::read_file(out / "fitness.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv.rfind("generation,best,median,", 0), 0u);
  EXPECT_NE(test::read_file(out / "fitness.svg").find("<polyline"), std::string::npos);
  EXPECT_NE(r.err.find("generation 2/2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bouts/s"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("against the 13 opponents"), std::string::npos) << r.out;
  const model champion = test::load_or_die(out / "champion.xml");
  EXPECT_EQ(canonical_hash(champion), r.out.substr(9, 32));
  fs::remove_all(out);
}

TEST(EvolveCommand, RefusesBadInputWithOneSentence) {
  const std::string models = SODA_PROJECT_MODELS;
  const fs::path out = temp_dir("bad");
  auto r = test::sodasumo({"evolve", models + "/inchworm.xml", "--opponents", "/nonexistent", "--out", out.string()});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  r = test::sodasumo({"evolve", models + "/inchworm.xml", "--population", "4", "--elites", "4", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--elites"), std::string::npos) << r.err;
  fs::remove_all(out);
}

// An identity breeder in Python (no bindings needed): the protocol end to end.
TEST(EvolveCommand, RunsAnExternalBreeder) {
  const fs::path out = temp_dir("breeder");
  const std::string models = SODA_PROJECT_MODELS;
  const std::string breeder =
      "/usr/bin/python3 -c \"import sys, json\n"
      "lines = [json.loads(l) for l in sys.stdin]\n"
      "assert lines[0]['type'] == 'generation' and lines[-1]['type'] == 'end'\n"
      "for l in lines[1:-1]: print(json.dumps({'xml': l['xml']}))\"";
  auto r = test::sodasumo({"evolve", models + "/inchworm.xml", "--opponents", models, "--population", "3",
                           "--generations", "2", "--seconds", "2", "--out", out.string(), "--breeder", breeder,
                           "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string input = test::read_file(out / "breeder_in.jsonl");
  EXPECT_EQ(std::count(input.begin(), input.end(), '\n'), 5);
  EXPECT_NE(input.find("\"fitness\""), std::string::npos);

  r = test::sodasumo({"evolve", models + "/inchworm.xml", "--population", "3", "--generations", "2", "--seconds",
                      "2", "--out", out.string(), "--breeder", "echo '{\"xml\": \"<nope/>\"}'", "--quiet"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("child 1, which the loader refuses"), std::string::npos) << r.err;
  r = test::sodasumo({"evolve", models + "/inchworm.xml", "--population", "3", "--generations", "2", "--seconds",
                      "2", "--out", out.string(), "--breeder", "exit 3", "--quiet"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("exit status 3"), std::string::npos) << r.err;
  fs::remove_all(out);
}

}  // namespace
}  // namespace soda
