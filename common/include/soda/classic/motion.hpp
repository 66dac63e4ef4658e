// Moving one model's masses by a frame (classic rules), in mass order:
//   v += acc; v -= v*f (friction); vy -= g (gravity, not damped);
//   per-axis speed limit; p += v; ground; setters; bounding box.
// The box is reset first and grown with each moved mass.
#pragma once

#include "soda/classic/body.hpp"

namespace soda::classic {

void move_masses(body& b);

}  // namespace soda::classic
