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

#ifdef SODA_WIDE_HASH

namespace {

void* make() {
  XXH3_state_t* s = XXH3_createState();
  XXH3_64bits_reset(s);
  return s;
}

void destroy(void* s) { XXH3_freeState(static_cast<XXH3_state_t*>(s)); }

void update(void* s, const void* data, std::size_t bytes) {
  XXH3_64bits_update(static_cast<XXH3_state_t*>(s), data, bytes);
}

std::uint64_t digest(const void* s) { return XXH3_64bits_digest(static_cast<const XXH3_state_t*>(s)); }

}  // namespace

#pragma GCC pop_options

// Outside the AVX-512F region: this runs on every CPU.
const ops* avx512() {
  static constexpr ops table{make, destroy, update, digest};
  return classic::wide::available() ? &table : nullptr;
}

#else

const ops* avx512() { return nullptr; }

#endif

}  // namespace soda::wide_hash
