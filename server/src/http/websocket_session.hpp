// One WebSocket viewer (docs/live.md), like Beast's chat-multi: messages
// arrive already serialised and shared; the session queues pointers to them
// and writes one at a time. Its strand is one of the live service's few viewer
// strands, shared with other viewers, so that a broadcast hands each frame to
// a strand once rather than to each viewer (live/viewer_group.hpp). The
// WebSocket runs over a plain socket: it has its own timeouts.
//
// The queue is bounded (queue_limits). When a frame would pass the bound, the
// queued frames are dropped and the viewer resumes at the next keyframe, after
// a `skipped` message; control messages are never dropped. A viewer that
// answers no ping for idle_timeout is closed by Beast's own timeout, which
// frees a stalled connection without waiting on its writes.
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <string>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "http/handler_memory.hpp"
#include "http/response.hpp"
#include "live/live_service.hpp"
#include "metrics.hpp"

namespace soda::server::http {

struct watch_target {
  bool tv = false;
  storage::row_id bout = 0;
  double speed = 1;
  bool may_turn_live = false;  // the requester or the admin (docs/live.md)
  bool answer_protocol = false;  // the client offered the `sodasumo` subprotocol
  live::live_service::viewer_ticket ticket;  // held for the session's life
  std::shared_ptr<const void> connection;    // the connection limiter's ticket
};

struct queue_limits {
  std::size_t messages = 128;
  std::size_t bytes = 512 * 1024;
  std::chrono::seconds idle_timeout{10};
  std::size_t max_incoming = 4096;
  // The kernel's share: without a cap, Linux grows a socket's send buffer to
  // 4 MiB, which is 4 GiB for 1,000 stalled viewers. 64 KiB still holds well
  // over a second of frames for a viewer 100 ms away.
  int socket_send_buffer = 64 * 1024;
};

class websocket_session : public live::viewer,
                          public std::enable_shared_from_this<websocket_session> {
 public:
  // The viewer has been admitted (target.ticket); it leaves when the session ends.
  // The socket moves onto `strand`.
  using strand_type = live::live_service::strand_type;
  // A concrete executor type: the write path is the hot one, and a
  // type-erased executor costs a copy and an indirection per operation.
  using socket_type = boost::asio::basic_stream_socket<boost::asio::ip::tcp, strand_type>;

  websocket_session(boost::asio::ip::tcp::socket&& socket, strand_type strand,
                    live::live_service& live, metrics& stats, watch_target target,
                    queue_limits limits = {});

  void run(request req);

  boost::asio::any_io_executor executor() const override { return strand_; }
  void deliver_on_strand(live::outgoing m) override;
  void deliver(live::outgoing m) override;
  void bout_over() override;
  void close(int code, std::string reason) override;

 private:
  void do_accept(request req);
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void push(live::outgoing m);
  void drop_queued_frames(int incoming_frame);
  void clear_queue();
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void maybe_close();

  const strand_type strand_;
  boost::beast::websocket::stream<socket_type> ws_;
  boost::beast::flat_buffer in_;
  live::live_service& live_;
  metrics& stats_;
  watch_target target_;
  queue_limits limits_;
  handler_memory write_memory_;
  std::deque<live::outgoing> queue_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
  bool skipping_ = false;
  int skip_from_ = 0;
  bool close_when_drained_ = false;
  boost::beast::websocket::close_reason close_reason_;
  bool closed_ = false;
};

}  // namespace soda::server::http
