#include "live/tv_channel.hpp"

#include <algorithm>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <spdlog/spdlog.h>

#include "live/live_service.hpp"
#include "storage/bouts.hpp"

namespace soda::server::live {

namespace net = boost::asio;

tv_channel::tv_channel(net::io_context& ioc, live_service& live, storage::database& db)
    : strand_(net::make_strand(ioc)), timer_(strand_), live_(live), db_(db) {}

void tv_channel::add(std::shared_ptr<viewer> v) {
  net::dispatch(strand_, [this, v = std::move(v)] {
    if (stopped_) return v->close(1001, "the server is stopping");
    prune();
    viewers_.push_back(v);
    if (current_) {
      current_->attach(v, "tv");
    } else if (!choose() && !current_) {
      // choose() found no bout and did not tell everyone it is idle this
      // time (it does every third look), so the newcomer still has to hear it.
      v->deliver(control_message(R"({"type":"idle"})"));
    }
  });
}

void tv_channel::broadcast_started() {
  net::post(strand_, [this] {
    if (!current_) choose();
  });
}

void tv_channel::broadcast_ended(storage::row_id id) {
  net::post(strand_, [this, id] {
    if (current_ && current_->info().bout_id == id) {
      current_.reset();
      choose();
    }
    if (requested_ == id) requested_.reset();
  });
}

void tv_channel::stop() {
  net::post(strand_, [this] {
    stopped_ = true;
    timer_.cancel();
    for (auto& w : viewers_) {
      if (auto v = w.lock()) v->close(1001, "the server is stopping");
    }
    viewers_.clear();
  });
}

void tv_channel::prune() {
  std::erase_if(viewers_, [](const std::weak_ptr<viewer>& w) { return w.expired(); });
}

bool tv_channel::choose() {
  if (stopped_ || current_) return false;
  prune();
  if (viewers_.empty()) return false;  // nobody is watching: no need to ask for broadcasts
  auto all = live_.broadcasts();
  std::shared_ptr<broadcast> pick;
  for (const auto& b : all) {
    if (b->info().mode != "live") continue;
    if (!pick) {
      pick = b;
      continue;
    }
    const auto& p = pick->info();
    const auto& c = b->info();
    if (c.league != p.league) {
      if (c.league) pick = b;
    } else if (c.league ? b->started() > pick->started() : c.interest > p.interest) {
      pick = b;
    }
  }
  if (pick) {
    current_ = pick;
    requested_.reset();
    idle_ticks_ = 0;
    for (auto& w : viewers_) {
      if (auto v = w.lock()) pick->attach(v, "tv");
    }
    return false;
  }
  try {
    live_.adopt_running();
  } catch (const std::exception& e) {
    spdlog::warn("tv: {}", e.what());
  }
  if (!requested_) {
    try {
      if (auto best = db_.read(storage::bouts::best_queued_for_tv); best && db_.write(storage::bouts::mark_live, best->id)) {
        requested_ = best->id;
      }
    } catch (const std::exception& e) {
      spdlog::warn("tv: {}", e.what());
    }
  }
  const bool tell = ++idle_ticks_ % 3 == 1;
  if (tell) {
    for (auto& w : viewers_) {
      if (auto v = w.lock()) v->deliver(control_message(R"({"type":"idle"})"));
    }
  }
  schedule_look();
  return tell;
}

void tv_channel::schedule_look() {
  if (looking_) return;
  looking_ = true;
  timer_.expires_after(std::chrono::seconds(1));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    looking_ = false;
    if (ec) return;
    // A requested bout that is no longer queued and never started (played
    // straight, or retired) should not block the channel.
    if (requested_) {
      auto b = db_.read(storage::bouts::find, *requested_);
      if (!b || b->status == storage::bout_status::done || b->status == storage::bout_status::failed) requested_.reset();
    }
    choose();
  });
}

}  // namespace soda::server::live
