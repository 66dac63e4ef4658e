// Fetching model files for POST /api/models/import, off the IO threads.
//
// Threading: the service owns one thread running its own io_context; every
// fetch is a chain of async operations (resolve, connect, TLS handshake,
// write, read, each redirect again) on that thread, so none ever waits on an
// IO thread, and the thread itself never blocks but for the handler's own
// work (the upload checks, which the IO threads would do for an upload too).
// At most `max_concurrent` fetches are under way; beyond that a fetch is
// refused `busy` at once.
//
// Each fetch has one deadline for all of it, redirects included: a timer that,
// when it fires, answers `timeout` and cancels whatever is pending. A body is
// read at most to `max_bytes` (the parser stops past it). Every hop is
// checked the same way: the host must be on the allowlist, and, unless the
// host is also on the private list, every address it resolves to must be
// public (address_policy.hpp); the connection then goes to exactly those
// checked addresses, never to a second resolution of the name.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ssl/context.hpp>
#include <tl/expected.hpp>

#include "import/import_refusal.hpp"
#include "import/import_settings.hpp"
#include "import/import_url.hpp"

namespace soda::server::import {

struct fetched {
  std::string body;
  std::string content_type;
  fetch_target from;  // the last hop, after redirects
};
using fetch_result = tl::expected<fetched, refusal>;
using fetch_handler = std::function<void(fetch_result)>;

class fetch_operation;

class import_service {
 public:
  // Loads the system's CA store (and ca_file); throws std::runtime_error
  // with a plain sentence if that fails.
  explicit import_service(import_settings s);
  ~import_service();
  import_service(const import_service&) = delete;
  import_service& operator=(const import_service&) = delete;

  const import_settings& settings() const { return settings_; }

  // Fetches `first`, following redirects. `done` is called exactly once: on
  // the import thread, or at once on the caller's thread when refused busy
  // or stopping.
  void fetch(fetch_target first, fetch_handler done);
  // Answers every fetch under way `stopping` and refuses new ones. Any
  // thread, more than once.
  void stop();
  // stop(), then ends the import thread once the `stopping` answers are
  // given. After this no handler runs: whoever owns what they use may go.
  void join();

 private:
  void run();

  import_settings settings_;
  std::atomic<int> active_{0};
  std::atomic<bool> stopping_{false};
  boost::asio::ssl::context tls_;
  boost::asio::io_context ioc_;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_;
  std::mutex ops_mutex_;
  std::vector<std::weak_ptr<fetch_operation>> ops_;
  std::thread thread_;
};

}  // namespace soda::server::import
