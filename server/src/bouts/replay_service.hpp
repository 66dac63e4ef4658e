// GET /api/bouts/{id}/replay: a replay is not stored but played again from the
// bout's row (models, rule set, settings) on a worker, recorded, and checked
// against the stored trajectory hash. A different hash is an error, never a
// silently different replay. Recent replays are served from the cache.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "bouts/model_cache.hpp"
#include "bouts/replay_cache.hpp"
#include "bouts/worker_pool.hpp"
#include "storage/store.hpp"

namespace soda::server::bouts {

enum class replay_failure {
  not_found,       // no such bout
  not_finished,    // queued, running or failed
  engine_changed,  // played by another engine version
  mismatch,        // the replay's hash differs from the stored one
  error,           // the models no longer load, or the engine threw
};

struct replay_outcome {
  replay_bytes bytes;  // set on success
  std::optional<replay_failure> failure;
  std::string message;
};

class replay_service {
 public:
  replay_service(storage::store& store, model_cache& models, worker_pool& pool,
                 replay_cache& cache)
      : store_(store), models_(models), pool_(pool), cache_(cache) {}

  // Calls `done` exactly once: inline when the answer needs no bout, else from
  // a worker thread.
  void fetch(storage::row_id bout, std::function<void(replay_outcome)> done);

 private:
  storage::store& store_;
  model_cache& models_;
  worker_pool& pool_;
  replay_cache& cache_;
};

}  // namespace soda::server::bouts
