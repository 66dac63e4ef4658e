// Streaming hash of a bout's trajectory: per frame, the left model's x then y
// positions, then the right model's, as IEEE-754 doubles in little-endian byte
// order, through XXH3-64 (seed 0). Pinned by tests: any change to the physics
// that moves a single bit of a single position changes it.
// On CPUs with AVX-512F or AVX2 the same XXH3 runs with its AVX-512 or AVX2
// accumulator (trajectory_hash_wide.hpp): the same digest, sooner.
// A streaming XXH3 digest depends only on the bytes, not on how they were
// cut into updates, so values are gathered into a buffer of 32 KiB and
// hashed a buffer at a time: one call where there were four a frame, and
// XXH3's long-input loop instead of its per-call bookkeeping.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include <xxhash.h>

#include "trajectory_hash_wide.hpp"

namespace soda {

class trajectory_hasher {
 public:
  trajectory_hasher() {
    wide_ = wide_hash::avx512();
    if (!wide_) wide_ = wide_hash::avx2();
    if (wide_) {
      wide_state_ = wide_->create();
      return;
    }
    state_ = XXH3_createState();
    XXH3_64bits_reset(state_);
  }
  ~trajectory_hasher() {
    if (wide_)
      wide_->destroy(wide_state_);
    else
      XXH3_freeState(state_);
  }
  trajectory_hasher(const trajectory_hasher&) = delete;
  trajectory_hasher& operator=(const trajectory_hasher&) = delete;

  void add(std::span<const double> values) {
    while (!values.empty()) {
      const std::size_t n = std::min(values.size(), buffer_.size() - used_);
      std::copy_n(values.data(), n, buffer_.data() + used_);
      used_ += n;
      values = values.subspan(n);
      if (used_ == buffer_.size()) flush();
    }
  }
  std::uint64_t digest() {
    flush();
    return wide_ ? wide_->digest(wide_state_) : XXH3_64bits_digest(state_);
  }

 private:
  void flush() {
    if (wide_)
      wide_->update(wide_state_, buffer_.data(), used_ * sizeof(double));
    else
      XXH3_64bits_update(state_, buffer_.data(), used_ * sizeof(double));
    used_ = 0;
  }

  std::array<double, 4096> buffer_;
  std::size_t used_ = 0;
  const wide_hash::ops* wide_ = nullptr;
  void* wide_state_ = nullptr;
  XXH3_state_t* state_ = nullptr;
};

}  // namespace soda
