// The ladder's ratings: a joint maximum-a-posteriori fit of a Bradley-Terry
// model with draws (Davidson 1970) to every fact, with a Gaussian prior on each
// strength and on the draw parameter (docs/ladder.md has the model and why).
//
// Pure: no I/O, no clock, no threads. Models are dense indices 0..n-1; a fact
// is one match between two of them, scored for the first. Deterministic: the
// same models, facts and warm start give the same bits (fixed iteration
// order, no parallel sums).
//
// Units: strengths are natural-log units inside the fit; rating() and
// uncertainty() put them on the Elo scale (1500 + 400/ln 10 per unit).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace soda::server::rating {

struct fit_parameters {
  // Standard deviation of the prior on a model's rating, Elo points: weak
  // enough that 10 or so facts dominate it, strong enough that an unbeaten
  // model gets a finite rating.
  double prior_sd = 400;
  // Prior on log(nu), the Davidson draw parameter: centred where a match
  // between equals is a draw 11 % of the time (nu = 0.25), one natural-log
  // unit wide, so a ladder without draws still has a finite nu.
  double draw_prior_mean = -1.386294361119890618;  // log(0.25)
  double draw_prior_sd = 1.0;
  // Convergence: largest gradient component of the log posterior.
  double tolerance = 1e-9;
  int max_newton_steps = 100;
  int max_cg_iterations = 500;
  // Up to this many models the Laplace variance is the exact diagonal of the
  // inverse Hessian (dense Cholesky, n^3/2 flops); above it, a second-order
  // Neumann approximation of that diagonal, O(facts).
  int exact_variance_limit = 256;
};

struct fit_fact {
  std::int32_t i = 0, j = 0;  // dense model indices, i != j
  double score = 0.5;         // for i: 1 win, 0.5 draw, 0 loss
};

struct fit_result {
  std::vector<double> strength;  // natural-log units, mean zero
  std::vector<double> variance;  // Laplace: natural-log units squared
  double log_nu = -1.386294361119890618;
  int newton_steps = 0;
  int cg_iterations = 0;
  bool converged = false;

  double rating(std::size_t i) const;
  double uncertainty(std::size_t i) const;
  // Expected score of i against j (win 1, draw 0.5).
  double expected(std::size_t i, std::size_t j) const;
};

inline constexpr double elo_per_unit = 173.71779276130073;  // 400 / ln 10
inline constexpr double elo_mean = 1500;

// The MAP fit of `n` models to `facts`. `warm` (possibly empty, or from a fit
// with fewer models: missing ones start at 0) is the starting point.
fit_result fit(std::size_t n, std::span<const fit_fact> facts, const fit_result* warm = nullptr,
               const fit_parameters& p = {});

// Davidson's expected score for a strength difference d (natural-log units)
// and draw parameter nu = exp(log_nu).
double expected_score(double d, double log_nu);
// The probabilities (win, draw, loss) of the first side.
struct outcome_probabilities {
  double win = 0, draw = 0, loss = 0;
};
outcome_probabilities probabilities(double d, double log_nu);

// The log posterior the fit maximises (for tests and diagnostics).
double log_posterior(std::span<const double> strength, double log_nu,
                     std::span<const fit_fact> facts, const fit_parameters& p = {});

}  // namespace soda::server::rating
