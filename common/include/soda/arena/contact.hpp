// Contacts of the arena rules: a mass of one model passing through a spring or
// muscle of the other during the frame (soda/crossing.hpp), found for both
// models from the same start- and end-of-frame state, so neither side is
// handled first.
#pragma once

#include <cstdint>
#include <vector>

#include "soda/classic/body.hpp"
#include "soda/swept_pairs.hpp"

namespace soda::arena {

struct contact_point {
  std::uint32_t mass;  // in the model the list belongs to
  std::uint32_t link;  // of the other model
  double t;            // when in the frame
  double s;            // where along the link
  int side;            // the mass's side of the link before the frame (+1/-1)
};

// Contacts of `masses` against the links of `links`, ordered by mass, then link.
// With `mass_changed` and `link_changed` (flags per mass of each body), only
// pairs in which one of the three masses is flagged are tested: the others are
// known from an earlier search of the same frame.
void find_contacts(const classic::body& masses, const classic::body& links, swept_pairs& pairs,
                   std::vector<mass_link_pair>& scratch, std::vector<contact_point>& out,
                   const std::vector<char>* mass_changed = nullptr,
                   const std::vector<char>* link_changed = nullptr);

}  // namespace soda::arena
