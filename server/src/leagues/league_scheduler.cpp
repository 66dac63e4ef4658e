#include "leagues/league_scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include <spdlog/spdlog.h>

#include "leagues/season_machine.hpp"

namespace soda::server::leagues {
namespace {

constexpr std::chrono::milliseconds poll{1000};
// The system clock and the condition variable's may disagree by a hair; waking
// a little late keeps a due round from needing a second pass.
constexpr std::chrono::milliseconds margin{5};

}  // namespace

league_scheduler::league_scheduler(storage::database& db, events::bus& events, std::function<bool()> may_run)
    : db_(db), events_(events), may_run_(std::move(may_run)) {}

league_scheduler::~league_scheduler() { stop(); }

void league_scheduler::start() {
  std::scoped_lock lock(mutex_);
  if (thread_.joinable() || stopping_) return;
  thread_ = std::thread([this] { loop(); });
}

void league_scheduler::stop() {
  {
    std::scoped_lock lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void league_scheduler::notify() {
  {
    std::scoped_lock lock(mutex_);
    notified_ = true;
  }
  cv_.notify_all();
}

std::chrono::milliseconds league_scheduler::pass() {
  // On a fleet another node may be the scheduler: ask again at the next poll.
  if (may_run_ && !may_run_()) return poll;
  const auto p = advance_leagues(db_);
  if (p.bouts_created > 0 || p.seasons_changed > 0) {
    spdlog::info("leagues: {} bouts created, {} seasons changed", p.bouts_created, p.seasons_changed);
    events_.publish(events::league_changed{std::nullopt, events::league_change::advanced});
  }
  if (p.bouts_created > 0) events_.publish(events::bouts_queued{p.bouts_created});
  if (!p.next_due_seconds) return poll;
  const auto due =
      std::chrono::milliseconds(static_cast<std::int64_t>(std::ceil(*p.next_due_seconds * 1000.0)));
  return std::clamp(due + margin, margin, poll);
}

void league_scheduler::loop() {
  while (true) {
    auto wait = poll;
    try {
      wait = pass();
    } catch (const std::exception& e) {
      spdlog::error("leagues: {}", e.what());
    }
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, wait, [this] { return stopping_ || notified_; });
    if (stopping_) return;
    notified_ = false;
  }
}

}  // namespace soda::server::leagues
