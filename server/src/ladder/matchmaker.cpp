#include "ladder/matchmaker.hpp"

#include <algorithm>
#include <cmath>

namespace soda::server::ladder {

const candidate* most_needed(std::span<const candidate> models, const matchmaking_parameters& p) {
  const candidate* first = nullptr;
  double best_need = 0;
  for (const candidate& c : models) {
    if (c.busy) continue;
    const double need = c.deviation - p.recent_penalty * c.recent_matches;
    if (!first || need > best_need || (need == best_need && c.id < first->id)) {
      first = &c;
      best_need = need;
    }
  }
  return first;
}

std::optional<std::pair<std::int64_t, std::int64_t>> next_match(std::span<const candidate> models,
                                                                const matchmaking_parameters& p) {
  const candidate* first = most_needed(models, p);
  if (!first) return std::nullopt;

  const candidate* best = nullptr;
  double best_cost = 0;
  for (const candidate& c : models) {
    if (c.busy || c.id == first->id) continue;
    const auto repeats = std::count(first->recent_opponents.begin(),
                                    first->recent_opponents.end(), c.id);
    const double cost = std::abs(c.rating - first->rating) +
                        p.repeat_penalty * static_cast<double>(repeats);
    if (!best || cost < best_cost || (cost == best_cost && c.id < best->id)) {
      best = &c;
      best_cost = cost;
    }
  }
  if (!best) return std::nullopt;
  return std::pair{first->id, best->id};
}

std::vector<std::int64_t> placement_opponents(std::span<const std::int64_t> ladder, int count) {
  std::vector<std::int64_t> out;
  const auto n = static_cast<std::ptrdiff_t>(ladder.size());
  if (count <= 0 || n == 0) return out;
  const auto k = std::min<std::ptrdiff_t>(count, n);
  for (std::ptrdiff_t i = 0; i < k; ++i) {
    // Midpoint of slice i of k: distinct indices because k <= n.
    const auto at = (2 * i + 1) * n / (2 * k);
    out.push_back(ladder[static_cast<std::size_t>(at)]);
  }
  return out;
}

}  // namespace soda::server::ladder
