#include "bouts/sandbox.hpp"

#include <spdlog/spdlog.h>

namespace soda::server::bouts {
namespace {

// Posts `run` (whose result goes to `done`) or answers why not.
template <class T, class Run>
void post_or_refuse(replay_queue& queue, const char* what, Run run,
                    std::function<void(sandbox_outcome<T>)> done) {
  auto shared_done = std::make_shared<std::function<void(sandbox_outcome<T>)>>(std::move(done));
  replay_queue::job j{
      [run = std::move(run), shared_done, what](const std::atomic<bool>& cancel) {
        sandbox_outcome<T> out;
        try {
          out.value = run(cancel);
        } catch (const sandbox_cancelled&) {
          out.failure = sandbox_failure::stopping;
          out.message = "the server is stopping";
        } catch (const std::exception& e) {
          spdlog::error("{}: {}", what, e.what());
          out.failure = sandbox_failure::error;
          out.message = std::string(what) + " failed: " + e.what();
        }
        (*shared_done)(std::move(out));
      },
      [shared_done] {
        (*shared_done)({std::nullopt, sandbox_failure::stopping, "the server is stopping"});
      }};
  if (queue.try_post(std::move(j))) return;
  if (queue.stopping()) {
    return (*shared_done)({std::nullopt, sandbox_failure::stopping, "the server is stopping"});
  }
  (*shared_done)({std::nullopt, sandbox_failure::busy,
                  "the server has as many " + std::string(what) +
                      "s waiting as it takes; try again in a few seconds"});
}

}  // namespace

sandbox_model sandbox::stored(storage::row_id id) {
  auto cached = models_.get(id);
  // An aliasing pointer: the model lives as long as its cache entry is held.
  std::shared_ptr<const soda::model> m(cached, &cached->model);
  return {std::move(m), cached->natural_direction};
}

void sandbox::preview(preview_job job, std::function<void(sandbox_outcome<preview_output>)> done) {
  auto run = [this, job = std::move(job)](const std::atomic<bool>& cancel) {
    const auto subject = job.model ? with_natural_direction(job.model) : stored(*job.model_id);
    std::optional<sandbox_model> opponent;
    if (job.opponent_id) opponent = stored(*job.opponent_id);
    return play_preview(subject, opponent ? &*opponent : nullptr, job.settings, cancel);
  };
  post_or_refuse<preview_output>(previews_, "preview", std::move(run), std::move(done));
}

void sandbox::evaluate(evaluation_job job,
                       std::function<void(sandbox_outcome<std::vector<candidate_evaluation>>)> done) {
  auto run = [this, job = std::move(job)](const std::atomic<bool>& cancel) {
    std::vector<sandbox_model> candidates;
    for (const auto& c : job.candidates) {
      if (cancel.load()) throw sandbox_cancelled{};
      candidates.push_back(with_natural_direction(c));
    }
    std::vector<evaluation_opponent> opponents;
    for (const auto id : job.opponents) opponents.push_back({id, stored(id)});
    return bouts::evaluate(candidates, opponents, job.settings, cancel);
  };
  post_or_refuse<std::vector<candidate_evaluation>>(evaluations_, "evaluation", std::move(run),
                                                    std::move(done));
}

}  // namespace soda::server::bouts
