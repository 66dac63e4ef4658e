#include "soda/arena/failsafe.hpp"

#include <numeric>

namespace soda::arena {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

}  // namespace

failsafe::outcome failsafe::resolve(classic::body& left, classic::body& right, swept_pairs& left_pairs,
                                    swept_pairs& right_pairs, std::vector<char>& left_changed,
                                    std::vector<char>& right_changed) {
  const int nl = static_cast<int>(left.size());
  const int n = nl + static_cast<int>(right.size());
  int reverted_count = 0;
  reverted_.assign(n, 0);
  for (;;) {
    find_contacts(left, right, left_pairs, scratch_, lc_, &left_changed, &right_changed);
    find_contacts(right, left, right_pairs, scratch_, rc_, &right_changed, &left_changed);
    if (lc_.empty() && rc_.empty()) return {reverted_count, 0};

    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0);
    std::vector<char> involved(n, 0);
    auto link_up = [&](const std::vector<contact_point>& cs, const classic::body& links, int mass_base, int link_base) {
      for (const contact_point& c : cs) {
        const classic::link& s = link_at(links, c.link);
        const int m = mass_base + static_cast<int>(c.mass), a = link_base + s.a, b = link_base + s.b;
        unite(parent_, m, a);
        unite(parent_, m, b);
        involved[m] = involved[a] = involved[b] = 1;
      }
    };
    link_up(lc_, right, 0, nl);
    link_up(rc_, left, nl, 0);

    int newly = 0;
    for (int i = 0; i < n; ++i) {
      if (!involved[i]) continue;
      classic::body& b = i < nl ? left : right;
      const std::size_t k = static_cast<std::size_t>(i < nl ? i : i - nl);
      b.x[k] = b.old_x[k];
      b.y[k] = b.old_y[k];
      (i < nl ? left_changed : right_changed)[k] = 1;
      if (!reverted_[i]) ++newly;
      reverted_[i] = 1;
    }
    reverted_count += newly;
    // Only a crossing among masses that never moved can survive a round with
    // nothing new to revert, and the start of the frame had none: report it
    // rather than loop.
    if (newly == 0) return {reverted_count, static_cast<int>(lc_.size() + rc_.size())};
    // Mean velocity per group; each model's part summed on its own, then added,
    // so that swapping the models gives the same numbers.
    std::vector<double> lsx(n, 0.0), lsy(n, 0.0), rsx(n, 0.0), rsy(n, 0.0);
    std::vector<int> size(n, 0);
    for (int i = 0; i < n; ++i) {
      if (!involved[i]) continue;
      const int r = find_root(parent_, i);
      ++size[r];
      if (i < nl) {
        lsx[r] += left.vx[i];
        lsy[r] += left.vy[i];
      } else {
        rsx[r] += right.vx[i - nl];
        rsy[r] += right.vy[i - nl];
      }
    }
    for (int i = 0; i < n; ++i) {
      if (!involved[i]) continue;
      const int r = find_root(parent_, i);
      const double vx = (lsx[r] + rsx[r]) / size[r], vy = (lsy[r] + rsy[r]) / size[r];
      classic::body& b = i < nl ? left : right;
      const std::size_t k = static_cast<std::size_t>(i < nl ? i : i - nl);
      b.vx[k] = vx;
      b.vy[k] = vy;
    }
  }
}

}  // namespace soda::arena
