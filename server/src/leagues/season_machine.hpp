// The league state machine (docs/leagues.md): one pass does whatever is due
// at `now`, on the transaction it is given, through storage's league and
// bout tables. In order: open seasons whose start time has come start (their
// fixtures written, a double round robin of the active entrants) or are
// cancelled (fewer than 2); running seasons get the bouts of each round that
// is due once the round before it is over, or end when their last round is
// over; a recurring season that ends or is cancelled is followed by the next.
//
// A fixture's bout is inserted and linked in the same transaction, and only
// while the link is empty, so a pass repeated (a retry, a restart) creates
// nothing twice. Every decision in a pass sees the same `now`.
#pragma once

#include <optional>

#include "storage/database.hpp"
#include "utc_time.hpp"

namespace soda::server::leagues {

struct league_progress {
  int bouts_created = 0;
  int seasons_changed = 0;                 // started, cancelled, finished or opened
  std::optional<double> next_due_seconds;  // from now, to the next start or round due
};

league_progress advance_leagues(storage::sql::transaction& t, utc_ms now);
// One pass in one write transaction, at the clock's now.
league_progress advance_leagues(storage::database& db);

}  // namespace soda::server::leagues
