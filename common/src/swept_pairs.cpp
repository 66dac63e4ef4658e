#include "soda/swept_pairs.hpp"

#include <algorithm>


namespace soda {

void swept_pairs::find(const classic::body& masses, const classic::body& links,
                       std::vector<mass_link_pair>& out) {
  out.clear();
  const std::size_t n = links.springs.size() + links.muscles.size();
  if (n == 0 || masses.size() == 0 || links.size() == 0) return;
  if (!cache_.holds(masses, links, pair_reach::bounded)) {
    // Nothing overlaps while the models' swept extents are apart in x; the
    // cache need not follow them then.
    double links_min = links.x[0], links_max = links.x[0];
    for (std::size_t i = 0; i < links.size(); ++i) {
      links_min = std::min({links_min, links.x[i], links.old_x[i]});
      links_max = std::max({links_max, links.x[i], links.old_x[i]});
    }
    double masses_min = masses.x[0], masses_max = masses.x[0];
    for (std::size_t i = 0; i < masses.size(); ++i) {
      masses_min = std::min({masses_min, masses.x[i], masses.old_x[i]});
      masses_max = std::max({masses_max, masses.x[i], masses.old_x[i]});
    }
    if (masses_max < links_min || masses_min > links_max) return;
    cache_.update(masses, links, pair_reach::bounded);
  }
  link_boxes_.resize(n);
  for (const std::uint32_t i : cache_.listed()) {
    const classic::link& s = link_at(links, i);
    const double xs[4] = {links.x[s.a], links.old_x[s.a], links.x[s.b], links.old_x[s.b]};
    const double ys[4] = {links.y[s.a], links.old_y[s.a], links.y[s.b], links.old_y[s.b]};
    link_boxes_[i] = {std::min({xs[0], xs[1], xs[2], xs[3]}), std::max({xs[0], xs[1], xs[2], xs[3]}),
                      std::min({ys[0], ys[1], ys[2], ys[3]}), std::max({ys[0], ys[1], ys[2], ys[3]})};
  }
  for (std::size_t m = 0; m < masses.size(); ++m) {
    const auto listed = cache_.links_of(m);
    if (listed.empty()) continue;
    const aabb path{std::min(masses.x[m], masses.old_x[m]), std::max(masses.x[m], masses.old_x[m]),
                    std::min(masses.y[m], masses.old_y[m]), std::max(masses.y[m], masses.old_y[m])};
    for (const std::uint32_t i : listed) {
      const aabb& b = link_boxes_[i];
      if (b.max_x >= path.min_x && b.min_x <= path.max_x && b.max_y >= path.min_y && b.min_y <= path.max_y)
        out.push_back({static_cast<std::uint32_t>(m), i});
    }
  }
}

}  // namespace soda
