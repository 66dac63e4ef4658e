// wide_hash (trajectory_hash_wide.hpp): xxHash's own XXH3 code, inlined into
// this file (XXH_INLINE_ALL, so every xxHash function here has internal
// linkage) and compiled for AVX-512F. The standard headers are included
// before the target pragma, so nothing shared with other files is compiled
// for AVX-512F, and create(), compiled without it, checks
// classic::wide::available() before any of it runs.
#include "trajectory_hash_wide.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "classic/wide.hpp"

// GCC only: clang spells the target pragma differently.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
// GCC 12 warns, wrongly, that AVX-512 intrinsics xxHash calls read an
// uninitialised pass-through vector (the same false positive that
// classic/link_forces_wide.cpp avoids with masked forms); this is not our code.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC push_options
#pragma GCC target("avx512f")
#define XXH_INLINE_ALL
#define XXH_VECTOR 3  // XXH_AVX512
#define SODA_WIDE_HASH 1
#endif
#include <xxhash.h>

namespace soda::wide_hash {

struct state {
  XXH3_state_t* xxh;
};

#ifdef SODA_WIDE_HASH

namespace {

state* make() {
  state* s = new state{XXH3_createState()};
  XXH3_64bits_reset(s->xxh);
  return s;
}

}  // namespace

void destroy(state* s) {
  XXH3_freeState(s->xxh);
  delete s;
}

void update(state* s, const void* data, std::size_t bytes) { XXH3_64bits_update(s->xxh, data, bytes); }

std::uint64_t digest(const state* s) { return XXH3_64bits_digest(s->xxh); }

#pragma GCC pop_options

// Outside the AVX-512F region: this runs on every CPU.
state* create() { return classic::wide::available() ? make() : nullptr; }

#else

state* create() { return nullptr; }
void destroy(state*) {}
void update(state*, const void*, std::size_t) {}
std::uint64_t digest(const state*) { return 0; }

#endif

}  // namespace soda::wide_hash
