#include "metrics.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace soda::server {

metrics::metrics(std::vector<std::string> routes)
    : routes_(std::move(routes)), counters_(new route_counters[routes_.size() + 1]) {}

void metrics::record_request(std::size_t route, unsigned status,
                             std::chrono::duration<double> latency) {
  auto& c = counters_[std::min(route, routes_.size())];
  const auto s = std::find(statuses.begin(), statuses.end(), status) - statuses.begin();
  c.by_status[static_cast<std::size_t>(s)].fetch_add(1, std::memory_order_relaxed);
  const double seconds = latency.count();
  const auto b = std::lower_bound(bounds.begin(), bounds.end(), seconds) - bounds.begin();
  c.buckets[static_cast<std::size_t>(b)].fetch_add(1, std::memory_order_relaxed);
  c.micros.fetch_add(static_cast<std::uint64_t>(seconds * 1e6), std::memory_order_relaxed);
}

void metrics::record_bout(std::string_view kind, bool done, std::chrono::duration<double> wall,
                          int simulated_seconds) {
  const auto k = static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
  if (k >= kinds.size()) return;
  bouts_[k][done ? 1 : 0].fetch_add(1, std::memory_order_relaxed);
  bout_micros_[k].fetch_add(static_cast<std::uint64_t>(wall.count() * 1e6),
                            std::memory_order_relaxed);
  if (done) {
    simulated_seconds_[k].fetch_add(static_cast<std::uint64_t>(simulated_seconds),
                                    std::memory_order_relaxed);
  }
}

std::string metrics::render(const gauges& g) const {
  std::string out;
  auto line = [&out](const std::string& s) {
    out += s;
    out += '\n';
  };
  auto route_name = [this](std::size_t i) {
    return i < routes_.size() ? routes_[i] : std::string("unmatched");
  };
  line("# HELP sodasumo_http_requests_total HTTP requests answered, by route and status.");
  line("# TYPE sodasumo_http_requests_total counter");
  for (std::size_t r = 0; r <= routes_.size(); ++r) {
    for (std::size_t s = 0; s <= statuses.size(); ++s) {
      const auto n = counters_[r].by_status[s].load(std::memory_order_relaxed);
      if (n == 0) continue;
      const std::string status = s < statuses.size() ? std::to_string(statuses[s]) : "other";
      line(fmt::format("sodasumo_http_requests_total{{route=\"{}\",status=\"{}\"}} {}",
                       route_name(r), status, n));
    }
  }
  line("# HELP sodasumo_http_request_duration_seconds Time from a request read to its response written.");
  line("# TYPE sodasumo_http_request_duration_seconds histogram");
  for (std::size_t r = 0; r <= routes_.size(); ++r) {
    const auto& c = counters_[r];
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b <= bounds.size(); ++b) cumulative += c.buckets[b].load(std::memory_order_relaxed);
    if (cumulative == 0) continue;
    std::uint64_t running = 0;
    for (std::size_t b = 0; b <= bounds.size(); ++b) {
      running += c.buckets[b].load(std::memory_order_relaxed);
      const std::string le = b < bounds.size() ? fmt::format("{}", bounds[b]) : "+Inf";
      line(fmt::format("sodasumo_http_request_duration_seconds_bucket{{route=\"{}\",le=\"{}\"}} {}",
                       route_name(r), le, running));
    }
    line(fmt::format("sodasumo_http_request_duration_seconds_sum{{route=\"{}\"}} {}", route_name(r),
                     static_cast<double>(c.micros.load(std::memory_order_relaxed)) / 1e6));
    line(fmt::format("sodasumo_http_request_duration_seconds_count{{route=\"{}\"}} {}",
                     route_name(r), running));
  }
  line("# HELP sodasumo_queue_depth Bouts waiting for a worker.");
  line("# TYPE sodasumo_queue_depth gauge");
  line(fmt::format("sodasumo_queue_depth {}", g.queue_depth));
  line("# HELP sodasumo_bouts_running Bouts being played now.");
  line("# TYPE sodasumo_bouts_running gauge");
  line(fmt::format("sodasumo_bouts_running {}", g.running));
  line("# HELP sodasumo_bouts_total Bouts finished by this process, by kind and status.");
  line("# TYPE sodasumo_bouts_total counter");
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    line(fmt::format("sodasumo_bouts_total{{kind=\"{}\",status=\"done\"}} {}", kinds[k],
                     bouts_[k][1].load(std::memory_order_relaxed)));
    line(fmt::format("sodasumo_bouts_total{{kind=\"{}\",status=\"failed\"}} {}", kinds[k],
                     bouts_[k][0].load(std::memory_order_relaxed)));
  }
  line("# HELP sodasumo_bout_seconds_total Worker time spent playing bouts, by kind.");
  line("# TYPE sodasumo_bout_seconds_total counter");
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    line(fmt::format("sodasumo_bout_seconds_total{{kind=\"{}\"}} {}", kinds[k],
                     static_cast<double>(bout_micros_[k].load(std::memory_order_relaxed)) / 1e6));
  }
  line("# HELP sodasumo_bout_simulated_seconds_total Arena time simulated by finished bouts, by kind.");
  line("# TYPE sodasumo_bout_simulated_seconds_total counter");
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    line(fmt::format("sodasumo_bout_simulated_seconds_total{{kind=\"{}\"}} {}", kinds[k],
                     simulated_seconds_[k].load(std::memory_order_relaxed)));
  }
  line("# HELP sodasumo_websocket_viewers WebSocket viewers connected now.");
  line("# TYPE sodasumo_websocket_viewers gauge");
  line(fmt::format("sodasumo_websocket_viewers {}", viewers_.load(std::memory_order_relaxed)));
  line("# HELP sodasumo_live_bouts Bouts being broadcast now.");
  line("# TYPE sodasumo_live_bouts gauge");
  line(fmt::format("sodasumo_live_bouts {}", live_bouts_.load(std::memory_order_relaxed)));
  line("# HELP sodasumo_viewer_skips_total Times a slow viewer's queued frames were dropped.");
  line("# TYPE sodasumo_viewer_skips_total counter");
  line(fmt::format("sodasumo_viewer_skips_total {}", skips_.load(std::memory_order_relaxed)));
  line("# HELP sodasumo_handler_errors_total Exceptions caught and answered instead of stopping "
       "the server, by where and kind (busy: the database was locked).");
  line("# TYPE sodasumo_handler_errors_total counter");
  for (std::size_t s = 0; s < failure_sources.size(); ++s) {
    for (std::size_t busy = 0; busy < 2; ++busy) {
      line(fmt::format("sodasumo_handler_errors_total{{source=\"{}\",kind=\"{}\"}} {}",
                       failure_sources[s], busy ? "busy" : "internal",
                       handler_errors_[s][busy].load(std::memory_order_relaxed)));
    }
  }
  line("# HELP sodasumo_connections_refused_total Connections refused for their address's cap.");
  line("# TYPE sodasumo_connections_refused_total counter");
  line(fmt::format("sodasumo_connections_refused_total {}",
                   refused_connections_.load(std::memory_order_relaxed)));
  return out;
}

}  // namespace soda::server
