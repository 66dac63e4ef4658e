// wide::available (wide.hpp), asked of the CPU once.
#include "wide.hpp"

namespace soda::classic::wide {

bool available() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx512f = __builtin_cpu_supports("avx512f");
  return avx512f;
#else
  return false;
#endif
}

}  // namespace soda::classic::wide
