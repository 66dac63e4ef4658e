#include "ladder/matchmaker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rating/rating_fit.hpp"

namespace soda::server::ladder {

std::uint64_t ladder_view::pair_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

pairing_state ladder_view::state(int a, int b) const {
  const auto it = pairs.find(pair_key(a, b));
  return it == pairs.end() ? pairing_state::unplayed : it->second;
}

double ladder_view::expected(int a, int b) const {
  const auto& x = models[static_cast<std::size_t>(a)];
  const auto& y = models[static_cast<std::size_t>(b)];
  return rating::expected_score((x.rating - y.rating) / rating::elo_per_unit, log_nu);
}

namespace {

bool large(const ladder_view& v, const matchmaking_parameters& p) {
  return static_cast<int>(v.models.size()) > p.round_robin_limit;
}

bool open_state(pairing_state s) { return s == pairing_state::unplayed || s == pairing_state::stale; }

}  // namespace

bool wanted(const ladder_view& v, int a, int b, const matchmaking_parameters& p) {
  if (a == b || !open_state(v.state(a, b))) return false;
  if (large(v, p) && v.models[static_cast<std::size_t>(a)].facts >= p.budget) return false;
  return true;
}

std::optional<int> bisection_opponent(const ladder_view& v, int a, const matchmaking_parameters& p) {
  const auto& me = v.models[static_cast<std::size_t>(a)];
  std::vector<int> established;
  for (int i = 0; i < static_cast<int>(v.models.size()); ++i) {
    if (i != a && v.models[static_cast<std::size_t>(i)].facts >= p.established_facts) {
      established.push_back(i);
    }
  }
  if (established.size() < 2) return std::nullopt;
  const int steps = static_cast<int>(std::ceil(std::log2(static_cast<double>(established.size()))));
  if (me.facts >= steps + p.locate_extra) return std::nullopt;
  // The interval its results leave: above everything it beat, below
  // everything it lost to (a draw pins it to that opponent).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  for (const auto& [opponent, score] : v.results[static_cast<std::size_t>(a)]) {
    const double r = v.models[static_cast<std::size_t>(opponent)].rating;
    if (score >= 0.5) lower = std::max(lower, r);
    if (score <= 0.5) upper = std::min(upper, r);
  }
  std::vector<int> inside;
  for (int i : established) {
    const double r = v.models[static_cast<std::size_t>(i)].rating;
    if (r > lower && r < upper && wanted(v, a, i, p)) inside.push_back(i);
  }
  if (inside.empty()) return std::nullopt;
  std::sort(inside.begin(), inside.end(), [&](int x, int y) {
    const auto& mx = v.models[static_cast<std::size_t>(x)];
    const auto& my = v.models[static_cast<std::size_t>(y)];
    if (mx.rating != my.rating) return mx.rating > my.rating;
    return mx.id < my.id;
  });
  // The median, or the idle model nearest to it.
  const auto mid = static_cast<std::ptrdiff_t>(inside.size() / 2);
  for (std::ptrdiff_t off = 0; off < static_cast<std::ptrdiff_t>(inside.size()); ++off) {
    for (const std::ptrdiff_t at : {mid - off, mid + off}) {
      if (at < 0 || at >= static_cast<std::ptrdiff_t>(inside.size())) continue;
      const int c = inside[static_cast<std::size_t>(at)];
      if (!v.models[static_cast<std::size_t>(c)].busy) return c;
    }
  }
  return -1;
}

std::optional<booking> next_match(const ladder_view& v, const matchmaking_parameters& p) {
  const int n = static_cast<int>(v.models.size());
  std::vector<int> idle;
  for (int i = 0; i < n; ++i) {
    if (!v.models[static_cast<std::size_t>(i)].busy) idle.push_back(i);
  }
  // The most uncertain first: it gains most from a match.
  std::sort(idle.begin(), idle.end(), [&](int x, int y) {
    const auto& mx = v.models[static_cast<std::size_t>(x)];
    const auto& my = v.models[static_cast<std::size_t>(y)];
    if (mx.uncertainty != my.uncertainty) return mx.uncertainty > my.uncertainty;
    if (mx.facts != my.facts) return mx.facts < my.facts;
    return mx.id < my.id;
  });
  for (const int a : idle) {
    if (auto b = match_for(v, a, p)) return b;
  }
  return std::nullopt;
}

std::optional<booking> match_for(const ladder_view& v, int a, const matchmaking_parameters& p) {
  if (const auto b = bisection_opponent(v, a, p)) {
    if (*b >= 0) return booking{a, *b, true};
    return std::nullopt;  // its bisection opponent is busy: it waits for it
  }
  int best = -1;
  double best_cost = 0;
  for (int b = 0; b < static_cast<int>(v.models.size()); ++b) {
    if (v.models[static_cast<std::size_t>(b)].busy || !wanted(v, a, b, p)) continue;
    // Closest to a coin flip; a stale fact is re-played only after every
    // unplayed pairing (lazily).
    const double cost = std::abs(v.expected(a, b) - 0.5) +
                        (v.state(a, b) == pairing_state::stale ? 1.0 : 0.0);
    if (best < 0 || cost < best_cost ||
        (cost == best_cost &&
         v.models[static_cast<std::size_t>(b)].id < v.models[static_cast<std::size_t>(best)].id)) {
      best = b;
      best_cost = cost;
    }
  }
  if (best < 0) return std::nullopt;
  return booking{a, best, false};
}

long long pairings_wanted(const ladder_view& v, const matchmaking_parameters& p) {
  const auto n = static_cast<long long>(v.models.size());
  long long closed = 0, booked = 0;
  for (const auto& [key, s] : v.pairs) {
    if (s == pairing_state::played || s == pairing_state::failed) ++closed;
    if (s == pairing_state::booked) ++booked;
  }
  const long long open = n * (n - 1) / 2 - closed;
  if (!large(v, p)) return open;
  long long deficit = 0;
  for (const auto& m : v.models) deficit += std::max(0, p.budget - m.facts);
  return std::min(open, deficit + booked);
}

}  // namespace soda::server::ladder
