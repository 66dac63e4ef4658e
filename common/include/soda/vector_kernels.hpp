// Which vector kernels the engine runs. Every choice gives the same bits (the
// pinned bouts are played with each in the tests); only the time differs. The
// switch exists so that one machine can check the path other CPUs take.
//
// Threading: process-wide. Set it before bouts start: a bout reads it when it
// begins and again every frame, so a change during one still gives the same
// result but is not a clean measurement.
#pragma once

#include <optional>
#include <string_view>

namespace soda {

enum class vector_kernels {
  widest,    // AVX-512F, else AVX2, where the CPU has it (the default)
  baseline,  // what every x86-64 has (SSE2); scalar code on other targets
};

void use_vector_kernels(vector_kernels k);

// The instruction set the engine's kernels use now: "avx512f", "avx2", "sse2" or "scalar".
std::string_view vector_kernels_in_use();

// "widest" or "baseline"; nothing for any other word.
std::optional<vector_kernels> parse_vector_kernels(std::string_view word);

}  // namespace soda
