// XXH3-64 compiled with its AVX-512 accumulator (trajectory_hash_wide.cpp),
// for trajectory_hasher on CPUs with AVX-512F (classic/wide.hpp). XXH3 gives
// the same hash whatever vector code computes it, so the choice never shows
// in a digest.
#pragma once

#include <cstddef>
#include <cstdint>

namespace soda::wide_hash {

struct state;

// A reset state, or nullptr where this code cannot run (no AVX-512F, or a
// compiler it is not built for): then use the xxHash library.
state* create();
void destroy(state* s);
void update(state* s, const void* data, std::size_t bytes);
std::uint64_t digest(const state* s);

}  // namespace soda::wide_hash
