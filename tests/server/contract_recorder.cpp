#include "contract_recorder.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace soda::test::contract {
namespace {

// Bodies past this are recorded as their size only: the contract is about
// shapes, and the limit tests send megabytes on purpose.
constexpr std::size_t max_recorded_body = 256 * 1024;

class recorder {
 public:
  static recorder& instance() {
    static recorder r;
    return r;
  }
  bool enabled() const { return out_.is_open(); }
  void write(nlohmann::json line) {
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
      line["test"] = std::string(info->test_suite_name()) + "." + info->name();
    }
    // Hostile-input tests send invalid UTF-8: keep the line JSON regardless.
    const auto text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::lock_guard lock(mutex_);
    out_ << text << '\n';
    out_.flush();
  }

 private:
  recorder() {
    const char* dir = std::getenv("SODASUMO_CONTRACT_DIR");
    if (!dir || !*dir) return;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const auto file = std::filesystem::path(dir) / ("server_tests-" + std::to_string(::getpid()) + ".jsonl");
    out_.open(file, std::ios::app);
  }
  std::mutex mutex_;
  std::ofstream out_;
};

void put_body(nlohmann::json& line, const char* key, const std::string& body) {
  if (body.size() <= max_recorded_body) {
    line[key] = body;
  } else {
    line[std::string(key) + "_size"] = body.size();
  }
}

}  // namespace

void record_http(const std::string& method, const std::string& target,
                 const std::string& request_type, const std::string& request_body,
                 const http_result& response) {
  auto& r = recorder::instance();
  if (!r.enabled()) return;
  nlohmann::json line{{"kind", "http"},
                      {"method", method},
                      {"target", target},
                      {"status", response.status},
                      {"request_type", request_type},
                      {"response_type", response.header("content-type")}};
  put_body(line, "request", request_body);
  // Replays and static files are bytes; only text can be checked against a schema.
  const auto type = response.header("content-type");
  const bool text = type.find("json") != std::string::npos || type.starts_with("text/") ||
                    type.find("yaml") != std::string::npos;
  put_body(line, "response", text ? response.body : std::string());
  if (!text) line["response_size"] = response.body.size();
  r.write(std::move(line));
}

void record_ws_text(const std::string& target, const std::string& text) {
  auto& r = recorder::instance();
  if (!r.enabled()) return;
  r.write({{"kind", "ws"}, {"target", target}, {"message", text}});
}

}  // namespace soda::test::contract
