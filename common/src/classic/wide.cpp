// wide::available (wide.hpp), asked of the CPU once, and the process-wide cap
// of vector_kernels.hpp.
#include "wide.hpp"

#include <atomic>

#include "soda/vector_kernels.hpp"

namespace soda {

namespace {

bool cpu_has_avx512f() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx512f = __builtin_cpu_supports("avx512f");
  return avx512f;
#else
  return false;
#endif
}

bool cpu_has_avx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

// Relaxed: the choice never changes a result, so no ordering is needed.
std::atomic<bool> widest_allowed{true};

}  // namespace

namespace classic::wide {

bool available() { return widest_allowed.load(std::memory_order_relaxed) && cpu_has_avx512f(); }

bool avx2_available() { return widest_allowed.load(std::memory_order_relaxed) && cpu_has_avx2(); }

}  // namespace classic::wide

void use_vector_kernels(vector_kernels k) {
  widest_allowed.store(k == vector_kernels::widest, std::memory_order_relaxed);
}

std::string_view vector_kernels_in_use() {
  if (classic::wide::available()) return "avx512f";
  if (classic::wide::avx2_available()) return "avx2";
#ifdef __SSE2__
  return "sse2";
#else
  return "scalar";
#endif
}

std::optional<vector_kernels> parse_vector_kernels(std::string_view word) {
  if (word == "widest") return vector_kernels::widest;
  if (word == "baseline") return vector_kernels::baseline;
  return std::nullopt;
}

}  // namespace soda
