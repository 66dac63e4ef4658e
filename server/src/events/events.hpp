// What happened, told after it is stored: the events a component publishes
// once its write has committed, for whoever keeps something that the write
// makes stale (a cache, a refit, a waiting viewer, a sleeping thread).
//
// Invariants:
// - An event follows its write, never precedes it: a subscriber that reads
//   the store on an event sees the change. An event that does not arrive
//   loses nothing stored; it only leaves a cache stale until the next one
//   (every cache here is also bounded by a poll or a rebuild).
// - Events carry ids and plain records (storage/records.hpp), never pointers
//   or references into a session, a thread or a cache: the same event can
//   be serialised and arrive from another process (PostgreSQL LISTEN/NOTIFY,
//   events/postgres_relay.hpp) and mean the same thing.
// - Events are facts about the database, not requests: a subscriber decides
//   what to do; a publisher does not know who listens (events/bus.hpp).
#pragma once

#include <optional>
#include <string_view>
#include <variant>

#include "storage/records.hpp"

namespace soda::server::events {

// A bout's result, or its failure, is stored (`bout.status` is "done" or
// "failed"). Published by the worker pool: for a broadcast bout once its
// last frame is due and its result has been stored.
struct bout_stored {
  storage::bout_record bout;     // as stored: status, result or error
  bool match_completed = false;  // its match's outcome was stored with it
};

// A broadcast bout's frames began to go out (`bout.broadcast_start` is
// stored). Published by the worker that plays it, once the start is stored
// and its own broadcast runs; other nodes play the bout themselves and show
// it from that start (live/live_service.hpp). Its result follows as
// bout_stored, once the broadcast's last frame is due.
struct broadcast_started {
  storage::bout_record bout;
};

// Bouts were queued (a challenge, a league round): a worker may claim them.
struct bouts_queued {
  int count = 1;
};

enum class model_change {
  uploaded,           // an upload, an import or a seed file
  retired,            // its pending ladder matches were voided with it
  natural_direction,  // its solo run's direction was stored (once per model)
};
struct model_changed {
  storage::row_id model_id = 0;
  model_change change = model_change::uploaded;
};

enum class league_change {
  created,
  entered,   // a model joined an open league
  advanced,  // a scheduler pass started, cancelled or finished seasons or created round bouts
};
struct league_changed {
  std::optional<storage::row_id> league_id;  // nothing for `advanced` (a pass over every league)
  league_change change = league_change::created;
};

// The ladder's stored ratings or its bookings changed: what GET /api/ladder
// shows is stale.
enum class ladder_change {
  refit,   // ratings written back
  booked,  // matches booked (the progress counts changed)
};
struct ladder_changed {
  ladder_change change = ladder_change::refit;
};

using event = std::variant<bout_stored, bouts_queued, model_changed, league_changed, ladder_changed,
                           broadcast_started>;

// For logs: "bout_stored", "model_changed", ...
std::string_view name_of(const event& e);

}  // namespace soda::server::events
