#include "server_fixture.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include "postgres_fixture.hpp"
#include "storage/sql/sqlite_connection.hpp"

extern char** environ;

namespace soda::test {

temp_dir::temp_dir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("sodasumo-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

temp_dir::~temp_dir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

bool testing_postgres() {
  static const bool on = [] {
    const char* backend = std::getenv("SODASUMO_TEST_BACKEND");
    return backend && std::string_view(backend) == "postgresql";
  }();
  return on;
}

namespace {

// The schemas of this process's tests, by the path each stands for.
struct schema_registry {
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<postgres_schema>> schemas;
};
schema_registry& registry() {
  static schema_registry r;
  return r;
}

// Without a PostgreSQL server to run on, the PostgreSQL pass skips every
// test. The schemas are dropped when the tests end, while libpq can still
// run: not at exit, when the libraries' own static state may be gone.
class backend_environment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (testing_postgres() && !postgres_server_url())
      GTEST_SKIP() << "SODASUMO_TEST_BACKEND=postgresql needs SODASUMO_TEST_POSTGRES (scripts/postgres.sh)";
  }
  void TearDown() override {
    auto& r = registry();
    std::scoped_lock lock(r.mutex);
    r.schemas.clear();
  }
};
[[maybe_unused]] const auto* const backend_env =
    ::testing::AddGlobalTestEnvironment(new backend_environment);

}  // namespace

std::string test_database(const std::filesystem::path& sqlite_path) {
  if (!testing_postgres()) return sqlite_path.string();
  // Schemas live until the tests end; ctest runs one test per process.
  auto& r = registry();
  std::scoped_lock lock(r.mutex);
  auto& schema = r.schemas[sqlite_path.string()];
  if (!schema) schema = std::make_unique<postgres_schema>(postgres_server_url());
  return schema->url();
}

std::unique_ptr<server::storage::sql::connection> open_raw(const std::filesystem::path& db) {
  if (testing_postgres()) return server::storage::sql::open_postgres(test_database(db));
  return server::storage::sql::open_sqlite(db.string());
}

std::int64_t query_int(server::storage::sql::connection& c, std::string_view statement) {
  const auto rows = c.run(statement).rows;
  if (rows.empty()) throw std::runtime_error("no row from " + std::string(statement));
  return rows.front().int64(0);
}

server::config test_config(const std::filesystem::path& db) {
  server::config c;
  c.listen = "127.0.0.1:0";
  c.database = test_database(db);
  c.db_connections = 4;
  c.workers = 2;
  c.io_threads = 2;
  c.ladder_settings.seconds = 10;  // quick bouts: the tests check plumbing, not physics
  c.ladder_settings.placement_matches = 3;
  c.log_level = "warn";
  return c;
}

running_server::running_server(server::config c) {
  spdlog::set_level(spdlog::level::warn);
  app_ = std::make_unique<server::app>(std::move(c));
  thread_ = std::thread([this] { app_->run(false); });
}

running_server::~running_server() { stop(); }

void running_server::stop() {
  if (!thread_.joinable()) return;
  app_->stop();
  thread_.join();
}

cli_result run_cli(const std::filesystem::path& dir, const std::string& server_url,
                   const std::string& args) {
  const auto out = dir / "out.txt", err = dir / "err.txt";
  const std::string server = server_url.empty() ? "" : " --server " + server_url;
  const std::string cmd = "XDG_CONFIG_HOME='" + (dir / "config").string() + "' " + SODA_CLI_BINARY + server + " " +
                          args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  cli_result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream o(out), e(err);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string register_account(unsigned short port, const std::string& name) {
  const auto r = http_post(port, "/api/accounts", nlohmann::json{{"name", name}}.dump());
  if (r.status != 201) throw std::runtime_error("register failed: " + r.body);
  return r.json().at("token").get<std::string>();
}

http_result upload(unsigned short port, const std::string& token, const std::string& xml,
                   const std::string& name) {
  header_map h = bearer(token);
  h["Content-Type"] = "application/xml";
  return http_post(port, name.empty() ? "/api/models" : "/api/models?name=" + name, xml, h);
}

bool wait_for(const std::function<bool()>& done, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

std::filesystem::path project_model_path(const std::string& name) {
  return std::filesystem::path(SODA_PROJECT_MODELS) / (name + ".xml");
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tomorrow() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now() + std::chrono::hours(24));
  std::tm utc{};
  gmtime_r(&t, &utc);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return out;
}

server_process::server_process(const std::filesystem::path& db, std::vector<std::string> extra) {
  const auto dir = db.parent_path();
  const auto port_file = dir / ("port-" + std::to_string(std::random_device{}()));
  log_path_ = dir / "server.log";
  // SODA_TEST_SERVER_BINARY runs another build's server (an older one, to see
  // a test fail on the code it guards against).
  const char* other = std::getenv("SODA_TEST_SERVER_BINARY");
  const std::string binary = other && *other ? other : SODA_SERVER_BINARY;
  std::vector<std::string> args = {binary,           "--listen",    "127.0.0.1:0",
                                   "--db",             test_database(db), "--port-file",
                                   port_file.string(), "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);

  const bool up = wait_for(
      [&] {
        std::ifstream in(port_file);
        int p = 0;
        if (in >> p && p > 0) {
          port_ = static_cast<unsigned short>(p);
          return true;
        }
        return false;
      },
      60);
  std::filesystem::remove(port_file);
  if (!up) {
    kill(SIGKILL);
    throw std::runtime_error("the server did not start: " + log());
  }
}

server_process::~server_process() {
  if (!status_) {
    kill(SIGKILL);
    wait();
  }
}

void server_process::kill(int signal) {
  if (!status_) ::kill(pid_, signal);
}

int server_process::wait() {
  if (!status_) {
    int st = 0;
    ::waitpid(pid_, &st, 0);
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  }
  return *status_;
}

std::string server_process::log() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace soda::test
