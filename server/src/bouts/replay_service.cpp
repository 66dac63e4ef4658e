#include "bouts/replay_service.hpp"

#include <spdlog/spdlog.h>

#include "bouts/bout_runner.hpp"
#include "soda/replay.hpp"
#include "storage/bouts.hpp"

namespace soda::server::bouts {
namespace {

struct replay_cancelled {};
struct replay_too_large {};

// The recorder, stopping the engine at the next frame once the server stops:
// a limit-sized replay is seconds of CPU that nobody will receive.
class cancellable_recorder : public soda::frame_sink {
 public:
  cancellable_recorder(const std::atomic<bool>& cancel, std::size_t max_bytes)
      : cancel_(cancel), max_bytes_(max_bytes) {}
  void begin(const soda::bout_setup& s) override { inner_.begin(s); }
  void frame(const soda::frame_view& v) override {
    if (cancel_.load(std::memory_order_relaxed)) throw replay_cancelled{};
    if (inner_.bytes().size() > max_bytes_) throw replay_too_large{};
    inner_.frame(v);
  }
  void end(const soda::bout_result& r) override { inner_.end(r); }
  const std::vector<std::uint8_t>& bytes() const { return inner_.bytes(); }

 private:
  const std::atomic<bool>& cancel_;
  std::size_t max_bytes_;
  soda::replay_recorder inner_;
};

// Any sink, stopped at the next frame once the server stops.
class cancellable_sink : public soda::frame_sink {
 public:
  cancellable_sink(const std::atomic<bool>& cancel, soda::frame_sink& inner) : cancel_(cancel), inner_(inner) {}
  void begin(const soda::bout_setup& s) override { inner_.begin(s); }
  void frame(const soda::frame_view& v) override {
    if (cancel_.load(std::memory_order_relaxed)) throw replay_cancelled{};
    inner_.frame(v);
  }
  void end(const soda::bout_result& r) override { inner_.end(r); }

 private:
  const std::atomic<bool>& cancel_;
  soda::frame_sink& inner_;
};

}  // namespace

void replay_service::rehearse(const storage::bout_record& bout, std::shared_ptr<soda::frame_sink> sink,
                              std::function<void(replay_outcome)> done) {
  auto answer_once = std::make_shared<std::function<void(replay_outcome)>>(std::move(done));
  replay_queue::job j{
      [this, bout, sink, answer_once](const std::atomic<bool>& cancel) {
        try {
          const auto left = models_.get(bout.spec.left_id);
          const auto right = models_.get(bout.spec.right_id);
          cancellable_sink guarded(cancel, *sink);
          play(bout.spec, *left, *right, &guarded);
          (*answer_once)({nullptr, std::nullopt, {}});
        } catch (const replay_cancelled&) {
          (*answer_once)({nullptr, replay_failure::stopping, "the server is stopping"});
        } catch (const std::exception& e) {
          (*answer_once)({nullptr, replay_failure::error, e.what()});
        }
      },
      [answer_once] { (*answer_once)({nullptr, replay_failure::stopping, "the server is stopping"}); }};
  if (queue_.try_post(std::move(j))) return;
  if (queue_.stopping()) return (*answer_once)({nullptr, replay_failure::stopping, "the server is stopping"});
  (*answer_once)({nullptr, replay_failure::busy, "the replay queue is full"});
}

void replay_service::fetch(storage::row_id id, std::function<void(replay_outcome)> done) {
  if (auto hit = cache_.find(id)) return done({std::move(hit), std::nullopt, {}});
  auto bout = db_.read(storage::bouts::find, id);
  if (!bout) return done({nullptr, replay_failure::not_found, "there is no bout " + std::to_string(id)});
  if (bout->status != storage::bout_status::done) {
    return done({nullptr, replay_failure::not_finished,
                 "bout " + std::to_string(id) + " is " + std::string(storage::to_string(bout->status)) + ", so it has no replay"});
  }
  if (bout->engine_version != engine_version) {
    return done({nullptr, replay_failure::engine_changed,
                 "bout " + std::to_string(id) + " was played by " +
                     bout->engine_version.value_or("an unknown engine") + ", not " +
                     std::string(engine_version)});
  }
  {
    std::scoped_lock lock(mutex_);
    if (auto it = waiting_.find(id); it != waiting_.end()) {
      it->second.push_back(std::move(done));  // merged with the computation under way
      return;
    }
    // Registered before the job is posted, so a request arriving meanwhile
    // joins it; and under the lock, so the job cannot answer before it is here.
    waiting_[id].push_back(std::move(done));
    replay_queue::job j{
        [this, b = *bout](const std::atomic<bool>& cancel) { compute(b, cancel); },
        [this, id] {
          answer(id, {nullptr, replay_failure::stopping, "the server is stopping"});
        }};
    if (queue_.try_post(std::move(j))) return;
    done = std::move(waiting_[id].back());
    waiting_.erase(id);
  }
  if (queue_.stopping()) return done({nullptr, replay_failure::stopping, "the server is stopping"});
  done({nullptr, replay_failure::busy,
        "the server has as many replays waiting as it takes; try again in a few seconds"});
}

int replay_service::in_flight() const {
  std::scoped_lock lock(mutex_);
  return static_cast<int>(waiting_.size());
}

void replay_service::answer(storage::row_id id, const replay_outcome& out) {
  std::vector<waiter> waiters;
  {
    std::scoped_lock lock(mutex_);
    if (auto it = waiting_.find(id); it != waiting_.end()) {
      waiters.swap(it->second);
      waiting_.erase(it);
    }
  }
  for (auto& w : waiters) w(out);
}

void replay_service::compute(const storage::bout_record& bout, const std::atomic<bool>& cancel) {
  try {
    const auto left = models_.get(bout.spec.left_id);
    const auto right = models_.get(bout.spec.right_id);
    cancellable_recorder recorder(cancel, cache_.capacity());
    const auto result = play(bout.spec, *left, *right, &recorder);
    const auto hash = hash_hex(result.trajectory_hash);
    if (hash != bout.result->trajectory_hash) {
      spdlog::error("bout {}: replay hash {} differs from the stored {}", bout.id, hash,
                    bout.result->trajectory_hash);
      return answer(bout.id, {nullptr, replay_failure::mismatch,
                              "bout " + std::to_string(bout.id) + " played again to trajectory hash " +
                                  hash + ", not the stored " + bout.result->trajectory_hash});
    }
    auto bytes = std::make_shared<const std::vector<std::uint8_t>>(recorder.bytes());
    cache_.insert(bout.id, bytes);
    answer(bout.id, {std::move(bytes), std::nullopt, {}});
  } catch (const replay_too_large&) {
    answer(bout.id, {nullptr, replay_failure::too_large,
                     "bout " + std::to_string(bout.id) + "'s replay is larger than the server's limit of " +
                         std::to_string(cache_.capacity() >> 20) + " MiB (--replay-cache-mb)"});
  } catch (const replay_cancelled&) {
    answer(bout.id, {nullptr, replay_failure::stopping, "the server is stopping"});
  } catch (const std::exception& e) {
    answer(bout.id, {nullptr, replay_failure::error, e.what()});
  }
}

}  // namespace soda::server::bouts
