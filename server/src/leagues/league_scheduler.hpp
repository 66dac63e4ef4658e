// The thread that moves leagues along (docs/leagues.md). It sleeps until the
// next season start or round due time, a notify() (the app sends one when a
// league bout's result is stored), or one second, whichever comes first, then
// runs one pass of the season machine (season_machine.hpp). The one-second poll covers whatever
// changes without a notify: a league created or entered over HTTP, a result
// stored by another path.
//
// All its work is database calls on its own thread, never on IO or worker
// threads. Progress is read from stored results only, so it does not matter
// how or when a bout's result gets stored. Each pass is one transaction, so
// a crash leaves either all or none of it, and a restart resumes from the
// database: a round that fell due while the server was down starts on the
// first pass.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "storage/database.hpp"

namespace soda::server::leagues {

class league_scheduler {
 public:
  // `bouts_created` is called on the scheduler's thread after a pass
  // created bouts (to wake the workers).
  league_scheduler(storage::database& db, std::function<void()> bouts_created);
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

  storage::database& db_;
  std::function<void()> bouts_created_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  bool notified_ = false;
  std::thread thread_;
};

}  // namespace soda::server::leagues
