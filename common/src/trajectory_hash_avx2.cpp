// wide_hash::avx2 (trajectory_hash_wide.hpp): trajectory_hash_wide.cpp's
// AVX-512F build of xxHash's XXH3, compiled for AVX2 instead (for the CPUs
// without AVX-512F, such as the Zen 3 the benchmarks now run on). The
// standard headers are included before the target pragma, and avx2(),
// compiled without it, checks classic::wide::avx2_available() before any of
// it runs.
#include "trajectory_hash_wide.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "classic/wide.hpp"

// GCC only: clang spells the target pragma differently.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#pragma GCC push_options
#pragma GCC target("avx2")
#define XXH_INLINE_ALL
#define XXH_VECTOR 2  // XXH_AVX2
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

// Outside the AVX2 region: this runs on every CPU.
const ops* avx2() {
  static constexpr ops table{make, destroy, update, digest};
  return classic::wide::avx2_available() ? &table : nullptr;
}

#else

const ops* avx2() { return nullptr; }

#endif

}  // namespace soda::wide_hash
