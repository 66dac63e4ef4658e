#include "live/broadcast.hpp"

#include <algorithm>
#include <cmath>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

namespace soda::server::live {

namespace net = boost::asio;
using clock = std::chrono::steady_clock;

broadcast::broadcast(net::any_io_executor ex, broadcast_info info, frame_tape tape,
                     std::function<void()> on_last_frame)
    : strand_(net::make_strand(ex)),
      timer_(strand_),
      info_(std::move(info)),
      tape_(std::move(tape)),
      on_last_frame_(std::move(on_last_frame)),
      period_(std::chrono::duration_cast<clock::duration>(
          std::chrono::duration<double>(1.0 / (frames_per_second * info_.speed)))) {}

void broadcast::start() {
  net::dispatch(strand_, [self = shared_from_this()] {
    self->started_ = clock::now();
    self->released_ = 0;
    for (auto& w : self->viewers_) {
      if (auto v = w.lock()) v->deliver({self->tape_.header(), message_role::header, 0, nullptr});
    }
    self->tick();
  });
}

void broadcast::attach(std::shared_ptr<viewer> v, std::string channel) {
  net::dispatch(strand_, [self = shared_from_this(), v = std::move(v), channel = std::move(channel)] {
    if (self->over_) return;
    self->prune();
    self->catch_up(*v, channel);
    self->viewers_.push_back(v);
    self->viewer_count_.store(static_cast<int>(self->viewers_.size()), std::memory_order_relaxed);
  });
}

void broadcast::catch_up(viewer& v, const std::string& channel) {
  nlohmann::json hello{{"type", "bout"},
                       {"mode", info_.mode},
                       {"speed", info_.speed},
                       {"viewers", viewers_.size() + 1},
                       {"bout", info_.bout}};
  if (!channel.empty()) hello["channel"] = channel;
  v.deliver(control_message(hello.dump()));
  if (released_ < 0) return;  // the header goes out at start()
  v.deliver({tape_.header(), message_role::header, 0, nullptr});
  if (released_ == 0) return;
  const int key = tape_.keyframe_at_or_before(released_);
  int from = 1;
  if (key > 0) {
    v.deliver({tape_.record(key).bytes, message_role::keyframe, key, nullptr});
    from = key + 1;
  }
  for (int f = from; f <= released_; ++f) {
    const auto& r = tape_.record(f);
    v.deliver({r.bytes, r.keyframe ? message_role::keyframe : message_role::delta, f, nullptr});
  }
}

void broadcast::tick() {
  if (over_) return;
  const auto elapsed = clock::now() - started_;
  const auto due = std::min<long long>(tape_.frames(), elapsed / period_);
  const bool any = released_ < due;
  if (any) prune();
  while (released_ < due) send_frame(++released_);
  if (released_ == tape_.frames()) {
    if (!last_frame_reported_) {
      last_frame_reported_ = true;
      if (on_last_frame_) {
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
  const auto& r = tape_.record(f);
  const outgoing m{r.bytes, r.keyframe ? message_role::keyframe : message_role::delta, f, nullptr};
  for (auto& w : viewers_) {
    if (auto v = w.lock()) v->deliver(m);
  }
}

void broadcast::prune() {
  std::erase_if(viewers_, [](const std::weak_ptr<viewer>& w) { return w.expired(); });
  viewer_count_.store(static_cast<int>(viewers_.size()), std::memory_order_relaxed);
}

void broadcast::complete(nlohmann::json final_bout, std::function<void()> after) {
  net::dispatch(strand_, [self = shared_from_this(), final_bout = std::move(final_bout),
                          after = std::move(after)] {
    if (self->over_) {
      if (after) after();
      return;
    }
    self->over_ = true;
    self->timer_.cancel();
    const outgoing trailer{self->tape_.trailer(), message_role::trailer, self->tape_.frames(),
                           self->tape_.final_keyframe()};
    const auto result = control_message(nlohmann::json{{"type", "result"}, {"bout", final_bout}}.dump());
    for (auto& w : self->viewers_) {
      if (auto v = w.lock()) {
        v->deliver(trailer);
        v->deliver(result);
        v->bout_over();
      }
    }
    self->viewers_.clear();
    self->viewer_count_.store(0, std::memory_order_relaxed);
    if (after) after();
  });
}

void broadcast::abort(int code, std::string reason) {
  net::dispatch(strand_, [self = shared_from_this(), code, reason = std::move(reason)] {
    if (self->over_) return;
    self->over_ = true;
    self->timer_.cancel();
    for (auto& w : self->viewers_) {
      if (auto v = w.lock()) v->close(code, reason);
    }
    self->viewers_.clear();
    self->viewer_count_.store(0, std::memory_order_relaxed);
  });
}

}  // namespace soda::server::live
