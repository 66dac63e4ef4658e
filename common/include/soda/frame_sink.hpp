// Observers of a bout, called on the bout's own thread once per frame, in frame
// order, with every mass position after the frame (collision reverts applied).
#pragma once

#include <span>

namespace soda {

struct bout_setup;
struct bout_result;

struct body_view {
  std::span<const double> x, y;  // indexed like model::masses
};

struct frame_view {
  int frame = 0;  // 1-based: the number of physics steps done
  body_view left, right;
};

class frame_sink {
 public:
  virtual ~frame_sink() = default;
  virtual void begin(const bout_setup&) {}
  virtual void frame(const frame_view& v) = 0;
  virtual void end(const bout_result&) {}
};

}  // namespace soda
