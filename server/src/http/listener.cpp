#include "http/listener.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

namespace soda::server::http {

namespace beast = boost::beast;
namespace net = boost::asio;

namespace {

// The answer to a connection over its address's cap, written before reading
// anything: the client reads it as the answer to its first request. Then a
// half-close and a short drain, so the kernel does not turn it into a reset.
void refuse(net::ip::tcp::socket socket, int per_address) {
  struct refusal : std::enable_shared_from_this<refusal> {
    beast::tcp_stream stream;
    std::string text;
    std::array<char, 4096> sink{};
    explicit refusal(net::ip::tcp::socket s) : stream(std::move(s)) {}
    void drain() {
      stream.async_read_some(net::buffer(sink), [self = shared_from_this()](beast::error_code ec, std::size_t) {
        if (!ec) self->drain();
      });
    }
  };
  auto r = std::make_shared<refusal>(std::move(socket));
  const std::string body =
      R"({"error":{"code":"too_many_connections","message":"this address has )" +
      std::to_string(per_address) + R"( connections open, the most it may; close some and try again"}})";
  r->text = "HTTP/1.1 429 Too Many Requests\r\nServer: sodasumo\r\nContent-Type: application/json\r\n"
            "Retry-After: 5\r\nConnection: close\r\nContent-Length: " +
            std::to_string(body.size()) + "\r\n\r\n" + body;
  r->stream.expires_after(std::chrono::seconds(2));
  net::async_write(r->stream, net::buffer(r->text), [r](beast::error_code ec, std::size_t) {
    if (ec) return;
    beast::error_code ignored;
    r->stream.socket().shutdown(net::ip::tcp::socket::shutdown_send, ignored);
    r->drain();
  });
}

}  // namespace

listener::listener(net::io_context& ioc, net::ip::tcp::endpoint endpoint, const api& routes,
                   metrics& stats, session_limits limits, edge_limits& edge)
    : ioc_(ioc),
      acceptor_(net::make_strand(ioc)),
      pause_timer_(acceptor_.get_executor()),
      api_(routes),
      stats_(stats),
      limits_(limits),
      edge_(edge) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
}

void listener::run() { do_accept(); }

void listener::stop() {
  net::dispatch(acceptor_.get_executor(), [self = shared_from_this()] {
    beast::error_code ec;
    self->acceptor_.close(ec);
    self->pause_timer_.cancel();
  });
}

void listener::warn_throttled(const std::string& message) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_warning_ < std::chrono::seconds(1)) {
    ++unlogged_;
    return;
  }
  last_warning_ = now;
  if (unlogged_ > 0) {
    spdlog::warn("accept: {} (and {} more like it in the last second)", message, unlogged_);
  } else {
    spdlog::warn("accept: {}", message);
  }
  unlogged_ = 0;
}

void listener::do_accept() {
  if (!acceptor_.is_open()) return;
  if (edge_.connections().full()) {
    warn_throttled(std::to_string(edge_.connections().max_total()) +
                   " connections open, the most the server takes; pausing");
    return pause_then_accept();
  }
  acceptor_.async_accept(net::make_strand(ioc_),
                         beast::bind_front_handler(&listener::on_accept, shared_from_this()));
}

void listener::pause_then_accept() {
  pause_timer_.expires_after(pause);
  pause_timer_.async_wait([self = shared_from_this()](const beast::error_code& ec) {
    if (!ec) self->do_accept();
  });
}

void listener::on_accept(beast::error_code ec, net::ip::tcp::socket socket) {
  if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;
  if (ec) {
    // Out of descriptors (EMFILE, ENFILE), or of memory: retrying at once
    // would spin and flood the log, so wait for connections to close.
    warn_throttled(ec.message() + "; pausing");
    return pause_then_accept();
  }
  beast::error_code peer_ec;
  const auto peer = socket.remote_endpoint(peer_ec).address();
  if (peer_ec) return do_accept();  // gone already
  connection_limiter::ticket ticket;
  if (edge_.is_trusted_proxy(peer)) {
    // Many clients behind one address: only the total applies.
    auto admitted = edge_.connections().admit(client_address::of(peer), false);
    if (auto* t = std::get_if<connection_limiter::ticket>(&admitted)) ticket = std::move(*t);
  } else {
    auto admitted = edge_.connections().admit(client_address::of(peer));
    if (auto* t = std::get_if<connection_limiter::ticket>(&admitted)) {
      ticket = std::move(*t);
    } else if (std::get<connection_limiter::refusal>(admitted) ==
               connection_limiter::refusal::address_full) {
      stats_.record_refused_connection();
      refuse(std::move(socket), edge_.connections().max_per_address());
      return do_accept();
    }
  }
  if (!ticket) {
    // The total was reached between the check and this accept: close it.
    beast::error_code ignored;
    socket.close(ignored);
    return do_accept();
  }
  std::make_shared<http_session>(std::move(socket), api_, stats_, limits_, edge_, std::move(ticket))
      ->run();
  do_accept();
}

}  // namespace soda::server::http
