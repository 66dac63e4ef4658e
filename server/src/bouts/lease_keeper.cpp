#include "bouts/lease_keeper.hpp"

#include <random>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "ladder/match_completion.hpp"
#include "storage/bouts.hpp"
#include "utc_time.hpp"

namespace soda::server::bouts {

std::string unique_holder(std::string node_name) {
  if (node_name.empty()) {
    char host[256] = {};
    node_name = gethostname(host, sizeof host - 1) == 0 && host[0] != '\0' ? host : "node";
  }
  std::random_device random;
  return fmt::format("{}/{}/{:08x}", node_name, static_cast<long>(getpid()), random());
}

lease_keeper::lease_keeper(storage::database& db, events::bus& events, lease_settings settings,
                           std::function<bool()> holding)
    : db_(db), events_(events), settings_(std::move(settings)), holding_(std::move(holding)) {}

lease_keeper::~lease_keeper() { stop(); }

std::string lease_keeper::deadline_from_now() const { return format_utc(utc_now() + settings_.ttl); }

void lease_keeper::recover_at_start() { recover(!settings_.shared); }

void lease_keeper::start() { thread_ = std::thread([this] { run(); }); }

void lease_keeper::stop() {
  {
    std::scoped_lock lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  try {
    if (const int n = db_.write(storage::bouts::release_leases, settings_.holder); n > 0) {
      spdlog::info("{} bouts this process held are back in the queue", n);
    }
  } catch (const std::exception& e) {
    spdlog::warn("leases: cannot hand back this process's bouts ({}); they return when their leases end",
                 e.what());
  }
}

void lease_keeper::run() {
  const auto every = std::chrono::duration_cast<std::chrono::milliseconds>(settings_.ttl) / 3;
  std::unique_lock lock(mutex_);
  while (!cv_.wait_for(lock, every, [this] { return stopping_; })) {
    lock.unlock();
    try {
      tick();
    } catch (const std::exception& e) {
      // The database may be away for a moment; the next tick tries again,
      // well before a lease renewed a tick ago runs out.
      spdlog::warn("leases: {}", e.what());
    }
    lock.lock();
  }
}

void lease_keeper::tick() {
  if (holding_()) db_.write(storage::bouts::renew_leases, settings_.holder, deadline_from_now());
  if (settings_.shared) recover(false);
}

void lease_keeper::recover(bool all) {
  const std::optional<std::string> before = all ? std::nullopt : std::optional(utc_now_text());
  auto r = ladder::recover_abandoned(db_, before, settings_.max_claims, settings_.max_attempts);
  for (const auto& b : r.failed) {
    spdlog::error("bout {} {}: failed, not requeued", b.id, b.error.value_or("failed"));
  }
  if (r.requeued > 0) {
    spdlog::info("{} bouts whose players are gone are back in the queue", r.requeued);
    events_.publish(events::bouts_queued{r.requeued});
  }
  for (auto& b : r.failed) events_.publish(events::bout_stored{std::move(b), false});
  for (auto& b : r.cancelled) events_.publish(events::bout_stored{std::move(b), false});
}

}  // namespace soda::server::bouts
