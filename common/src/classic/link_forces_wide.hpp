// Eight links per step for link_forces (AVX-512F, chosen at run time): the
// same IEEE operations per lane as the two-lane SSE2 loop and add_one in
// link_forces.cpp, and the sums still taken link by link in index order, so
// the same bits. Worth a second path because the loop is bound by the divider
// (one sqrt and one division per link), whose throughput per lane is about
// four times the SSE2 one on the machine the benchmarks ran on.
// Four links per step with AVX2 for CPUs without AVX-512F, where link_forces
// stores each link's pull in its ends' slots and sums per mass afterwards,
// two masses per 256-bit add. Callers check
// wide::available() or wide::avx2_available() (wide.hpp) first.
#pragma once

#include <cstddef>
#include <cstdint>

#include "soda/classic/link_forces.hpp"

namespace soda::classic::wide {

// Adds the forces of links 0 .. 8*floor(n/8) - 1 (ends a[i], b[i], rest
// lengths rest[i], stiffness k) to f, with positions and sums as (x, y) pairs
// per mass in xy and f. Returns how many links it did.
std::size_t add_links(double k, std::size_t n, const std::uint32_t* a, const std::uint32_t* b,
                      const double* rest, const double* xy, double* f);

// The pulls (fx, fy) of links 0 .. n - 1, n a multiple of four, with the
// same numbers per link as add_links, four per step (AVX2); nothing is
// summed: (fx, fy) goes to slots + slot_a[i] and (-fx, -fy) to slots +
// slot_b[i] (link_forces_sum_order). xa and xb are twice the ends' mass
// indices.
void pulls_avx2(double k, std::size_t n, const std::uint32_t* xa, const std::uint32_t* xb, const double* rest,
                const double* xy, double* slots, const std::uint32_t* slot_a, const std::uint32_t* slot_b);

// pulls_avx2 with three shortcuts, for k >= 0: the force is k * e instead of
// |k * e| with the sign of e, and neither a link at rest nor one of zero
// length is masked out, only its division by zero (per_length = 0). Where
// this pull is not NaN, it is pulls_avx2's, or both are zeros (of either
// sign: a link at rest, or ends too close for dx * dx to be non-zero). A sum
// starts at +0.0 and is never -0.0 (round to nearest gives -0.0 only for
// -0.0 + -0.0), so adding a zero of either sign never changes it. And a pull
// that is NaN here makes its mass's sum NaN, so when no sum is NaN these
// pulls summed give pulls_avx2's sums bit for bit; when one is, the caller
// redoes the frame with pulls_avx2. Where pulls_avx2's pull is NaN this one
// is too (the same division and products of the same values).
void quick_pulls_avx2(double k, std::size_t n, const std::uint32_t* xa, const std::uint32_t* xb, const double* rest,
                      const double* xy, double* slots, const std::uint32_t* slot_a, const std::uint32_t* slot_b);

// out[i] = rest[i] * (1 + wave_amplitude * amplitude[i] * (sin_w cos_phase[i] +
// cos_w sin_phase[i])), muscle_length's operations in its order, four
// muscles per step; returns how many it did.
std::size_t muscle_rests_avx2(std::size_t n, double sin_w, double cos_w, double wave_amplitude,
                              const double* amplitude, const double* sin_phase, const double* cos_phase,
                              const double* rest, double* out);

// Every mass's sum of its slots (link_forces_sum_order), two masses per
// 256-bit add; false if a sum is NaN.
bool sum_pairs_avx2(const link_forces_sum_order& order, const double* slots, double* ax, double* ay);

// xy[2 i] = x[i], xy[2 i + 1] = y[i], four masses per step; returns how many.
std::size_t interleave_avx2(std::size_t n, const double* x, const double* y, double* xy);

}  // namespace soda::classic::wide
