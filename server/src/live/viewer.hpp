// What a broadcast sends its viewers, and the interface a viewer offers.
// Messages are immutable and shared: a frame is serialised once, whatever the
// number of viewers. Each viewer runs on a strand (executor()); viewers share
// a few strands, so a broadcast hands a frame to each strand once and the
// strand gives it to all its viewers (viewer_group). Every call only queues;
// the order of calls is the order of the stream.
#pragma once

#include <memory>
#include <string>

#include <boost/asio/any_io_executor.hpp>

#include "live/frame_tape.hpp"

namespace soda::server::live {

enum class message_role {
  control,   // JSON text: bout, waiting, result, ... (never dropped)
  header,    // binary, the replay header
  keyframe,  // binary frame records
  delta,
  trailer,   // binary, the result record
};

struct outgoing {
  shared_bytes bytes;
  message_role role = message_role::control;
  int frame = 0;  // of a frame record
  // With the trailer: a keyframe of the last frame, for a viewer who skipped
  // the frames before it.
  shared_bytes final_keyframe;

  bool binary() const { return role != message_role::control; }
  bool droppable() const { return role == message_role::keyframe || role == message_role::delta; }
};

class viewer {
 public:
  virtual ~viewer() = default;
  virtual boost::asio::any_io_executor executor() const = 0;
  // On executor() only.
  virtual void deliver_on_strand(outgoing m) = 0;
  // From any thread: posts deliver_on_strand() onto executor().
  virtual void deliver(outgoing m) = 0;
  // The bout's last message has been delivered. A bout viewer then closes; a
  // TV viewer stays for the next bout.
  virtual void bout_over() = 0;
  // The server is stopping or cannot go on: close with this WebSocket code
  // once what is queued has gone.
  virtual void close(int code, std::string reason) = 0;
};

inline outgoing control_message(std::string json) {
  return {std::make_shared<const std::string>(std::move(json)), message_role::control, 0, nullptr};
}

}  // namespace soda::server::live
