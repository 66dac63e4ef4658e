// The server binary's flags as an operator passes them: a flag takes effect
// and says so in the start-up log; a bad value stops the start with a usage
// error and creates nothing.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "server_fixture.hpp"
#include "test_http.hpp"

namespace {

using namespace soda::test;

TEST(ServerFlags, BaselineKernelsAreUsedAndNamedInTheStartUpLog) {
  temp_dir dir;
  server_process server(dir.path() / "kernels.db", {"--vector-kernels", "baseline"});
  ASSERT_TRUE(wait_for([&] { return server.log().find(" kernels)") != std::string::npos; }, 30)) << server.log();
  EXPECT_EQ(server.log().find("avx512f kernels"), std::string::npos) << server.log();
  EXPECT_EQ(http_get(server.port(), "/api/ladder").status, 200);
  server.kill(SIGTERM);
  EXPECT_EQ(server.wait(), 0) << server.log();
}

TEST(ServerFlags, AnUnknownKernelSetIsAUsageErrorAndCreatesNoDatabase) {
  temp_dir dir;
  const auto db = dir.path() / "never.db";
  const auto out = dir.path() / "out.txt";
  std::ostringstream cmd;
  cmd << SODA_SERVER_BINARY << " --vector-kernels fastest --db '" << db.string() << "' > '" << out.string()
      << "' 2>&1";
  const int status = std::system(cmd.str().c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string said = read_text(out);
  EXPECT_NE(said.find("--vector-kernels"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists(db));
}

}  // namespace

namespace {

TEST(ServerFlags, AnAdminTokenOnTheCommandLineIsWarnedAboutAndTheFileLimitIsLogged) {
  temp_dir dir;
  server_process server(dir.path() / "admin.db", {"--admin-token", "sst_visible", "--synchronous", "full"});
  ASSERT_TRUE(wait_for([&] { return server.log().find("listening on") != std::string::npos; }, 30));
  EXPECT_NE(server.log().find("--admin-token, which any local user can read in ps"), std::string::npos)
      << server.log();
  EXPECT_NE(server.log().find("open files: soft limit"), std::string::npos) << server.log();
  const auto me = http_get(server.port(), "/api/accounts/me", bearer("sst_visible"));
  EXPECT_EQ(me.status, 200u);
  EXPECT_EQ(me.json()["admin"], true);
  server.kill(SIGTERM);
  EXPECT_EQ(server.wait(), 0) << server.log();
}

TEST(ServerFlags, AnAdminTokenFromTheEnvironmentIsNotWarnedAbout) {
  temp_dir dir;
  ::setenv("SODASUMO_ADMIN_TOKEN", "sst_from_env", 1);
  server_process server(dir.path() / "admin.db");
  ::unsetenv("SODASUMO_ADMIN_TOKEN");
  ASSERT_TRUE(wait_for([&] { return server.log().find("listening on") != std::string::npos; }, 30));
  EXPECT_EQ(server.log().find("--admin-token, which"), std::string::npos) << server.log();
  EXPECT_EQ(http_get(server.port(), "/api/accounts/me", bearer("sst_from_env")).json()["admin"], true);
}

}  // namespace
