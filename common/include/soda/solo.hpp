// A model alone on the classic ground, for fitness by walking distance.
#pragma once

#include "soda/model.hpp"

namespace soda {

// How far (pixels, + is right) the model's centroid moves from the end of
// frame 1 to the end of frame seconds * 50 + 1, placed as a left model of
// classic rules in an 850-pixel arena with nobody else (the run that
// natural_direction makes for 3000 frames).
double solo_distance(const model& m, int seconds);

}  // namespace soda
