// The sodasumo command line, run in-process: outputs, JSON fields, exit codes
// and one-sentence errors.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "cli.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

using result = test::cli_result;
using test::sodasumo;

std::string model_path(const std::string& name) {
  const auto names = test::project_model_names();
  return (test::project_models_dir() / (name + ".xml")).string();
}

std::string first_project_model() { return model_path(test::project_model_names().at(0)); }
std::string second_project_model() { return model_path(test::project_model_names().at(1)); }

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sodasumo-cli-test-" + std::to_string(::getpid()) + "-" + name);
}

TEST(Cli, BoutPrintsTheResultAsJson) {
  const auto r = sodasumo({"bout", first_project_model(), second_project_model(), "--json", "--seconds", "10"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ruleset"], "classic");
  EXPECT_EQ(j["frames"], 501);
  for (const char* k : {"score", "winner", "first_contact", "left", "right", "trajectory_hash", "tunnelled"})
    EXPECT_TRUE(j.contains(k)) << k;
  const int score = j["score"];
  EXPECT_EQ(j["winner"], score > 0 ? "left" : score < 0 ? "right" : "draw");
  EXPECT_EQ(j["left"]["name"], test::project_model_names().at(0));
  EXPECT_TRUE(j["left"]["flipped"].is_boolean());
  EXPECT_EQ(j["trajectory_hash"].get<std::string>().size(), 16u);
  EXPECT_TRUE(j["first_contact"].is_null() || j["first_contact"].contains("frame"));
}

TEST(Cli, BoutIsTheSameEveryTime) {
  const auto a = sodasumo({"bout", first_project_model(), second_project_model(), "--json", "--ruleset", "arena"});
  const auto b = sodasumo({"bout", first_project_model(), second_project_model(), "--json", "--ruleset", "arena"});
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(nlohmann::json::parse(a.out)["ruleset"], "arena");
}

// setenv for one test; the kernels the CLI chose are put back too.
struct kernels_variable {
  explicit kernels_variable(const char* value) { ::setenv("SODASUMO_VECTOR_KERNELS", value, 1); }
  ~kernels_variable() { ::unsetenv("SODASUMO_VECTOR_KERNELS"); }
  test::scoped_vector_kernels restore{vector_kernels::widest};
};

TEST(Cli, BaselineKernelsGiveTheSameBoutAndABadValueIsAUsageError) {
  const std::vector<std::string> args{"bout", first_project_model(), second_project_model(), "--json"};
  const auto widest = sodasumo(args);
  ASSERT_EQ(widest.code, 0) << widest.err;
  {
    const kernels_variable baseline("baseline");
    const auto r = sodasumo(args);
    EXPECT_NE(vector_kernels_in_use(), "avx512f");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, widest.out);
  }
  const kernels_variable bad("fastest");
  const auto r = sodasumo(args);
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_EQ(r.err, "sodasumo: SODASUMO_VECTOR_KERNELS must be 'widest' or 'baseline', not 'fastest'.\n");
}

TEST(Cli, BoutWithoutJsonPrintsOneLine) {
  const auto r = sodasumo({"bout", first_project_model(), second_project_model(), "--left", "inverted"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(" vs "), std::string::npos);
  EXPECT_NE(r.out.find("(inverted)"), std::string::npos);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST(Cli, ReplayFileAndItsPicture) {
  const auto replay = temp_file("bout.replay"), svg = temp_file("bout.svg");
  auto r = sodasumo({"bout", first_project_model(), second_project_model(), "--replay", replay.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_GT(std::filesystem::file_size(replay), 100u);
  r = sodasumo({"replay", replay.string(), "--svg", svg.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(svg.c_str()));
  EXPECT_STREQ(doc.document_element().name(), "svg");
  // A damaged replay is refused, not drawn.
  {
    std::fstream f(replay, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    f.put('\x7f');
  }
  r = sodasumo({"replay", replay.string(), "--svg", svg.string()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_NE(r.err.find("is not a valid replay"), std::string::npos) << r.err;
  std::filesystem::remove(replay);
  std::filesystem::remove(svg);
}

TEST(Cli, ValidateReportsEachFileAndFailsOnABadOne) {
  const auto bad = temp_file("bad.xml");
  std::ofstream(bad) << "<html><body>not a model</body></html>";
  const auto r = sodasumo({"validate", first_project_model(), bad.string()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_NE(r.out.find(first_project_model() + ": ok ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ": error: line 1: this is an HTML web page"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  std::filesystem::remove(bad);
}

TEST(Cli, InfoShowsCountsAndDirection) {
  const auto r = sodasumo({"info", first_project_model(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["masses"].get<int>(), 0);
  EXPECT_TRUE(j["natural_direction"] == "left" || j["natural_direction"] == "right");
  EXPECT_EQ(j["canonical_hash"].get<std::string>().size(), 32u);
}

TEST(Cli, ErrorsAreOneSentenceWithTheRightExitCode) {
  auto r = sodasumo({"bout", "/no/such/file.xml", first_project_model()});
  EXPECT_EQ(r.code, cli::io_error);
  EXPECT_EQ(r.err, "sodasumo: cannot read '/no/such/file.xml': No such file or directory.\n");
  r = sodasumo({"bout", first_project_model(), second_project_model(), "--ruleset", "sumo"});
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_NE(r.err.find("unknown ruleset 'sumo'"), std::string::npos);
  r = sodasumo({"bout", first_project_model(), second_project_model(), "--seconds", "0"});
  EXPECT_EQ(r.code, cli::usage);
  r = sodasumo({"frobnicate"});
  EXPECT_EQ(r.code, cli::usage);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = sodasumo({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("bout"), std::string::npos);
}

TEST(Cli, RefusesTheDownloadedHtmlPage) {
  SODA_REQUIRE_SHARED_MODELS();
  const auto page = (test::shared_models_dir() / "invalid" / "downloaded-html-page.xml").string();
  const auto r = sodasumo({"bout", page, first_project_model()});
  EXPECT_EQ(r.code, cli::bad_input);
  EXPECT_NE(r.err.find("HTML web page"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace soda
