// The last line against tunnelling. After the contact solver, any mass still
// found passing through a link of the other model is put back, with that
// link's ends, where the three were at the start of the frame (a state known
// to be free of crossings), and each group of masses so stuck together moves
// on with its mean velocity (momentum kept). Repeats until no crossing is
// left; each round reverts at least one more mass, so it ends.
#pragma once

#include <vector>

#include "soda/arena/contact.hpp"
#include "soda/classic/body.hpp"

namespace soda::arena {

class failsafe {
 public:
  struct outcome {
    int reverted = 0;   // masses put back
    int remaining = 0;  // crossings left by the final search (0 unless a round could revert nothing)
  };
  // `left_pairs` and `right_pairs` last searched these bodies this frame.
  // `left_changed`/`right_changed` flag the masses moved since that search
  // (and those of its contacts): only pairs with a flagged mass can have
  // changed, so only those are searched again.
  outcome resolve(classic::body& left, classic::body& right, swept_pairs& left_pairs, swept_pairs& right_pairs,
                  std::vector<char>& left_changed, std::vector<char>& right_changed);

 private:
  std::vector<mass_link_pair> scratch_;
  std::vector<contact_point> lc_, rc_;
  std::vector<int> parent_;
  std::vector<char> reverted_;
};

}  // namespace soda::arena
