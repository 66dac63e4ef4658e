// A bout as the messages of a live stream (docs/replay-format.md, section 8):
// the header, one record per frame 1..frames, the trailer, each already
// serialised once into a shared, immutable buffer that every viewer's write
// queue points at. Also a keyframe of the last frame, for a viewer who skipped
// ahead and must land on frame `frames` before the trailer.
//
// Built on a worker (tape_recorder, from a bout being played) or from a stored
// replay file; read-only afterwards, so any thread may read it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "soda/frame_sink.hpp"
#include "soda/replay.hpp"

namespace soda::server::live {

using shared_bytes = std::shared_ptr<const std::string>;

struct tape_record {
  shared_bytes bytes;
  bool keyframe = false;
};

class frame_tape {
 public:
  // From a replay file: the header and the records up to the trailer (the
  // index and footer are file-only). The file is checked first.
  static tl::expected<frame_tape, std::string> from_replay_file(std::span<const std::uint8_t> file);

  int frames() const { return static_cast<int>(records_.size()); }
  int keyframe_interval() const { return keyframe_interval_; }
  const shared_bytes& header() const { return header_; }
  // Frame f in 1..frames().
  const tape_record& record(int f) const { return records_[static_cast<std::size_t>(f - 1)]; }
  const shared_bytes& final_keyframe() const { return final_keyframe_; }
  const shared_bytes& trailer() const { return trailer_; }
  // The latest frame <= f (f >= 1) with a keyframe record; 0 if none.
  int keyframe_at_or_before(int f) const;
  std::size_t bytes() const { return bytes_; }

 private:
  friend class tape_recorder;
  shared_bytes header_, final_keyframe_, trailer_;
  std::vector<tape_record> records_;
  int keyframe_interval_ = default_keyframe_interval;
  std::size_t bytes_ = 0;
};

// Records a bout being played into a tape (a frame_sink, on the worker).
class tape_recorder : public frame_sink {
 public:
  void begin(const bout_setup& setup) override;
  void frame(const frame_view& v) override;
  void end(const bout_result& r) override;

  // The tape, once end() has run.
  frame_tape take() { return std::move(tape_); }

 private:
  std::optional<replay_encoder> encoder_;
  std::vector<std::uint8_t> scratch_;
  frame_tape tape_;
};

}  // namespace soda::server::live
