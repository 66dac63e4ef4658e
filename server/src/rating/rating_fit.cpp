#include "rating/rating_fit.hpp"

#include <algorithm>
#include <cmath>

namespace soda::server::rating {
namespace {

// One fact's terms at strength difference d: probabilities scaled by
// exp(-|d|/2) so nothing overflows, the expected score, and its derivative
// dE/dd (the fact's weight in the Hessian, a graph-Laplacian edge weight).
struct fact_terms {
  double expected = 0.5;
  double weight = 0;
  double p_draw = 0;
  double d_eta = 0;  // dE/d log(nu)
  double log_p = 0;  // log probability of the observed score
};

fact_terms terms(double d, double log_nu, double nu, double score) {
  const double m = std::abs(d) / 2;
  const double ea = std::exp(d / 2 - m);
  const double eb = std::exp(-d / 2 - m);
  const double en = nu * std::exp(-m);
  const double den = ea + eb + en;
  fact_terms t;
  t.expected = (ea + en / 2) / den;
  t.weight = (2 * ea * eb + en * (ea + eb) / 2) / (2 * den * den);
  t.p_draw = en / den;
  t.d_eta = en * (eb - ea) / (2 * den * den);
  const double log_den = std::log(den);
  if (score == 1) {
    t.log_p = (d / 2 - m) - log_den;
  } else if (score == 0) {
    t.log_p = (-d / 2 - m) - log_den;
  } else {
    t.log_p = log_nu - m - log_den;
  }
  return t;
}

double prior_precision(const fit_parameters& p) {
  const double sd = p.prior_sd / elo_per_unit;
  return 1 / (sd * sd);
}

struct gradient_state {
  std::vector<double> g;       // d log posterior / d strength
  std::vector<double> w;       // per fact
  std::vector<double> diag;    // Hessian diagonal (negated: positive)
  std::vector<double> cross;   // d(-gradient_i)/d log(nu): the Hessian's strength-draw block
  double g_eta = 0, h_eta = 0;  // draw parameter
  double max_abs = 0;
};

void evaluate(std::span<const double> s, double log_nu, std::span<const fit_fact> facts,
              const fit_parameters& p, gradient_state& st) {
  const std::size_t n = s.size();
  const double tau = prior_precision(p);
  const double nu = std::exp(log_nu);
  st.g.assign(n, 0);
  st.diag.assign(n, tau);
  st.cross.assign(n, 0);
  st.w.resize(facts.size());
  double g_eta = 0, h_eta = 0;
  for (std::size_t f = 0; f < facts.size(); ++f) {
    const auto& x = facts[f];
    const auto t = terms(s[x.i] - s[x.j], log_nu, nu, x.score);
    const double r = x.score - t.expected;
    st.g[x.i] += r;
    st.g[x.j] -= r;
    st.w[f] = t.weight;
    st.diag[x.i] += t.weight;
    st.diag[x.j] += t.weight;
    st.cross[x.i] += t.d_eta;
    st.cross[x.j] -= t.d_eta;
    g_eta += (x.score == 0.5 ? 1.0 : 0.0) - t.p_draw;
    h_eta += t.p_draw * (1 - t.p_draw);
  }
  const double tau_eta = 1 / (p.draw_prior_sd * p.draw_prior_sd);
  st.g_eta = g_eta - (log_nu - p.draw_prior_mean) * tau_eta;
  st.h_eta = h_eta + tau_eta;
  st.max_abs = std::abs(st.g_eta);
  for (std::size_t i = 0; i < n; ++i) {
    st.g[i] -= tau * s[i];
    st.max_abs = std::max(st.max_abs, std::abs(st.g[i]));
  }
}

// y = H x, H = tau I + sum over facts of w (e_i - e_j)(e_i - e_j)^T.
void hessian_times(std::span<const double> x, std::span<const fit_fact> facts,
                   std::span<const double> w, double tau, std::vector<double>& y) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) y[i] = tau * x[i];
  for (std::size_t f = 0; f < facts.size(); ++f) {
    const auto& e = facts[f];
    const double v = w[f] * (x[e.i] - x[e.j]);
    y[e.i] += v;
    y[e.j] -= v;
  }
}

// Solves H x = b by conjugate gradients with the Jacobi preconditioner,
// from x = 0. H is symmetric positive definite (prior + Laplacian).
int solve(std::span<const fit_fact> facts, const gradient_state& st, double tau,
          std::span<const double> b, std::vector<double>& x, const fit_parameters& p) {
  const std::size_t n = b.size();
  x.assign(n, 0);
  std::vector<double> r(b.begin(), b.end()), z(n), d(n), q(n);
  double rz = 0, bb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = r[i] / st.diag[i];
    d[i] = z[i];
    rz += r[i] * z[i];
    bb += b[i] * b[i];
  }
  // Relative 1e-20 in squared norm; Newton's outer loop corrects the rest.
  const double stop = bb * 1e-20;
  int it = 0;
  for (; it < p.max_cg_iterations; ++it) {
    double rr = 0;
    for (std::size_t i = 0; i < n; ++i) rr += r[i] * r[i];
    if (rr <= stop || rr == 0) break;
    hessian_times(d, facts, st.w, tau, q);
    double dq = 0;
    for (std::size_t i = 0; i < n; ++i) dq += d[i] * q[i];
    if (dq <= 0) break;
    const double alpha = rz / dq;
    double rz_next = 0;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += alpha * d[i];
      r[i] -= alpha * q[i];
      z[i] = r[i] / st.diag[i];
      rz_next += r[i] * z[i];
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t i = 0; i < n; ++i) d[i] = z[i] + beta * d[i];
  }
  return it;
}

// Diagonal of H^-1, exactly: H = L L^T, H^-1 = L^-T L^-1, so entry i is the
// squared norm of column i of L^-1.
std::vector<double> exact_inverse_diagonal(std::span<const fit_fact> facts,
                                           const gradient_state& st, std::size_t n) {
  std::vector<double> h(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) h[i * n + i] = st.diag[i];
  for (std::size_t f = 0; f < facts.size(); ++f) {
    const auto i = static_cast<std::size_t>(facts[f].i), j = static_cast<std::size_t>(facts[f].j);
    h[i * n + j] -= st.w[f];
    h[j * n + i] -= st.w[f];
  }
  // Cholesky in place, lower triangle.
  for (std::size_t k = 0; k < n; ++k) {
    double s = h[k * n + k];
    for (std::size_t m = 0; m < k; ++m) s -= h[k * n + m] * h[k * n + m];
    const double lkk = std::sqrt(s);
    h[k * n + k] = lkk;
    for (std::size_t i = k + 1; i < n; ++i) {
      double t = h[i * n + k];
      for (std::size_t m = 0; m < k; ++m) t -= h[i * n + m] * h[k * n + m];
      h[i * n + k] = t / lkk;
    }
  }
  // Column by column of L^-1 (forward substitution of unit vectors), summing squares.
  std::vector<double> out(n, 0), col(n);
  for (std::size_t c = 0; c < n; ++c) {
    double sum = 0;
    for (std::size_t i = c; i < n; ++i) {
      double t = i == c ? 1.0 : 0.0;
      for (std::size_t m = c; m < i; ++m) t -= h[i * n + m] * col[m];
      col[i] = t / h[i * n + i];
      sum += col[i] * col[i];
    }
    out[c] = sum;
  }
  return out;
}

// H = D - W; H^-1 = D^-1 + D^-1 W D^-1 + ...: the first two terms' diagonals.
// Still a lower bound of the exact variance, but it counts the opponents'
// own uncertainty, which 1/D alone ignores.
std::vector<double> approximate_inverse_diagonal(std::span<const fit_fact> facts,
                                                 const gradient_state& st, std::size_t n) {
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = 1 / st.diag[i];
  for (std::size_t f = 0; f < facts.size(); ++f) {
    const auto i = static_cast<std::size_t>(facts[f].i), j = static_cast<std::size_t>(facts[f].j);
    const double w2 = st.w[f] * st.w[f];
    out[i] += w2 / (st.diag[i] * st.diag[i] * st.diag[j]);
    out[j] += w2 / (st.diag[j] * st.diag[j] * st.diag[i]);
  }
  return out;
}

}  // namespace

double fit_result::rating(std::size_t i) const { return elo_mean + elo_per_unit * strength[i]; }

double fit_result::uncertainty(std::size_t i) const { return elo_per_unit * std::sqrt(variance[i]); }

double fit_result::expected(std::size_t i, std::size_t j) const {
  return expected_score(strength[i] - strength[j], log_nu);
}

outcome_probabilities probabilities(double d, double log_nu) {
  const double m = std::abs(d) / 2;
  const double ea = std::exp(d / 2 - m);
  const double eb = std::exp(-d / 2 - m);
  const double en = std::exp(log_nu - m);
  const double den = ea + eb + en;
  return {ea / den, en / den, eb / den};
}

double expected_score(double d, double log_nu) {
  const auto p = probabilities(d, log_nu);
  return p.win + p.draw / 2;
}

double log_posterior(std::span<const double> s, double log_nu, std::span<const fit_fact> facts,
                     const fit_parameters& p) {
  const double nu = std::exp(log_nu);
  double sum = 0;
  for (const auto& x : facts) sum += terms(s[x.i] - s[x.j], log_nu, nu, x.score).log_p;
  const double tau = prior_precision(p);
  for (double v : s) sum -= tau * v * v / 2;
  const double e = (log_nu - p.draw_prior_mean) / p.draw_prior_sd;
  return sum - e * e / 2;
}

fit_result fit(std::size_t n, std::span<const fit_fact> facts, const fit_result* warm,
               const fit_parameters& p) {
  fit_result out;
  out.strength.assign(n, 0);
  out.log_nu = p.draw_prior_mean;
  if (warm) {
    for (std::size_t i = 0; i < std::min(n, warm->strength.size()); ++i) {
      out.strength[i] = warm->strength[i];
    }
    out.log_nu = warm->log_nu;
  }
  const double tau = prior_precision(p);
  gradient_state st;
  std::vector<double> step, coupling, trial(n);
  double current = log_posterior(out.strength, out.log_nu, facts, p);
  // Near the optimum a step's gain is below the sum's rounding: accept a
  // step that loses no more than that, so the loop ends on the gradient test.
  const auto no_worse = [&](double value) {
    return value >= current - 1e-12 * (1 + std::abs(current));
  };
  for (int k = 0; k < p.max_newton_steps; ++k) {
    evaluate(out.strength, out.log_nu, facts, p, st);
    if (st.max_abs < p.tolerance) {
      out.converged = true;
      break;
    }
    ++out.newton_steps;
    // One Newton step on strengths and log(nu) together (the posterior is
    // concave in both), by block elimination: with H the strengths' block
    // and c its column against log(nu), x1 = H^-1 g and x2 = H^-1 c give
    // d_eta = (g_eta - c.x1) / (h_eta - c.x2) and d = x1 - x2 d_eta.
    out.cg_iterations += solve(facts, st, tau, st.g, step, p);
    out.cg_iterations += solve(facts, st, tau, st.cross, coupling, p);
    double c_x1 = 0, c_x2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      c_x1 += st.cross[i] * step[i];
      c_x2 += st.cross[i] * coupling[i];
    }
    const double schur = st.h_eta - c_x2;
    const double eta_step = schur > 0 ? std::clamp((st.g_eta - c_x1) / schur, -2.0, 2.0) : 0.0;
    for (std::size_t i = 0; i < n; ++i) step[i] -= coupling[i] * eta_step;
    // Halve the step if the posterior would fall (only from a far start).
    double t = 1;
    for (int halvings = 0; halvings < 40; ++halvings, t /= 2) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = out.strength[i] + t * step[i];
      const double value = log_posterior(trial, out.log_nu + t * eta_step, facts, p);
      if (no_worse(value)) {
        out.strength.swap(trial);
        out.log_nu += t * eta_step;
        current = value;
        break;
      }
    }
  }
  evaluate(out.strength, out.log_nu, facts, p, st);
  out.variance = n <= static_cast<std::size_t>(p.exact_variance_limit)
                     ? exact_inverse_diagonal(facts, st, n)
                     : approximate_inverse_diagonal(facts, st, n);
  return out;
}

}  // namespace soda::server::rating
