// GET /api/bouts/{id}/replay: a replay is not stored but played again from the
// bout's row (models, rule set, settings) on a replay thread, recorded, and
// checked against the stored trajectory hash. A different hash is an error,
// never a silently different replay. Recent replays are served from the cache.
//
// Work budget: one computation per bout at a time. Every request for a bout
// whose replay is being computed (or waits in the queue) joins that one and is
// answered with the same bytes, so N viewers of a bout cost one replay, not N.
// Distinct bouts wait in the replay queue (replay_queue), whose bound makes a
// flood a 503 `busy` rather than a backlog; a stop answers 503 `stopping`.
//
// Memory: a replay is at most the cache's capacity (at least 128 MiB; a bout
// of two creatures at the loader's limits over 600 s records tens of MB,
// docs/server.md): one that would be larger stops being recorded at that size
// and is refused (`too_large`), so every replay served can be cached, and each
// answer shares the cached bytes instead of copying them.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bouts/model_cache.hpp"
#include "bouts/replay_cache.hpp"
#include "bouts/replay_queue.hpp"
#include "soda/frame_sink.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

enum class replay_failure {
  not_found,       // no such bout
  not_finished,    // queued, running or failed
  engine_changed,  // played by another engine version
  mismatch,        // the replay's hash differs from the stored one
  error,           // the models no longer load, or the engine threw
  too_large,       // the replay would be larger than the cache holds
  busy,            // the replay queue is full: try again later
  stopping,        // the server is stopping
};

struct replay_outcome {
  replay_bytes bytes;  // set on success
  std::optional<replay_failure> failure;
  std::string message;
};

class replay_service {
 public:
  replay_service(storage::database& db, model_cache& models, replay_queue& queue,
                 replay_cache& cache)
      : db_(db), models_(models), queue_(queue), cache_(cache) {}

  // Calls `done` exactly once: inline when the answer needs no replay thread
  // (cached, refused), else from a replay thread or the stopping thread.
  void fetch(storage::row_id bout, std::function<void(replay_outcome)> done);
  // Plays a bout that has no result yet (a broadcast that this node shows
  // while another node's worker holds the result) into `sink`, on a replay
  // thread, from the same row a worker plays it from, so the frames are the
  // worker's. Nothing to check it against yet, and nothing cached: the
  // caller keeps the frames. `done` gets no failure on success; it is called
  // once, as fetch's is. Not merged per bout: the caller plays each once.
  void rehearse(const storage::bout_record& bout, std::shared_ptr<soda::frame_sink> sink,
                std::function<void(replay_outcome)> done);
  // Bouts whose replay is being computed or queued (for tests and metrics).
  int in_flight() const;

 private:
  using waiter = std::function<void(replay_outcome)>;
  void compute(const storage::bout_record& bout, const std::atomic<bool>& cancel);
  // Hands `out` to every request waiting for the bout, and forgets them.
  void answer(storage::row_id id, const replay_outcome& out);

  storage::database& db_;
  model_cache& models_;
  replay_queue& queue_;
  replay_cache& cache_;
  mutable std::mutex mutex_;
  std::map<storage::row_id, std::vector<waiter>> waiting_;
};

}  // namespace soda::server::bouts
