#include "rating/glicko2.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace soda::server::rating {
namespace {

constexpr double scale = 173.7178;  // Glicko-2's conversion factor
constexpr double centre = 1500;

double g(double phi) { return 1 / std::sqrt(1 + 3 * phi * phi / (std::numbers::pi * std::numbers::pi)); }

double e(double mu, double mu_j, double phi_j) { return 1 / (1 + std::exp(-g(phi_j) * (mu - mu_j))); }

// Step 5 of the paper: the new volatility, by the Illinois variant of regula falsi.
double new_volatility(double phi, double sigma, double delta, double v, const glicko2_parameters& p) {
  const double a = std::log(sigma * sigma);
  const double tau2 = p.tau * p.tau;
  auto f = [&](double x) {
    const double ex = std::exp(x);
    const double d = phi * phi + v + ex;
    return ex * (delta * delta - phi * phi - v - ex) / (2 * d * d) - (x - a) / tau2;
  };
  double big_a = a;
  double big_b;
  if (delta * delta > phi * phi + v) {
    big_b = std::log(delta * delta - phi * phi - v);
  } else {
    int k = 1;
    while (f(a - k * p.tau) < 0) ++k;
    big_b = a - k * p.tau;
  }
  double f_a = f(big_a), f_b = f(big_b);
  for (int i = 0; i < 100 && std::abs(big_b - big_a) > p.epsilon; ++i) {
    const double c = big_a + (big_a - big_b) * f_a / (f_b - f_a);
    const double f_c = f(c);
    if (f_c * f_b <= 0) {
      big_a = big_b;
      f_a = f_b;
    } else {
      f_a /= 2;
    }
    big_b = c;
    f_b = f_c;
  }
  return std::exp(big_a / 2);
}

}  // namespace

double expected_score(const glicko2_rating& a, const glicko2_rating& b) {
  return e((a.rating - centre) / scale, (b.rating - centre) / scale, b.deviation / scale);
}

glicko2_rating update(const glicko2_rating& player, std::span<const game> games,
                      const glicko2_parameters& p) {
  const double mu = (player.rating - centre) / scale;
  const double phi = player.deviation / scale;
  if (games.empty()) return player;  // no decay: a model never changes

  double inverse_v = 0, sum = 0;
  for (const game& gm : games) {
    const double mu_j = (gm.opponent.rating - centre) / scale;
    const double phi_j = gm.opponent.deviation / scale;
    const double g_j = g(phi_j);
    const double e_j = e(mu, mu_j, phi_j);
    inverse_v += g_j * g_j * e_j * (1 - e_j);
    sum += g_j * (gm.score - e_j);
  }
  const double v = 1 / inverse_v;
  const double delta = v * sum;

  const double sigma = new_volatility(phi, player.volatility, delta, v, p);
  const double phi_star = std::sqrt(phi * phi + sigma * sigma);
  const double phi_new = 1 / std::sqrt(1 / (phi_star * phi_star) + 1 / v);
  const double mu_new = mu + phi_new * phi_new * sum;

  glicko2_rating out;
  out.rating = mu_new * scale + centre;
  out.deviation = std::clamp(phi_new * scale, p.min_deviation, p.initial_deviation);
  out.volatility = sigma;
  return out;
}

glicko2_rating update(const glicko2_rating& player, const glicko2_rating& opponent, double score,
                      const glicko2_parameters& p) {
  const game one[] = {{opponent, score}};
  return update(player, one, p);
}

}  // namespace soda::server::rating
