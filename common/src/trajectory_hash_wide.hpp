// XXH3-64 compiled with its AVX-512 accumulator (trajectory_hash_wide.cpp) or
// its AVX2 one (trajectory_hash_avx2.cpp), for trajectory_hasher on CPUs that
// have them (classic/wide.hpp). XXH3 gives the same hash whatever vector code
// computes it, so the choice never shows in a digest.
#pragma once

#include <cstddef>
#include <cstdint>

namespace soda::wide_hash {

// One XXH3 build: a state is created reset, fed, digested and destroyed
// through the same table.
struct ops {
  void* (*create)();
  void (*destroy)(void* state);
  void (*update)(void* state, const void* data, std::size_t bytes);
  std::uint64_t (*digest)(const void* state);
};

// The builds, or nullptr where they cannot run (the CPU lacks the
// instructions, or the compiler is not one they are built for): then use the
// xxHash library.
const ops* avx512();
const ops* avx2();

}  // namespace soda::wide_hash
