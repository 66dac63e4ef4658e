// Variation operators for genetic algorithms: small random edits of a model
// (mutations) and the crossover of two models by a graph cut.
//
// Invariants:
// - Deterministic: every random choice comes from `soda::rng` (xoshiro256**
//   seeded by splitmix64), never from <random>'s distributions, whose output
//   differs between standard libraries. The same parent, operator and rng
//   state give the same child on every platform.
// - Every child is what load_model makes of export_model(child): it passes the
//   loader's checks and limits, and round-trips exactly. An edit that would
//   break them is drawn again, up to `max_attempts` times; after that the
//   operator returns the parent unchanged and says so in `failure`.
// - No I/O. Units are the model's (pixels, frames, cycles).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "soda/limits.hpp"
#include "soda/model.hpp"

namespace soda {

// xoshiro256** (Blackman and Vigna), its state filled by splitmix64 from one
// 64-bit seed. Cheap to copy; one per independent stream.
class rng {
 public:
  explicit rng(std::uint64_t seed);

  std::uint64_t next();
  double uniform();                        // [0, 1), 53 random bits
  double uniform(double lo, double hi);    // [lo, hi)
  std::size_t below(std::size_t n);        // [0, n), unbiased; n > 0
  double normal();                         // mean 0, deviation 1 (Irwin–Hall of 12: no libm)
  bool chance(double p) { return uniform() < p; }

  // A new, independent stream derived from this one's next output and `salt`
  // (for per-individual streams that do not depend on evaluation order).
  rng split(std::uint64_t salt);

 private:
  std::uint64_t s_[4];
};

enum class variation {
  muscle_amplitude,  // one muscle's amplitude
  muscle_phase,      // one muscle's phase
  rest_length,       // one spring's or muscle's rest length
  world_wave,        // the wave's amplitude, phase or speed
  add_mass,          // a new mass beside an existing one, tied to its nearest masses
  remove_mass,       // a mass and its links
  add_spring,
  remove_spring,
  add_muscle,
  remove_muscle,
  crossover,         // two parents cut by a vertical line, joined along the cut
};

inline constexpr std::size_t variation_count = 11;
std::string_view to_string(variation v);
std::optional<variation> parse_variation(std::string_view name);

struct variation_settings {
  // Relative weights of the mutations (indexed by variation; crossover's
  // weight is unused by mutate()).
  double weights[variation_count] = {3, 3, 3, 1, 1, 1, 1, 1, 1, 1, 0};
  double parameter_sigma = 0.1;  // deviation of a perturbation, relative (lengths, amplitudes) or in cycles
  int max_attempts = 16;
  model_limits limits = default_limits;
};

struct variation_outcome {
  model child;
  variation op = variation::muscle_amplitude;
  int attempts = 0;       // draws made, 1 when the first was valid
  std::string failure;    // empty on success; else why the last attempt was refused (child == parent)
  bool ok() const { return failure.empty(); }
};

// One edit of kind `op` (not crossover).
variation_outcome mutate(const model& parent, variation op, rng& r, const variation_settings& s = {});
// One edit of a kind drawn by the settings' weights.
variation_outcome mutate(const model& parent, rng& r, const variation_settings& s = {});
// The masses of `a` left of a random vertical cut and those of `b` right of
// one, b shifted so the cuts meet, each side's links kept and the two halves
// tied by springs across the cut. World parameters from one parent at random.
variation_outcome crossover(const model& a, const model& b, rng& r, const variation_settings& s = {});

// Export then load: the loader's verdict on `m` as a child (nullopt = valid,
// and `m` replaced by its reloaded form).
std::optional<std::string> normalize_child(model& m, const model_limits& limits = default_limits);

}  // namespace soda
