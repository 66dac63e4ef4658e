#include "test_websocket.hpp"

#include <boost/asio/ip/tcp.hpp>

#include "contract_recorder.hpp"

namespace soda::test {

namespace beast = boost::beast;
namespace net = boost::asio;

ws_viewer::ws_viewer(unsigned short port, const std::string& target, int receive_buffer,
                     const std::string& bearer_token)
    : ws_(ioc_), target_(target) {
  if (!bearer_token.empty()) {
    ws_.set_option(beast::websocket::stream_base::decorator(
        [bearer_token](beast::websocket::request_type& req) {
          req.set(beast::http::field::authorization, "Bearer " + bearer_token);
        }));
  }
  auto& socket = beast::get_lowest_layer(ws_).socket();
  socket.open(net::ip::tcp::v4());
  if (receive_buffer > 0) socket.set_option(net::socket_base::receive_buffer_size(receive_buffer));
  socket.connect({net::ip::make_address("127.0.0.1"), port});
  // The upgrade's answer (101, or the HTTP error that refused it) is an
  // exchange of the contract too.
  beast::websocket::response_type res;
  auto record = [&] {
    http_result seen;
    seen.status = res.result_int();
    seen.headers["content-type"] = std::string(res[beast::http::field::content_type]);
    seen.body = res.body();
    contract::record_http("GET", target, {}, {}, seen);
  };
  try {
    ws_.handshake(res, "127.0.0.1:" + std::to_string(port), target);
  } catch (const boost::system::system_error&) {
    if (res.result_int() != 0) record();
    throw;
  }
  record();
}

std::optional<ws_message> ws_viewer::read(std::chrono::milliseconds timeout) {
  timed_out_ = false;
  buffer_.clear();
  std::optional<ws_message> out;
  bool done = false;
  ws_.async_read(buffer_, [&](beast::error_code ec, std::size_t) {
    done = true;
    if (ec) return;
    out = ws_message{ws_.got_binary(), beast::buffers_to_string(buffer_.data()),
                     std::chrono::steady_clock::now()};
    if (!out->binary) contract::record_ws_text(target_, out->data);
  });
  ioc_.restart();
  ioc_.run_for(timeout);
  if (!done) {
    timed_out_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
    ioc_.restart();
    ioc_.run();
  }
  return out;
}

}  // namespace soda::test
