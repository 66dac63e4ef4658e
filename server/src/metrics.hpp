// Counters for GET /metrics (Prometheus text format 0.0.4). Recording is
// lock-free (relaxed atomics indexed by route and status), so the hot path of
// a request never contends; render() reads a slightly torn but monotone view,
// which is what Prometheus expects of counters.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace soda::server {

// Where an exception was caught instead of stopping the process
// (http/handler_guard): a request's handler, a WebSocket upgrade check, a
// worker-pool job, or an IO-thread callback outside any request.
enum class failure_source { http, websocket, worker, io, event };

class metrics {
 public:
  // `routes` names the route templates; index route_count() is "unmatched".
  explicit metrics(std::vector<std::string> routes);

  std::size_t route_count() const { return routes_.size(); }
  void record_request(std::size_t route, unsigned status, std::chrono::duration<double> latency);
  void record_bout(std::string_view kind, bool done, std::chrono::duration<double> wall,
                   int simulated_seconds);
  void add_viewers(int delta) { viewers_.fetch_add(delta, std::memory_order_relaxed); }
  void add_live_bouts(int delta) { live_bouts_.fetch_add(delta, std::memory_order_relaxed); }
  // A slow viewer's queued frames were dropped (it resumes at a keyframe).
  void record_skip() { skips_.fetch_add(1, std::memory_order_relaxed); }
  // An exception caught and answered (or logged) instead of ending the
  // process; `busy` when it was SQLite's lock timeout.
  void record_handler_error(failure_source source, bool busy) {
    handler_errors_[static_cast<std::size_t>(source)][busy ? 1 : 0].fetch_add(
        1, std::memory_order_relaxed);
  }
  // A connection over its address's cap was answered 429 and closed.
  void record_refused_connection() { refused_connections_.fetch_add(1, std::memory_order_relaxed); }

  struct gauges {
    int queue_depth = 0;
    int running = 0;
  };
  std::string render(const gauges& g) const;

 private:
  static constexpr std::array<unsigned, 22> statuses = {101, 200, 201, 202, 204, 206, 304, 400,
                                                        401, 403, 404, 405, 409, 410, 413, 415,
                                                        422, 426, 429, 431, 500, 503};
  static constexpr std::array<double, 12> bounds = {0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005,
                                                    0.01,   0.025,   0.05,   0.1,   0.5,    2.5};
  struct route_counters {
    std::array<std::atomic<std::uint64_t>, statuses.size() + 1> by_status{};  // last: other
    std::array<std::atomic<std::uint64_t>, bounds.size() + 1> buckets{};      // last: +Inf
    std::atomic<std::uint64_t> micros{0};
  };
  static constexpr std::array<std::string_view, 4> kinds = {"challenge", "placement", "ladder",
                                                            "league"};

  std::vector<std::string> routes_;
  std::unique_ptr<route_counters[]> counters_;  // routes_.size() + 1
  std::array<std::array<std::atomic<std::uint64_t>, 2>, kinds.size()> bouts_{};  // [kind][done?]
  std::array<std::atomic<std::uint64_t>, kinds.size()> bout_micros_{};
  std::array<std::atomic<std::uint64_t>, kinds.size()> simulated_seconds_{};
  std::atomic<int> viewers_{0};
  std::atomic<int> live_bouts_{0};
  std::atomic<std::uint64_t> skips_{0};
  static constexpr std::array<std::string_view, 5> failure_sources = {"http", "websocket", "worker",
                                                                      "io", "event"};
  std::array<std::array<std::atomic<std::uint64_t>, 2>, failure_sources.size()> handler_errors_{};
  std::atomic<std::uint64_t> refused_connections_{0};
};

}  // namespace soda::server
