// Eight masses per step for move_masses (AVX-512F, chosen at run time): lane
// by lane the operations of motion.cpp's scalar and SSE2 code (branches as
// masks); four per step with AVX2 for CPUs without AVX-512F and for what
// the eight-lane loop leaves. Callers check wide::available() or
// wide::avx2_available() (wide.hpp) first.
#pragma once

#include <cstddef>

#include "soda/classic/body.hpp"

namespace soda::classic::wide {

// Moves masses 0 .. 8*floor(n/8) - 1 of b and grows b.bounds with them, lane
// by lane: the box is right except that where +0.0 and -0.0 tie, either may
// win (move_masses settles that). Returns how many masses it moved.
std::size_t move_masses(body& b);

// The same four masses at a time (AVX2), from mass `from` (where
// move_masses stopped, or 0) while four are left, growing b.bounds as it
// does. Returns the index of the first mass it did not move.
std::size_t move_masses_avx2(body& b, std::size_t from);

}  // namespace soda::classic::wide
