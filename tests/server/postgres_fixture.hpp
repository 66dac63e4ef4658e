// What the PostgreSQL tests share: the real server scripts/postgres.sh runs
// (its URL in SODASUMO_TEST_POSTGRES; a test skips without it), and a fresh
// schema per test, dropped afterwards. Every connection a test opens through
// url() sees only its own schema (search_path), so tests never share tables,
// and a test may open as many sessions as it likes.
#pragma once

#include <atomic>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "server_fixture.hpp"
#include "storage/sql/postgres_connection.hpp"

namespace soda::test {

inline const char* postgres_server_url() { return std::getenv("SODASUMO_TEST_POSTGRES"); }

class postgres_schema {
 public:
  explicit postgres_schema(std::string server) : server_(std::move(server)) {
    static std::atomic<int> counter{0};
    name_ = "test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" +
            std::to_string(std::random_device{}() % 1000000);
    server::storage::sql::postgres_connection(server_).run_script("CREATE SCHEMA " + name_);
  }
  ~postgres_schema() {
    try {
      server::storage::sql::postgres_connection(server_).run_script("DROP SCHEMA " + name_ +
                                                                    " CASCADE");
    } catch (const std::exception&) {
      // The server is gone: nothing to clean up.
    }
  }
  postgres_schema(const postgres_schema&) = delete;
  postgres_schema& operator=(const postgres_schema&) = delete;

  const std::string& name() const { return name_; }
  std::string url() const {
    return server_ + (server_.find('?') == std::string::npos ? "?" : "&") +
           "options=-c%20search_path%3D" + name_;
  }

 private:
  std::string server_;
  std::string name_;
};

struct postgres_fixture : ::testing::Test {
  std::optional<postgres_schema> schema;

  void SetUp() override {
    // These tests talk to PostgreSQL themselves, whichever pass runs them.
    if (testing_postgres()) GTEST_SKIP() << "runs in the SQLite pass already";
    const char* url = postgres_server_url();
    if (!url) GTEST_SKIP() << "SODASUMO_TEST_POSTGRES is not set (scripts/postgres.sh start)";
    schema.emplace(url);
  }
  std::unique_ptr<server::storage::sql::postgres_connection> connect() const {
    return std::make_unique<server::storage::sql::postgres_connection>(schema->url());
  }
};

}  // namespace soda::test
