// Where a worker hands a bout that is to be broadcast (spec.live). The worker
// asks for a recording, plays the bout into it (a frame_sink, on the worker),
// stores the broadcast's start (storage::bouts::start_broadcast, as the
// lease's holder) and then calls broadcast(); it does not store the result.
// `finish` is called (from any thread, once) when the broadcast's last frame
// is due, start + frames / 50 s, and stores it. Until then the bout is
// `running`, so nothing on any node reveals its result early.
//
// Only the engine's frame_sink crosses here: how frames are kept and shown
// is the broadcaster's business (live/), so bouts/ never includes live/.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "soda/frame_sink.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

class broadcaster {
 public:
  class recording : public soda::frame_sink {
   public:
    // Once the bout has been played into this recording; `start` is the
    // stored broadcast start (UTC text).
    virtual void broadcast(const std::string& start, std::function<void()> finish) = 0;
  };

  virtual ~broadcaster() = default;
  // Whether another broadcast may start; when not, workers leave live bouts queued.
  virtual bool has_room() const = 0;
  virtual std::unique_ptr<recording> record(const storage::bout_record& b) = 0;
};

}  // namespace soda::server::bouts
