// Streaming hash of a bout's trajectory: per frame, the left model's x then y
// positions, then the right model's, as IEEE-754 doubles in little-endian byte
// order, through XXH3-64 (seed 0). Pinned by tests: any change to the physics
// that moves a single bit of a single position changes it.
// On CPUs with AVX-512F the same XXH3 runs with its AVX-512 accumulator
// (trajectory_hash_wide.hpp): the same digest, sooner.
#pragma once

#include <cstdint>
#include <span>

#include <xxhash.h>

#include "trajectory_hash_wide.hpp"

namespace soda {

class trajectory_hasher {
 public:
  trajectory_hasher() : wide_(wide_hash::create()) {
    if (wide_) return;
    state_ = XXH3_createState();
    XXH3_64bits_reset(state_);
  }
  ~trajectory_hasher() {
    if (wide_)
      wide_hash::destroy(wide_);
    else
      XXH3_freeState(state_);
  }
  trajectory_hasher(const trajectory_hasher&) = delete;
  trajectory_hasher& operator=(const trajectory_hasher&) = delete;

  void add(std::span<const double> values) {
    if (wide_)
      wide_hash::update(wide_, values.data(), values.size_bytes());
    else
      XXH3_64bits_update(state_, values.data(), values.size_bytes());
  }
  std::uint64_t digest() const { return wide_ ? wide_hash::digest(wide_) : XXH3_64bits_digest(state_); }

 private:
  wide_hash::state* wide_ = nullptr;
  XXH3_state_t* state_ = nullptr;
};

}  // namespace soda
