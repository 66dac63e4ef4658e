// A still picture of a replay as a standalone SVG document: both models at the
// first contact frame (faded; the start positions when they never touched) and
// at the final frame, the ground, the first contact line, the names and the
// result. Physics y points up; SVG y points down, so y is negated on output.
#pragma once

#include <string>

#include "soda/replay.hpp"

namespace soda::cli {

std::string render_replay_svg(const replay& r);

}  // namespace soda::cli
