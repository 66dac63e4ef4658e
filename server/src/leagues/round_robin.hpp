// The fixtures of a double round robin by the circle method. Pure: entrant
// indices in, rounds out, the same output for the same n on every run.
//
// Order: with n entrants (one more, a bye, when n is odd) there are
// 2 * (n' - 1) rounds; round r of the second half is round r of the first
// with the sides swapped, so every ordered pair (left, right) is played
// exactly once and nobody plays twice in a round. The entrant drawn against
// the bye sits the round out and appears in no pairing.
#pragma once

#include <vector>

namespace soda::server::leagues {

struct pairing {
  int left = 0, right = 0;  // indices into the entrants
};

using round = std::vector<pairing>;

// Empty for fewer than 2 entrants.
std::vector<round> double_round_robin(int entrants);

}  // namespace soda::server::leagues
