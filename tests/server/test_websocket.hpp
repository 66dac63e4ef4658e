// A WebSocket viewer for the live tests: the real Beast client over loopback,
// read one message at a time with a deadline. It answers pings as any
// client library does, inside read().
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace soda::test {

struct ws_message {
  bool binary = false;
  std::string data;
  std::chrono::steady_clock::time_point at;
  nlohmann::json json() const { return nlohmann::json::parse(data); }
  std::string type() const { return binary ? std::string("binary") : json().value("type", ""); }
};

class ws_viewer {
 public:
  // Connects and upgrades; throws boost::system::system_error on failure.
  // `receive_buffer` > 0 shrinks the socket's receive buffer (a slow viewer).
  // `bearer_token` goes in an Authorization header, as the CLI sends it.
  ws_viewer(unsigned short port, const std::string& target, int receive_buffer = 0,
            const std::string& bearer_token = {});
  // The next message; nothing when the server closed (close_code() says how)
  // or `timeout` passed (timed_out()).
  std::optional<ws_message> read(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  bool timed_out() const { return timed_out_; }
  int close_code() const { return static_cast<int>(ws_.reason().code); }

 private:
  boost::asio::io_context ioc_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  std::string target_;
  bool timed_out_ = false;
};

}  // namespace soda::test
