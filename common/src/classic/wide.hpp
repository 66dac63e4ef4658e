// Whether the AVX-512F and AVX2 kernels of the classic engine
// (link_forces_wide.hpp, motion_wide.hpp) can run here: chosen at run time,
// so the library still runs on any x86-64. They give the same bits as the
// SSE2 and scalar code, so the choice never shows in a result, only in the
// time. A CPU with AVX-512F runs its eight-lane kernels and the four-lane
// AVX2 ones on what is left; one with AVX2 only, the four-lane ones.
#pragma once

namespace soda::classic::wide {

// True on x86-64 (GCC or Clang) when the CPU and OS support AVX-512F and
// use_vector_kernels (soda/vector_kernels.hpp) has not capped the engine.
bool available();

// True on x86-64 (GCC or Clang) when the CPU and OS support AVX2 and the
// engine is not capped, whether or not AVX-512F is there too.
bool avx2_available();

}  // namespace soda::classic::wide
