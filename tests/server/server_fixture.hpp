// The real server, in-process, on an ephemeral loopback port with its own
// temporary database; and the real server binary as a child process, for
// the tests that kill it.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app.hpp"
#include "config.hpp"
#include "storage/sql/connection.hpp"
#include "test_http.hpp"

namespace soda::test {

// A fresh folder under the system's temp dir, removed at the end.
class temp_dir {
 public:
  temp_dir();
  ~temp_dir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The backend the server tests run on: SQLite files, or, with
// SODASUMO_TEST_BACKEND=postgresql, the PostgreSQL server in
// SODASUMO_TEST_POSTGRES (scripts/postgres.sh; ctest runs every server test
// both ways, the second under the "pg." prefix).
bool testing_postgres();

// Where a test's database lives: `sqlite_path` itself, or on PostgreSQL the URL
// of a schema of its own, the same one each time the test names that path (a
// server restarted on "its file" finds its data) and dropped when the test ends.
std::string test_database(const std::filesystem::path& sqlite_path);

// For the tests of SQLite's own behaviour (its file, its locks, its PRAGMAs).
#define SODA_SQLITE_ONLY()                                                         \
  do {                                                                             \
    if (::soda::test::testing_postgres()) GTEST_SKIP() << "SQLite's own behaviour"; \
  } while (false)

// A connection of the test's own to test_database(db), for checks straight
// on the rows, in SQL both engines read alike.
std::unique_ptr<server::storage::sql::connection> open_raw(const std::filesystem::path& db);
// The first column of the first row.
std::int64_t query_int(server::storage::sql::connection& c, std::string_view statement);

// A server config on test_database(db).
server::config test_config(const std::filesystem::path& db);

class running_server {
 public:
  explicit running_server(server::config c);
  ~running_server();
  unsigned short port() const { return app_->port(); }
  server::app& app() { return *app_; }
  void stop();

 private:
  std::unique_ptr<server::app> app_;
  std::thread thread_;
};

// Registers an account; returns its token.
std::string register_account(unsigned short port, const std::string& name);
// Uploads a file's XML; returns the response.
http_result upload(unsigned short port, const std::string& token, const std::string& xml,
                   const std::string& name = {});
// This moment plus a day, as the API takes times ("2026-12-23T10:00:00Z").
std::string tomorrow();
// Polls until `done` holds or `seconds` pass; returns whether it held.
bool wait_for(const std::function<bool()>& done, double seconds);

std::filesystem::path project_model_path(const std::string& name);

struct cli_result {
  int code = -1;
  std::string out, err;
};
// The real CLI binary, `sodasumo --server URL ARGS` (ARGS is shell text),
// with its config home and its output files in `dir`, so stdout is not a
// terminal and no test shares another's stored token. An empty URL leaves
// --server out, for what a command does when it is not told.
cli_result run_cli(const std::filesystem::path& dir, const std::string& server_url,
                   const std::string& args);
std::string read_text(const std::filesystem::path& p);

// The server binary as a child process.
class server_process {
 public:
  server_process(const std::filesystem::path& db, std::vector<std::string> extra_args = {});
  ~server_process();
  unsigned short port() const { return port_; }
  int pid() const { return pid_; }
  void kill(int signal);
  int wait();  // exit code, or 128 + signal
  std::string log() const;

 private:
  int pid_ = -1;
  unsigned short port_ = 0;
  std::filesystem::path log_path_;
  std::optional<int> status_;
};

}  // namespace soda::test
