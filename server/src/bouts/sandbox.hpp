// Where previews and evaluations are played: two bounded queues of their own
// (the replay_queue class: threads, a bound on jobs waiting, a lower OS
// priority, cancel on stop), apart from the bout workers, so neither can delay
// a ladder bout by queueing in front of it:
// - previews: someone is watching the editor, so their threads run at the
//   workers' priority (nice 0); a preview is short (at most 20 s of bout and
//   the 60 s solo run that finds a new model's direction) and rate-limited
//   per account and per address (http/edge_limits, api).
// - evaluations: up to 16 x 16 matches of up to 60 s each, minutes of CPU, so
//   they run on threads at nice 10 (the scheduler then gives the workers about
//   ten times their share), one at a time by default, with a short queue.
// A full queue answers `busy` and a stopping server `stopping` (503 with
// Retry-After, like the replays); a running job is cancelled at its next
// frame on stop. Models by id come from the model cache on the sandbox thread
// (parsing and a first natural-direction run are CPU work). Nothing is stored.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bouts/model_cache.hpp"
#include "bouts/replay_queue.hpp"
#include "bouts/sandbox_bouts.hpp"

namespace soda::server::bouts {

enum class sandbox_failure {
  busy,      // the queue is full
  stopping,  // the server is stopping
  error,     // a stored model no longer loads, or the engine threw
};

template <class T>
struct sandbox_outcome {
  std::optional<T> value;  // set on success
  std::optional<sandbox_failure> failure;
  std::string message;
};

struct preview_job {
  std::shared_ptr<const soda::model> model;  // from the request's body, or
  std::optional<storage::row_id> model_id;   // a stored model
  std::optional<storage::row_id> opponent_id;
  preview_settings settings;
};

struct evaluation_job {
  std::vector<std::shared_ptr<const soda::model>> candidates;
  std::vector<storage::row_id> opponents;
  evaluation_settings settings;
};

class sandbox {
 public:
  sandbox(model_cache& models, replay_queue& previews, replay_queue& evaluations)
      : models_(models), previews_(previews), evaluations_(evaluations) {}

  // Each calls `done` exactly once: inline when refused, else from a sandbox
  // thread or the stopping thread.
  void preview(preview_job job, std::function<void(sandbox_outcome<preview_output>)> done);
  void evaluate(evaluation_job job,
                std::function<void(sandbox_outcome<std::vector<candidate_evaluation>>)> done);

 private:
  sandbox_model stored(storage::row_id id);

  model_cache& models_;
  replay_queue& previews_;
  replay_queue& evaluations_;
};

}  // namespace soda::server::bouts
