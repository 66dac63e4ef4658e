#include "live/broadcast.hpp"

#include <algorithm>
#include <cmath>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

#include "json_text.hpp"

namespace soda::server::live {

namespace net = boost::asio;
using clock = std::chrono::steady_clock;

broadcast::broadcast(net::any_io_executor ex, broadcast_info info, frame_tape tape,
                     std::function<void()> on_last_frame)
    : broadcast(std::move(ex), std::move(info), std::make_shared<const frame_tape>(std::move(tape)),
                std::move(on_last_frame)) {}

broadcast::broadcast(net::any_io_executor ex, broadcast_info info,
                     std::shared_ptr<const frame_tape> tape, std::function<void()> on_last_frame)
    : strand_(net::make_strand(ex)),
      timer_(strand_),
      info_(std::move(info)),
      tape_(std::move(tape)),
      on_last_frame_(std::move(on_last_frame)),
      period_(std::chrono::duration_cast<clock::duration>(
          std::chrono::duration<double>(1.0 / (frames_per_second * info_.speed)))) {}

void broadcast::start(std::optional<utc_ms> at) {
  // The steady clock paces; the wall clock says only where the stored start lies.
  const auto now = clock::now();
  const auto started = at ? now - std::chrono::duration_cast<clock::duration>(utc_now() - *at) : now;
  net::dispatch(strand_, [self = shared_from_this(), started] {
    self->started_ = started;
    self->released_ = 0;
    for (auto& g : self->groups_) g->send({self->tape_->header(), message_role::header, 0, nullptr});
    self->tick();
  });
}

void broadcast::attach(std::shared_ptr<viewer> v, std::string channel) {
  try_attach(std::move(v), std::move(channel));
}

bool broadcast::try_attach(std::shared_ptr<viewer> v, std::string channel) {
  {
    std::scoped_lock lock(accept_mutex_);
    if (!accepting_) return false;
    ++attaching_;
  }
  net::dispatch(strand_, [self = shared_from_this(), v = std::move(v), channel = std::move(channel)] {
    // Counted before attaching_ drops, so tick() never sees neither.
    if (!self->over_) self->group_of(*v).join(v, self->catch_up(channel));
    std::scoped_lock lock(self->accept_mutex_);
    --self->attaching_;
  });
  return true;
}

void broadcast::end_accepting() {
  std::scoped_lock lock(accept_mutex_);
  accepting_ = false;
}

viewer_group& broadcast::group_of(const viewer& v) {
  const auto ex = v.executor();
  for (auto& g : groups_) {
    if (g->executor() == ex) return *g;
  }
  return *groups_.emplace_back(std::make_shared<viewer_group>(ex, viewer_count_));
}

std::vector<outgoing> broadcast::catch_up(const std::string& channel) const {
  nlohmann::json hello{{"type", "bout"},
                       {"mode", info_.mode},
                       {"speed", info_.speed},
                       {"viewers", viewers() + 1},
                       {"bout", info_.bout}};
  if (!channel.empty()) hello["channel"] = channel;
  std::vector<outgoing> out{control_message(to_json_text(hello))};
  if (released_ < 0) return out;  // the header goes out at start()
  out.push_back({tape_->header(), message_role::header, 0, nullptr});
  if (released_ == 0) return out;
  const int key = tape_->keyframe_at_or_before(released_);
  int from = 1;
  if (key > 0) {
    out.push_back({tape_->record(key).bytes, message_role::keyframe, key, nullptr});
    from = key + 1;
  }
  for (int f = from; f <= released_; ++f) {
    const auto& r = tape_->record(f);
    out.push_back({r.bytes, r.keyframe ? message_role::keyframe : message_role::delta, f, nullptr});
  }
  return out;
}

void broadcast::tick() {
  if (over_) return;
  if (!on_last_frame_ && released_ > 0 && viewer_count_->load(std::memory_order_relaxed) == 0) {
    // A replay nobody watches any more (the groups count the viewers that
    // left as they send them a frame): stop unless one is attaching now.
    std::scoped_lock lock(accept_mutex_);
    if (attaching_ == 0) {
      accepting_ = false;
      over_ = true;
      groups_.clear();
      return;
    }
  }
  const auto elapsed = clock::now() - started_;
  const auto due = std::min<long long>(tape_->frames(), elapsed / period_);
  while (released_ < due) send_frame(++released_);
  if (released_ == tape_->frames()) {
    if (!last_frame_reported_) {
      last_frame_reported_ = true;
      if (early_result_) {
        auto [final_bout, after] = std::move(*early_result_);
        early_result_.reset();
        finish(final_bout, after);
      } else if (on_last_frame_) {
        on_last_frame_();
      } else {
        complete(info_.bout);
      }
    }
    return;
  }
  timer_.expires_at(started_ + period_ * (released_ + 1));
  timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec) self->tick();
  });
}

void broadcast::send_frame(int f) {
  const auto& r = tape_->record(f);
  const outgoing m{r.bytes, r.keyframe ? message_role::keyframe : message_role::delta, f, nullptr};
  for (auto& g : groups_) g->send(m);
}

void broadcast::complete(nlohmann::json final_bout, std::function<void()> after) {
  net::dispatch(strand_, [self = shared_from_this(), final_bout = std::move(final_bout),
                          after = std::move(after)] {
    if (self->over_) {
      if (after) after();
      return;
    }
    if (self->released_ < self->tape_->frames()) {
      self->early_result_.emplace(std::move(final_bout), std::move(after));
      return;
    }
    self->finish(final_bout, after);
  });
}

void broadcast::finish(const nlohmann::json& final_bout, const std::function<void()>& after) {
  over_ = true;
  end_accepting();
  timer_.cancel();
  const outgoing trailer{tape_->trailer(), message_role::trailer, tape_->frames(), tape_->final_keyframe()};
  const auto result = control_message(to_json_text({{"type", "result"}, {"bout", final_bout}}));
  for (auto& g : groups_) g->finish({trailer, result});
  groups_.clear();
  if (after) after();
}

void broadcast::abort(int code, std::string reason) {
  net::dispatch(strand_, [self = shared_from_this(), code, reason = std::move(reason)] {
    if (self->over_) return;
    self->over_ = true;
    self->end_accepting();
    self->timer_.cancel();
    for (auto& g : self->groups_) g->close(code, reason);
    self->groups_.clear();
  });
}

}  // namespace soda::server::live
