#include "leagues/standings.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace soda::server::leagues {
namespace {

// Points for the left and the right model of a bout.
std::pair<int, int> points_of(const bout_result& r) {
  if (r.winner == soda::winner::left) return {3, 0};
  if (r.winner == soda::winner::right) return {0, 3};
  return {1, 1};
}

}  // namespace

std::vector<standing> compute_standings(const std::vector<std::int64_t>& entrants,
                                        const std::vector<bout_result>& results) {
  std::map<std::int64_t, standing> rows;
  for (auto id : entrants) rows[id].model = id;
  std::vector<bout_result> counted;
  for (const auto& r : results) {
    if (!rows.contains(r.left) || !rows.contains(r.right)) continue;
    counted.push_back(r);
    auto& l = rows[r.left];
    auto& rt = rows[r.right];
    const auto [lp, rp] = points_of(r);
    for (auto [row, mine, theirs, margin] :
         {std::tuple{&l, lp, rp, r.score}, std::tuple{&rt, rp, lp, -r.score}}) {
      ++row->played;
      row->points += mine;
      row->wins += mine > theirs;
      row->draws += mine == theirs;
      row->losses += mine < theirs;
      row->score_difference += margin;
    }
  }
  // Both tie-breaks need every model's final points, so they come second.
  for (const auto& r : counted) {
    auto& l = rows[r.left];
    auto& rt = rows[r.right];
    const auto [lp, rp] = points_of(r);
    if (lp == 3) l.sonneborn_berger += rt.points;
    if (rp == 3) rt.sonneborn_berger += l.points;
    if (lp == 1) {
      l.sonneborn_berger += rt.points / 2.0;
      rt.sonneborn_berger += l.points / 2.0;
    }
    if (l.points == rt.points) {
      l.head_to_head += lp;
      rt.head_to_head += rp;
    }
  }
  std::vector<standing> out;
  for (auto& [id, row] : rows) out.push_back(row);
  std::sort(out.begin(), out.end(), [](const standing& a, const standing& b) {
    if (a.points != b.points) return a.points > b.points;
    if (a.head_to_head != b.head_to_head) return a.head_to_head > b.head_to_head;
    if (a.sonneborn_berger != b.sonneborn_berger) return a.sonneborn_berger > b.sonneborn_berger;
    if (a.score_difference != b.score_difference) return a.score_difference > b.score_difference;
    return a.model < b.model;
  });
  return out;
}

}  // namespace soda::server::leagues
