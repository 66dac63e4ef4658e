#include "soda/swept_pairs.hpp"

#include <algorithm>

#include "soda/crossing.hpp"

namespace soda {

// Link boxes over both ends at both times; false when the models' swept
// extents are apart in x (nothing to find).
bool swept_pairs::compute_boxes(const classic::body& masses, const classic::body& links) {
  const std::size_t n = links.springs.size() + links.muscles.size();
  if (n == 0 || masses.size() == 0) return false;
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
  links_min_ = links_min;
  links_max_ = links_max;
  if (masses_max < links_min || masses_min > links_max) return false;
  link_boxes_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const classic::link& s = link_at(links, i);
    const double xs[4] = {links.x[s.a], links.old_x[s.a], links.x[s.b], links.old_x[s.b]};
    const double ys[4] = {links.y[s.a], links.old_y[s.a], links.y[s.b], links.old_y[s.b]};
    link_boxes_[i] = {std::min({xs[0], xs[1], xs[2], xs[3]}), std::max({xs[0], xs[1], xs[2], xs[3]}),
                      std::min({ys[0], ys[1], ys[2], ys[3]}), std::max({ys[0], ys[1], ys[2], ys[3]})};
  }
  return true;
}

void swept_pairs::query_all(const classic::body& masses, std::vector<mass_link_pair>& out) {
  for (std::size_t m = 0; m < masses.size(); ++m) {
    const aabb path{std::min(masses.x[m], masses.old_x[m]), std::max(masses.x[m], masses.old_x[m]),
                    std::min(masses.y[m], masses.old_y[m]), std::max(masses.y[m], masses.old_y[m])};
    if (path.max_x < links_min_ || path.min_x > links_max_) continue;
    scratch_.clear();
    grid_.query(path, scratch_);
    scratch_.insert(scratch_.end(), overflow_.begin(), overflow_.end());
    std::size_t kept = 0;
    for (const std::uint32_t i : scratch_) {
      const aabb& b = link_boxes_[i];
      if (b.max_x >= path.min_x && b.min_x <= path.max_x && b.max_y >= path.min_y && b.min_y <= path.max_y)
        scratch_[kept++] = i;
    }
    scratch_.resize(kept);
    std::sort(scratch_.begin(), scratch_.end());
    for (const std::uint32_t i : scratch_) out.push_back({static_cast<std::uint32_t>(m), i});
  }
}

void swept_pairs::find(const classic::body& masses, const classic::body& links,
                       std::vector<mass_link_pair>& out) {
  out.clear();
  built_ = false;
  overflow_.clear();
  if (!compute_boxes(masses, links)) return;
  grid_.build(link_boxes_, {});
  built_ = true;
  query_all(masses, out);
}

void swept_pairs::find_again(const classic::body& masses, const classic::body& links,
                             std::vector<mass_link_pair>& out) {
  if (!built_) return find(masses, links, out);
  out.clear();
  if (!compute_boxes(masses, links)) return;
  // Links that left their cells are tested against every mass; many of them
  // make a rebuild cheaper.
  overflow_.clear();
  for (std::size_t i = 0; i < link_boxes_.size(); ++i) {
    if (grid_.covers(i, link_boxes_[i])) continue;
    if (overflow_.size() >= max_overflow) return find(masses, links, out);
    overflow_.push_back(static_cast<std::uint32_t>(i));
  }
  query_all(masses, out);
}

int count_tunnelled(const classic::body& masses, const classic::body& links, swept_pairs& pairs,
                    std::vector<mass_link_pair>& scratch, bool again) {
  if (again)
    pairs.find_again(masses, links, scratch);
  else
    pairs.find(masses, links, scratch);
  int n = 0;
  for (const auto& c : scratch) {
    const classic::link& s = link_at(links, c.link);
    const moving_point p{{masses.old_x[c.mass], masses.old_y[c.mass]}, {masses.x[c.mass], masses.y[c.mass]}};
    const moving_point a{{links.old_x[s.a], links.old_y[s.a]}, {links.x[s.a], links.y[s.a]}};
    const moving_point b{{links.old_x[s.b], links.old_y[s.b]}, {links.x[s.b], links.y[s.b]}};
    n += find_crossing(p, a, b).has_value();
  }
  return n;
}

}  // namespace soda
