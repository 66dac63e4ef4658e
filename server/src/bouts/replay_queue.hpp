// The replays' own threads and bounded queue, kept apart from the bout
// workers so that a replay never delays a bout.
//
// Why a pool of its own rather than jobs on the workers: a replay of a
// limit-sized bout costs seconds of CPU and anyone may ask for one, while a
// bout is what the ladder and the challengers wait for. So replays queue
// here, at most `queue` of them (then the caller answers 503 with
// Retry-After), run on `threads` threads (default 1) whose OS priority is
// lowered by `nice` (setpriority on the thread id, Linux): when workers and
// replays both want the CPU, the scheduler gives the workers roughly ten
// times the share at nice 10. A queue per pool rather than per client,
// because the per-address rate limits (http/rate_limiter) bound each client
// first.
//
// stop() does not wait for the queue: queued jobs get their `refuse` call
// (the service answers 503 `stopping`), and the running ones see their
// cancel flag, which the replay's frame sink checks every frame.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace soda::server::bouts {

struct replay_queue_settings {
  int threads = 1;
  int queue = 16;  // jobs waiting, not counting the running ones
  int nice = 10;   // added to the process's niceness for these threads
};

class replay_queue {
 public:
  struct job {
    // Runs on a replay thread; `cancel` turns true when the server stops.
    std::function<void(const std::atomic<bool>& cancel)> run;
    // Instead of run, when the server stops before the job started.
    std::function<void()> refuse;
  };

  explicit replay_queue(replay_queue_settings settings);
  ~replay_queue();
  replay_queue(const replay_queue&) = delete;
  replay_queue& operator=(const replay_queue&) = delete;

  void start();
  // False when the queue is full or stopping: the job is not taken.
  bool try_post(job j);
  // Idempotent. Refuses the queued jobs, cancels the running ones, joins.
  void stop();
  int queued() const;
  bool stopping() const;
  const replay_queue_settings& settings() const { return settings_; }

 private:
  void work();

  replay_queue_settings settings_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<job> jobs_;
  bool stopping_ = false;
  std::atomic<bool> cancel_{false};
  std::vector<std::thread> threads_;
};

}  // namespace soda::server::bouts
