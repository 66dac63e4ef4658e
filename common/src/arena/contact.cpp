#include "soda/arena/contact.hpp"

#include "soda/crossing.hpp"

namespace soda::arena {

void find_contacts(const classic::body& masses, const classic::body& links, swept_pairs& pairs,
                   std::vector<mass_link_pair>& scratch, std::vector<contact_point>& out,
                   const std::vector<char>* mass_changed, const std::vector<char>* link_changed) {
  out.clear();
  pairs.find(masses, links, scratch);
  for (const auto& c : scratch) {
    const classic::link& s = link_at(links, c.link);
    if (mass_changed && !(*mass_changed)[c.mass] && !(*link_changed)[s.a] && !(*link_changed)[s.b]) continue;
    const moving_point p = path_of(masses, c.mass);
    const moving_point a = path_of(links, s.a);
    const moving_point b = path_of(links, s.b);
    if (const auto x = find_crossing(p, a, b)) out.push_back({c.mass, c.link, x->t, x->s, x->side_before});
  }
}

}  // namespace soda::arena
