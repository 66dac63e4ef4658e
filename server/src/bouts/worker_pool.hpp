// The threads that play bouts. IO threads never do: they enqueue rows or post
// jobs here. Each worker loops: run a posted job (storing a broadcast bout's
// result) if there is one, else claim the next queued bout (by
// priority, then id), play it and write its result; with nothing queued, ask
// the ladder to book matches; with nothing to book, sleep until woken (an
// upload, a retirement, queued bouts: app.cpp wakes it on those events), checking the queue once a second
// meanwhile, which costs one indexed query: an idle server uses next to no CPU.
// Replays do not run here but on their own threads (replay_queue.hpp), so
// they never delay a bout.
//
// Each claim is a lease in this process's name (lease_keeper.hpp, which
// renews it), and a result is stored only while the lease is still ours.
// stop() lets every worker finish the bout in its hands, so a graceful stop
// never loses work; a bout interrupted by a crash goes back to the queue when
// its lease ends, or at once when the next process starts on a database only
// it uses.
//
// After storing a result (or a failure) the worker publishes bout_stored on
// the bus and runs its subscribers itself (events/bus.hpp): a broadcast
// bout's result is stored and told by a posted job, on a worker too.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bouts/broadcaster.hpp"
#include "bouts/lease_keeper.hpp"
#include "bouts/model_cache.hpp"
#include "events/bus.hpp"
#include "metrics.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

struct pool_settings {
  int threads = 1;
  bool ladder = true;  // book ladder matches when idle
  int pending_ladder_matches = 0;  // 0: 2 per thread
  int pairing_attempts = 3;        // a failed leg's pairing: matches booked before it fails
};

class worker_pool {
 public:
  // Books ladder matches up to the given number pending and returns how many
  // it booked; called on a worker when the queue is empty.
  using ladder_booker = std::function<int(int pending_target)>;

  // `live` is where live bouts go (nothing: they are played straight); it
  // and `book_ladder` are used from start() on, not before.
  worker_pool(storage::database& db, model_cache& models, metrics& m, events::bus& events,
              const lease_keeper& leases, pool_settings settings, broadcaster* live,
              ladder_booker book_ladder);
  ~worker_pool();
  worker_pool(const worker_pool&) = delete;
  worker_pool& operator=(const worker_pool&) = delete;

  void start();
  // Idempotent; blocks until every worker has finished its current bout.
  void stop();
  // New rows in the queue.
  void wake();
  // A short job (storing a result), run ahead of queued bouts. Jobs still
  // waiting at stop() run on the stopping thread, so none is dropped.
  void post(std::function<void()> job);
  int running() const { return running_.load(); }
  // Ladder matches the pool keeps booked ahead.
  int pending_target() const { return settings_.pending_ladder_matches; }
  // Bouts claimed and not yet settled: playing, or broadcasting their result.
  int holding() const { return holding_.load(); }

 private:
  void work();
  bool run_one_bout();
  // Stores a played bout's result (or its failure), then publishes bout_stored.
  void settle(storage::bout_record bout, std::optional<storage::stored_result> stored,
              std::string error, std::chrono::duration<double> wall);

  storage::database& db_;
  model_cache& models_;
  metrics& metrics_;
  events::bus& events_;
  const lease_keeper& leases_;
  pool_settings settings_;
  broadcaster* broadcaster_;
  ladder_booker book_ladder_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  bool woken_ = false;
  std::atomic<int> running_{0};
  std::atomic<int> holding_{0};
  std::vector<std::thread> threads_;
};

}  // namespace soda::server::bouts
