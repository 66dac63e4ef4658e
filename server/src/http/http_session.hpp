// One HTTP/1.1 connection, on its own strand. Reads a request (bounded
// header and body, a deadline per read), hands it to the api, and writes the
// reply when the responder is called, possibly from a worker thread: the
// reply is posted back onto the strand, so the session's state is only ever
// touched there. One request in flight per connection; keep-alive loops.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "http/api.hpp"

namespace soda::server::http {

struct session_limits {
  std::size_t max_body_bytes = 1 << 20;
  std::size_t max_header_bytes = 8 * 1024;
  std::chrono::seconds timeout{30};
};

class http_session : public std::enable_shared_from_this<http_session> {
 public:
  // `connection` is the connection limiter's ticket, held until the socket closes.
  http_session(boost::asio::ip::tcp::socket&& socket, const api& routes, metrics& stats,
               session_limits limits, edge_limits& edge, std::shared_ptr<const void> connection);
  void run();

 private:
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void send(reply r);
  void on_write(bool keep_alive, boost::beast::error_code ec, std::size_t bytes);
  void do_close();
  void do_linger();

  static constexpr std::chrono::seconds linger_timeout{2};
  static constexpr std::size_t linger_max_bytes = 4 << 20;

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::optional<beast_http::request_parser<beast_http::string_body>> parser_;
  request req_;
  const api& api_;
  metrics& stats_;
  edge_limits& edge_;
  std::shared_ptr<const void> connection_;
  boost::asio::ip::address peer_;
  session_limits limits_;
  std::size_t route_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::array<char, 16 * 1024> linger_buffer_;
  std::size_t lingered_ = 0;
};

}  // namespace soda::server::http
