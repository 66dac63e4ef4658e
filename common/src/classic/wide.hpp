// Whether the AVX-512F kernels of the classic engine (link_forces_wide.hpp,
// motion_wide.hpp) can run here: chosen at run time, so the library still
// runs on any x86-64. They give the same bits as the SSE2 and scalar code, so
// the choice never shows in a result, only in the time.
#pragma once

namespace soda::classic::wide {

// True on x86-64 (GCC or Clang) when the CPU and OS support AVX-512F and
// use_vector_kernels (soda/vector_kernels.hpp) has not capped the engine.
bool available();

}  // namespace soda::classic::wide
