#include "bouts/replay_service.hpp"

#include <spdlog/spdlog.h>

#include "bouts/bout_runner.hpp"
#include "soda/replay.hpp"

namespace soda::server::bouts {

void replay_service::fetch(storage::row_id id, std::function<void(replay_outcome)> done) {
  if (auto hit = cache_.find(id)) return done({std::move(hit), std::nullopt, {}});
  auto bout = store_.bout(id);
  if (!bout) return done({nullptr, replay_failure::not_found, "there is no bout " + std::to_string(id)});
  if (bout->status != "done") {
    return done({nullptr, replay_failure::not_finished,
                 "bout " + std::to_string(id) + " is " + bout->status + ", so it has no replay"});
  }
  if (bout->engine_version != engine_version) {
    return done({nullptr, replay_failure::engine_changed,
                 "bout " + std::to_string(id) + " was played by " +
                     bout->engine_version.value_or("an unknown engine") + ", not " +
                     std::string(engine_version)});
  }
  pool_.post([this, bout = std::move(*bout), done = std::move(done)] {
    try {
      const auto left = models_.get(bout.spec.left_id);
      const auto right = models_.get(bout.spec.right_id);
      soda::replay_recorder recorder;
      const auto result = play(bout.spec, *left, *right, &recorder);
      const auto hash = hash_hex(result.trajectory_hash);
      if (hash != bout.result->trajectory_hash) {
        spdlog::error("bout {}: replay hash {} differs from the stored {}", bout.id, hash,
                      bout.result->trajectory_hash);
        return done({nullptr, replay_failure::mismatch,
                     "bout " + std::to_string(bout.id) + " played again to trajectory hash " + hash +
                         ", not the stored " + bout.result->trajectory_hash});
      }
      auto bytes = std::make_shared<const std::vector<std::uint8_t>>(recorder.bytes());
      cache_.insert(bout.id, bytes);
      done({std::move(bytes), std::nullopt, {}});
    } catch (const std::exception& e) {
      done({nullptr, replay_failure::error, e.what()});
    }
  });
}

}  // namespace soda::server::bouts
