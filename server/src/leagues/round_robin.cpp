#include "leagues/round_robin.hpp"

namespace soda::server::leagues {

std::vector<round> double_round_robin(int entrants) {
  if (entrants < 2) return {};
  const int bye = entrants % 2 == 1 ? entrants : -1;
  const int n = entrants + (bye >= 0 ? 1 : 0);
  // Position 0 stays put; the others turn one place a round.
  std::vector<int> at(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) at[static_cast<std::size_t>(i)] = i;
  std::vector<round> first;
  for (int r = 0; r < n - 1; ++r) {
    round games;
    for (int i = 0; i < n / 2; ++i) {
      int a = at[static_cast<std::size_t>(i)];
      int b = at[static_cast<std::size_t>(n - 1 - i)];
      if (a == bye || b == bye) continue;
      // Alternating sides spreads each entrant's lefts and rights over the
      // half; the swapped second half makes them exactly even.
      if ((i == 0 && r % 2 == 1) || (i > 0 && i % 2 == 1)) std::swap(a, b);
      games.push_back({a, b});
    }
    first.push_back(std::move(games));
    const int last = at[static_cast<std::size_t>(n - 1)];
    for (int i = n - 1; i > 1; --i) at[static_cast<std::size_t>(i)] = at[static_cast<std::size_t>(i - 1)];
    at[1] = last;
  }
  std::vector<round> out = first;
  for (const auto& games : first) {
    round swapped;
    for (const auto& p : games) swapped.push_back({p.right, p.left});
    out.push_back(std::move(swapped));
  }
  return out;
}

}  // namespace soda::server::leagues
