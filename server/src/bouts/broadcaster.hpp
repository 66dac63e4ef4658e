// Where a worker hands a bout that is to be broadcast (spec.live). The worker
// plays it as usual, recording its frames on a tape, but does not store the
// result: the broadcaster calls `finish` (from any thread) when the broadcast
// has shown the last frame, and `finish` stores it. Until then the bout is
// `running`, so nothing anywhere reveals its result early.
#pragma once

#include <functional>

#include "live/frame_tape.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

class broadcaster {
 public:
  virtual ~broadcaster() = default;
  // Whether another broadcast may start; when not, workers leave live bouts queued.
  virtual bool has_room() const = 0;
  virtual void start(const storage::bout_record& b, live::frame_tape tape,
                     std::function<void()> finish) = 0;
};

}  // namespace soda::server::bouts
