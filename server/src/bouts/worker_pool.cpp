#include "bouts/worker_pool.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include "bouts/bout_runner.hpp"
#include "ladder/match_completion.hpp"
#include "storage/bouts.hpp"
#include "utc_time.hpp"

namespace soda::server::bouts {

namespace {

// A job (a replay, a broadcast's stored result) that throws is logged and counted; the worker goes on with the next. A job that
// was to answer a request and threw leaves its responder unanswered, and
// http/handler_guard answers that request with a 500.
template <class F>
void run_guarded(metrics& stats, const char* doing, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    stats.record_handler_error(failure_source::worker, false);
    spdlog::error("worker: {}: {}", doing, e.what());
  } catch (...) {
    stats.record_handler_error(failure_source::worker, false);
    spdlog::error("worker: {}: an exception that is not a std::exception", doing);
  }
}

}  // namespace

worker_pool::worker_pool(storage::database& db, model_cache& models, metrics& m,
                         events::bus& events, const lease_keeper& leases, pool_settings settings,
                         broadcaster* live, ladder_booker book_ladder)
    : db_(db),
      models_(models),
      metrics_(m),
      events_(events),
      leases_(leases),
      settings_(settings),
      broadcaster_(live),
      book_ladder_(std::move(book_ladder)) {
  if (settings_.pending_ladder_matches <= 0) settings_.pending_ladder_matches = 2 * settings_.threads;
}

worker_pool::~worker_pool() { stop(); }

void worker_pool::start() {
  for (int i = 0; i < settings_.threads; ++i) threads_.emplace_back([this] { work(); });
}

void worker_pool::stop() {
  {
    std::scoped_lock lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
  std::deque<std::function<void()>> left;
  {
    std::scoped_lock lock(mutex_);
    left.swap(jobs_);
  }
  for (auto& job : left) run_guarded(metrics_, "job", job);
}

void worker_pool::wake() {
  {
    std::scoped_lock lock(mutex_);
    woken_ = true;
  }
  cv_.notify_all();
}

void worker_pool::post(std::function<void()> job) {
  {
    std::scoped_lock lock(mutex_);
    if (!stopping_) {
      jobs_.push_back(std::move(job));
      job = nullptr;
    }
  }
  if (job) {
    run_guarded(metrics_, "job", job);  // stopping: run it here rather than drop it
  } else {
    cv_.notify_one();
  }
}

void worker_pool::work() {
  while (true) {
    std::function<void()> job;
    {
      std::scoped_lock lock(mutex_);
      if (stopping_) return;
      if (!jobs_.empty()) {
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
    }
    if (job) {
      run_guarded(metrics_, "job", job);
      continue;
    }
    try {
      if (run_one_bout()) continue;
      if (settings_.ladder && book_ladder_ && book_ladder_(settings_.pending_ladder_matches) > 0) {
        continue;
      }
    } catch (const std::exception& e) {
      metrics_.record_handler_error(failure_source::worker, false);
      spdlog::error("worker: {}", e.what());
    }
    std::unique_lock lock(mutex_);
    // The timeout covers work that arrives without a wake(): another process
    // writing the same database, or a ladder pair freed by a finished match.
    cv_.wait_for(lock, std::chrono::seconds(1),
                 [this] { return stopping_ || woken_ || !jobs_.empty(); });
    woken_ = false;
  }
}

bool worker_pool::run_one_bout() {
  const bool live_ok = broadcaster_ != nullptr && broadcaster_->has_room();
  // Counted before the claim commits, so the keeper never skips a renewal
  // this bout needs.
  ++holding_;
  std::optional<storage::bout_record> bout;
  try {
    bout = db_.write([this, live_ok](storage::sql::transaction& t) {
      return storage::bouts::claim_next(t, live_ok, {leases_.settings().holder, leases_.deadline_from_now()},
                                        utc_now_text());
    });
  } catch (...) {
    --holding_;  // nothing was claimed
    throw;
  }
  if (!bout) {
    --holding_;
    return false;
  }
  ++running_;
  const auto started = std::chrono::steady_clock::now();
  std::optional<storage::stored_result> stored;
  std::string error;
  std::unique_ptr<broadcaster::recording> recording;
  try {
    const auto left = models_.get(bout->spec.left_id);
    const auto right = models_.get(bout->spec.right_id);
    if (bout->spec.live && broadcaster_ != nullptr) {
      recording = broadcaster_->record(*bout);
      stored = to_stored(play(bout->spec, *left, *right, recording.get()));
    } else {
      stored = to_stored(play(bout->spec, *left, *right));
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - started;
  --running_;
  if (stored && recording) {
    spdlog::debug("bout {} ({} v {}) played in {:.1f} ms; broadcasting", bout->id, bout->left_name,
                  bout->right_name, wall.count() * 1e3);
    try {
      // Stored first, so every node paces the bout from the same start; a
      // requeued broadcast keeps the start it had.
      const auto start = db_.write(storage::bouts::start_broadcast, bout->id, leases_.settings().holder,
                                   utc_now_text());
      if (!start) {
        spdlog::warn("bout {}: no longer this process's; it is not broadcast from here", bout->id);
        --holding_;
        return true;
      }
      bout->broadcast_start = *start;
      recording->broadcast(*start, [this, b = *bout, stored, wall]() mutable {
        post([this, b = std::move(b), stored, wall]() mutable { settle(std::move(b), stored, {}, wall); });
      });
      events_.publish(events::broadcast_started{*bout});
      return true;
    } catch (const std::exception& e) {
      spdlog::error("bout {}: cannot broadcast ({}); its result is stored at once", bout->id, e.what());
    }
  }
  settle(std::move(*bout), stored, std::move(error), wall);
  return true;
}

void worker_pool::settle(storage::bout_record bout, std::optional<storage::stored_result> stored,
                         std::string error, std::chrono::duration<double> wall) {
  // However this ends, the bout is no longer ours to renew: stored, taken
  // by another node, or (the write failed) left to its lease's end.
  struct release_hold {
    std::atomic<int>& held;
    ~release_hold() { --held; }
  } released{holding_};
  const std::string& holder = leases_.settings().holder;
  bool done = false;
  bool match_completed = false;
  std::vector<storage::bout_record> cancelled;
  try {
    if (stored) {
      const auto outcome = ladder::finish_bout(db_, bout.id, holder, *stored, std::string(engine_version));
      if (outcome) {
        done = true;
        match_completed = outcome->match_completed.has_value();
        bout.status = storage::bout_status::done;
        bout.result = stored;
      } else {
        // Its lease ran out (this process stalled, or lost the database for
        // longer than a lease) and another node has it, or it was cancelled.
        spdlog::warn("bout {}: no longer this process's to finish; this result was not stored", bout.id);
        return;
      }
    } else {
      spdlog::error("bout {} failed: {}", bout.id, error);
      auto failed = ladder::fail_bout(db_, bout.id, holder, error, settings_.pairing_attempts);
      if (!failed) {
        spdlog::warn("bout {}: no longer this process's; its failure was not stored", bout.id);
        return;
      }
      cancelled = std::move(failed->cancelled);
      bout.status = storage::bout_status::failed;
      bout.error = error;
    }
  } catch (const std::exception& e) {
    spdlog::error("bout {}: cannot store its result: {}", bout.id, e.what());
    return;
  }
  metrics_.record_bout(storage::to_string(bout.spec.kind), done, wall, bout.spec.seconds);
  spdlog::debug("bout {} ({} {} v {}) {} in {:.1f} ms", bout.id, storage::to_string(bout.spec.kind),
                bout.left_name, bout.right_name, storage::to_string(bout.status), wall.count() * 1e3);
  events_.publish(events::bout_stored{std::move(bout), match_completed});
  for (auto& c : cancelled) events_.publish(events::bout_stored{std::move(c), false});
}

}  // namespace soda::server::bouts
