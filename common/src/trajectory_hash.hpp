// Streaming hash of a bout's trajectory: per frame, the left model's x then y
// positions, then the right model's, as IEEE-754 doubles in little-endian byte
// order, through XXH3-64 (seed 0). Pinned by tests: any change to the physics
// that moves a single bit of a single position changes it.
#pragma once

#include <cstdint>
#include <span>

#include <xxhash.h>

namespace soda {

class trajectory_hasher {
 public:
  trajectory_hasher() : state_(XXH3_createState()) { XXH3_64bits_reset(state_); }
  ~trajectory_hasher() { XXH3_freeState(state_); }
  trajectory_hasher(const trajectory_hasher&) = delete;
  trajectory_hasher& operator=(const trajectory_hasher&) = delete;

  void add(std::span<const double> values) {
    XXH3_64bits_update(state_, values.data(), values.size_bytes());
  }
  std::uint64_t digest() const { return XXH3_64bits_digest(state_); }

 private:
  XXH3_state_t* state_;
};

}  // namespace soda
