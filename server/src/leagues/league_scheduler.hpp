// The thread that moves leagues along (docs/leagues.md). It sleeps until the
// next season start or round due time, a notify() (app.cpp sends one when a
// league bout's result is stored, or a league is created or entered), or one
// second, whichever comes first, then runs one pass of the season machine
// (season_machine.hpp). The one-second poll covers whatever changes without a
// notify: a result stored by another process. After a pass that changed
// something it publishes league_changed (advanced), and bouts_queued for
// round bouts.
//
// All its work is database calls on its own thread, never on IO or worker
// threads. Progress is read from stored results only, so it does not matter
// how or when a bout's result gets stored. Each pass is one transaction, so
// a crash leaves either all or none of it, and a restart resumes from the
// database: a round that fell due while the server was down starts on the
// first pass.
#pragma once

#include <condition_variable>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>

#include "events/bus.hpp"
#include "storage/database.hpp"

namespace soda::server::leagues {

class league_scheduler {
 public:
  // Events are published on the scheduler's thread. A pass runs only while
  // `may_run` says so (on a fleet: while this node holds the scheduler's
  // node lock); nothing means always.
  league_scheduler(storage::database& db, events::bus& events, std::function<bool()> may_run = {});
  ~league_scheduler();
  league_scheduler(const league_scheduler&) = delete;
  league_scheduler& operator=(const league_scheduler&) = delete;

  void start();
  // Idempotent; returns once the thread has finished its pass.
  void stop();
  // Cheap and safe from any thread, also before start() and after stop().
  void notify();

 private:
  void loop();
  // One scheduling pass; how long until the next.
  std::chrono::milliseconds pass();

  storage::database& db_;
  events::bus& events_;
  std::function<bool()> may_run_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  bool notified_ = false;
  std::thread thread_;
};

}  // namespace soda::server::leagues
