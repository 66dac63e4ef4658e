// Many bouts at once on a small pool of threads, for genetic algorithms and
// the Python bindings.
//
// Invariants: each bout runs on one thread from start to end, so its result is
// the one run_bout gives on any thread; results come back in the order of the
// jobs whatever the thread count or scheduling, so callers that fold them in
// order are deterministic. The models must outlive the call.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "soda/bout.hpp"

namespace soda {

struct bout_job {
  const model* left = nullptr;
  const model* right = nullptr;
  bout_settings settings;
};

// threads <= 0: one per hardware thread. Never more threads than jobs.
std::vector<bout_result> run_bouts(std::span<const bout_job> jobs, int threads);

}  // namespace soda
