// Accepts connections and starts a session for each on its own strand. The
// acceptor lives on its own strand too; stop() closes it from any thread.
//
// Every connection is admitted by the connection limiter first: one over the
// per-address cap gets a canned 429 and is closed; while the total cap is
// reached, or accept() fails for want of descriptors (EMFILE, ENFILE), the
// listener pauses for a moment on a timer instead of retrying at once, and
// logs such trouble at most once a second.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "http/edge_limits.hpp"
#include "http/http_session.hpp"

namespace soda::server::http {

class listener : public std::enable_shared_from_this<listener> {
 public:
  // Throws boost::system::system_error when the address cannot be bound.
  listener(boost::asio::io_context& ioc, boost::asio::ip::tcp::endpoint endpoint, const api& routes,
           metrics& stats, session_limits limits, edge_limits& edge);
  void run();
  void stop();
  boost::asio::ip::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

  static constexpr std::chrono::milliseconds pause{100};

 private:
  void do_accept();
  void on_accept(boost::beast::error_code ec, boost::asio::ip::tcp::socket socket);
  void pause_then_accept();
  // At most one line a second; counts what it did not log.
  void warn_throttled(const std::string& message);

  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer pause_timer_;
  const api& api_;
  metrics& stats_;
  session_limits limits_;
  edge_limits& edge_;
  std::chrono::steady_clock::time_point last_warning_{};
  long unlogged_ = 0;
};

}  // namespace soda::server::http
