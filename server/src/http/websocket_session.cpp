#include "http/websocket_session.hpp"

#include <boost/asio/bind_allocator.hpp>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "json_text.hpp"

namespace soda::server::http {

namespace beast = boost::beast;
namespace net = boost::asio;
namespace websocket = beast::websocket;

namespace {

// Nothing is pending on the socket at the upgrade, so its descriptor can
// change hands. On failure the result is closed, and the accept fails.
websocket_session::socket_type onto(net::ip::tcp::socket&& socket,
                                    const websocket_session::strand_type& strand) {
  websocket_session::socket_type moved(strand);
  beast::error_code ec;
  const auto protocol = socket.local_endpoint(ec).protocol();
  if (ec) return moved;
  const auto fd = socket.release(ec);
  if (!ec) moved.assign(protocol, fd, ec);
  return moved;
}

}  // namespace

websocket_session::websocket_session(net::ip::tcp::socket&& socket, strand_type strand,
                                     live::live_service& live, metrics& stats, watch_target target,
                                     queue_limits limits)
    : strand_(std::move(strand)),
      ws_(onto(std::move(socket), strand_)),
      live_(live),
      stats_(stats),
      target_(std::move(target)),
      limits_(limits) {}

void websocket_session::run(request req) {
  net::dispatch(ws_.get_executor(), [self = shared_from_this(), req = std::move(req)]() mutable {
    self->do_accept(std::move(req));
  });
}

void websocket_session::do_accept(request req) {
  beast::error_code ignored;
  ws_.next_layer().set_option(net::socket_base::send_buffer_size(limits_.socket_send_buffer),
                              ignored);
  websocket::stream_base::timeout t;
  t.handshake_timeout = std::chrono::seconds(30);
  t.idle_timeout = limits_.idle_timeout;
  t.keep_alive_pings = true;
  ws_.set_option(t);
  ws_.set_option(websocket::stream_base::decorator(
      [protocol = target_.answer_protocol](websocket::response_type& res) {
        res.set(beast_http::field::server, "sodasumo");
        // Never the token-bearing protocol a browser may also offer.
        if (protocol) res.set(beast_http::field::sec_websocket_protocol, "sodasumo");
      }));
  ws_.read_message_max(limits_.max_incoming);
  ws_.async_accept(req, beast::bind_front_handler(&websocket_session::on_accept, shared_from_this()));
}

void websocket_session::on_accept(beast::error_code ec) {
  if (ec) {
    closed_ = true;
    return;
  }
  auto self = shared_from_this();
  if (target_.tv) {
    live_.watch_tv(self);
  } else {
    live_.watch_bout(target_.bout, target_.speed, self, target_.may_turn_live);
  }
  do_read();
}

void websocket_session::do_read() {
  ws_.async_read(in_, beast::bind_front_handler(&websocket_session::on_read, shared_from_this()));
}

void websocket_session::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    // Closed by the peer, timed out (no pong), or too large a message: the
    // session is over; what is queued is dropped with it.
    closed_ = true;
    clear_queue();
    if (ec != websocket::error::closed && ec != net::error::operation_aborted) {
      spdlog::debug("viewer of {}: {}", target_.tv ? "tv" : std::to_string(target_.bout),
                    ec.message());
    }
    return;
  }
  in_.consume(in_.size());  // viewers have nothing to say; pings are answered by Beast
  do_read();
}

void websocket_session::deliver(live::outgoing m) {
  net::post(ws_.get_executor(), beast::bind_front_handler(&websocket_session::deliver_on_strand,
                                                          shared_from_this(), std::move(m)));
}

void websocket_session::bout_over() {
  if (target_.tv) return;  // the channel moves on to the next bout
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    self->close_when_drained_ = true;
    self->close_reason_ = websocket::close_code::normal;
    self->maybe_close();
  });
}

void websocket_session::close(int code, std::string reason) {
  net::post(ws_.get_executor(), [self = shared_from_this(), code, reason = std::move(reason)] {
    self->close_when_drained_ = true;
    self->close_reason_.code = static_cast<std::uint16_t>(code);
    self->close_reason_.reason = reason;
    self->maybe_close();
  });
}

void websocket_session::deliver_on_strand(live::outgoing m) {
  if (closed_ || close_when_drained_) return;
  if (m.droppable()) {
    if (skipping_) {
      if (m.role != live::message_role::keyframe) return;
      push(live::control_message(
          to_json_text({{"type", "skipped"}, {"from", skip_from_}, {"to", m.frame - 1}})));
      skipping_ = false;
    } else if (queue_.size() >= limits_.messages || queued_bytes_ >= limits_.bytes) {
      drop_queued_frames(m.frame);
      if (m.role != live::message_role::keyframe) return;
      push(live::control_message(
          to_json_text({{"type", "skipped"}, {"from", skip_from_}, {"to", m.frame - 1}})));
      skipping_ = false;
    }
  } else if (m.role == live::message_role::trailer && skipping_) {
    // Land on the last frame before the trailer, which only follows it.
    push(live::control_message(
        to_json_text({{"type", "skipped"}, {"from", skip_from_}, {"to", m.frame - 1}})));
    push({m.final_keyframe, live::message_role::keyframe, m.frame, nullptr});
    skipping_ = false;
  }
  push(std::move(m));
}

void websocket_session::drop_queued_frames(int incoming_frame) {
  // The message being written (the front, while writing_) has to finish.
  const auto keep_from = queue_.begin() + (writing_ && !queue_.empty() ? 1 : 0);
  int first = incoming_frame;
  for (auto it = keep_from; it != queue_.end();) {
    if (it->droppable()) {
      first = std::min(first, it->frame);
      queued_bytes_ -= it->bytes->size();
      it = queue_.erase(it);
    } else {
      ++it;
    }
  }
  skip_from_ = first;
  skipping_ = true;
  stats_.record_skip();
}

void websocket_session::clear_queue() {
  // A write in flight still reads its buffer: keep that one.
  const std::size_t keep = writing_ && !queue_.empty() ? 1 : 0;
  while (queue_.size() > keep) queue_.pop_back();
  queued_bytes_ = keep ? queue_.front().bytes->size() : 0;
}

void websocket_session::push(live::outgoing m) {
  queued_bytes_ += m.bytes->size();
  queue_.push_back(std::move(m));
  if (!writing_) do_write();
}

void websocket_session::do_write() {
  writing_ = true;
  const auto& m = queue_.front();
  ws_.binary(m.binary());
  ws_.async_write(net::buffer(*m.bytes),
                  net::bind_allocator(
                      handler_allocator<char>(write_memory_),
                      beast::bind_front_handler(&websocket_session::on_write, shared_from_this())));
}

void websocket_session::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  if (ec) {
    closed_ = true;
    clear_queue();
    return;
  }
  if (!queue_.empty()) {
    queued_bytes_ -= queue_.front().bytes->size();
    queue_.pop_front();
  }
  if (!queue_.empty()) return do_write();
  maybe_close();
}

void websocket_session::maybe_close() {
  if (!close_when_drained_ || closed_ || writing_ || !queue_.empty()) return;
  closed_ = true;
  ws_.async_close(close_reason_, [self = shared_from_this()](beast::error_code) {});
}

}  // namespace soda::server::http
