#include "http/http_session.hpp"

#include <atomic>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/websocket.hpp>
#include <spdlog/spdlog.h>

#include "http/in_flight.hpp"
#include "http/websocket_session.hpp"

namespace soda::server::http {

namespace beast = boost::beast;
namespace net = boost::asio;

namespace {
std::atomic<int> in_flight{0};
}  // namespace

int requests_in_flight() { return in_flight.load(); }

http_session::http_session(net::ip::tcp::socket&& socket, const api& routes, metrics& stats,
                           session_limits limits, edge_limits& edge,
                           std::shared_ptr<const void> connection)
    : stream_(std::move(socket)),
      api_(routes),
      stats_(stats),
      edge_(edge),
      connection_(std::move(connection)),
      limits_(limits) {
  beast::error_code ec;
  peer_ = stream_.socket().remote_endpoint(ec).address();
}

void http_session::run() {
  net::dispatch(stream_.get_executor(),
                beast::bind_front_handler(&http_session::do_read, shared_from_this()));
}

void http_session::do_read() {
  parser_.emplace();
  parser_->body_limit(limits_.max_body_bytes);
  parser_->header_limit(static_cast<std::uint32_t>(limits_.max_header_bytes));
  stream_.expires_after(limits_.timeout);
  beast_http::async_read(stream_, buffer_, *parser_,
                         beast::bind_front_handler(&http_session::on_read, shared_from_this()));
}

void http_session::on_read(beast::error_code ec, std::size_t) {
  if (ec == beast_http::error::end_of_stream || ec == net::error::connection_reset ||
      ec == net::error::operation_aborted) {
    return do_close();
  }
  started_ = std::chrono::steady_clock::now();
  route_ = stats_.route_count();
  const unsigned version = parser_->get().version() ? parser_->get().version() : 11;
  if (ec == beast_http::error::body_limit) {
    return send(error_reply(version, beast_http::status::payload_too_large, "payload_too_large",
                            "the body is larger than the limit of " +
                                std::to_string(limits_.max_body_bytes) + " bytes"));
  }
  if (ec == beast_http::error::header_limit) {
    return send(error_reply(version, beast_http::status::request_header_fields_too_large,
                            "headers_too_large",
                            "the request's headers are larger than the limit of " +
                                std::to_string(limits_.max_header_bytes) + " bytes"));
  }
  if (ec == beast::error::timeout) return;  // tcp_stream has closed the socket: a slow client
  if (ec) {
    if (!parser_->got_some()) return do_close();
    return send(error_reply(version, beast_http::status::bad_request, "bad_request",
                            "the request is not valid HTTP/1.1: " + ec.message()));
  }
  req_ = parser_->release();
  const auto match = api_.routes().find(req_.method(), req_.target());
  route_ = match.found ? match.index : stats_.route_count();
  if (match.found) {
    if (auto refused = edge_.check(req_, api::cost_of(match.index), edge_.client_of(peer_, req_))) {
      return send(std::move(*refused));
    }
  }
  if (beast::websocket::is_upgrade(req_)) {
    auto target = api_.websocket_target(req_, match);
    if (auto* refused = std::get_if<reply>(&target)) return send(std::move(*refused));
    std::get<watch_target>(target).connection = std::move(connection_);
    stats_.record_request(route_, 101, std::chrono::steady_clock::now() - started_);
    std::make_shared<websocket_session>(stream_.release_socket(), api_.live().viewer_strand(),
                                        api_.live(), stats_,
                                        std::move(std::get<watch_target>(target)))
        ->run(std::move(req_));
    return;
  }
  auto self = shared_from_this();
  in_flight.fetch_add(1);
  api_.handle(req_, match, [self](reply r) {
    net::post(self->stream_.get_executor(), [self, r = std::move(r)]() mutable {
      self->send(std::move(r));
      in_flight.fetch_sub(1);  // written or not, it is the socket's now
    });
  });
}

void http_session::send(reply r) {
  const bool keep_alive = r.message.keep_alive();
  stats_.record_request(route_, r.status, std::chrono::steady_clock::now() - started_);
  stream_.expires_after(limits_.timeout);
  beast::async_write(stream_, std::move(r.message),
                     beast::bind_front_handler(&http_session::on_write, shared_from_this(),
                                               keep_alive));
}

void http_session::on_write(bool keep_alive, beast::error_code ec, std::size_t) {
  if (ec) return do_close();
  if (!keep_alive) return do_close();
  do_read();
}

// A lingering close, as nginx does it: after our half-close, read and drop
// what the client is still sending (the rest of a refused 1 MiB body, say)
// for a short while. Closing at once with unread bytes makes the kernel send
// an RST, and the client then sees a broken pipe instead of our 413.
void http_session::do_close() {
  beast::error_code ec;
  stream_.socket().shutdown(net::ip::tcp::socket::shutdown_send, ec);
  if (ec) return;
  stream_.expires_after(linger_timeout);
  do_linger();
}

void http_session::do_linger() {
  stream_.async_read_some(
      net::buffer(linger_buffer_),
      [self = shared_from_this()](beast::error_code ec, std::size_t bytes) {
        self->lingered_ += bytes;
        if (ec || self->lingered_ > linger_max_bytes) {
          beast::error_code ignored;
          self->stream_.socket().close(ignored);
          return;
        }
        self->do_linger();
      });
}

}  // namespace soda::server::http
