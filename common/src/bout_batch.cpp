// Work sharing by an atomic cursor over the jobs: each worker takes the next
// unclaimed index and writes its result into that slot, so the output order is
// the input order and nothing is locked per bout.
#include "soda/bout_batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace soda {

std::vector<bout_result> run_bouts(std::span<const bout_job> jobs, int threads) {
  std::vector<bout_result> results(jobs.size());
  if (jobs.empty()) return results;
  std::size_t n = threads > 0 ? static_cast<std::size_t>(threads)
                              : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  n = std::min(n, jobs.size());
  std::atomic<std::size_t> cursor{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t i; (i = cursor.fetch_add(1, std::memory_order_relaxed)) < jobs.size();) {
      try {
        results[i] = run_bout(*jobs[i].left, *jobs[i].right, jobs[i].settings);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  if (n == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(n - 1);
    for (std::size_t t = 1; t < n; ++t) pool.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace soda
