#include "live/viewer_group.hpp"

#include <boost/asio/post.hpp>

namespace soda::server::live {

namespace net = boost::asio;

viewer_group::viewer_group(net::any_io_executor ex, std::shared_ptr<std::atomic<int>> count)
    : ex_(std::move(ex)), count_(std::move(count)) {}

template <typename F>
void viewer_group::for_each_member(F&& f) {
  // Drops the members that have gone in the same pass, keeping the order.
  std::size_t kept = 0;
  for (auto& w : members_) {
    if (auto v = w.lock()) {
      f(*v);
      if (&members_[kept] != &w) members_[kept] = std::move(w);
      ++kept;
    }
  }
  const auto gone = members_.size() - kept;
  if (gone > 0) {
    members_.resize(kept);
    count_->fetch_sub(static_cast<int>(gone), std::memory_order_relaxed);
  }
}

void viewer_group::join(std::shared_ptr<viewer> v, std::vector<outgoing> catch_up) {
  count_->fetch_add(1, std::memory_order_relaxed);
  net::post(ex_, [self = shared_from_this(), v = std::move(v), catch_up = std::move(catch_up)] {
    for (const auto& m : catch_up) v->deliver_on_strand(m);
    self->members_.push_back(v);
  });
}

void viewer_group::send(outgoing m) {
  net::post(ex_, [self = shared_from_this(), m = std::move(m)] {
    self->for_each_member([&m](viewer& v) { v.deliver_on_strand(m); });
  });
}

void viewer_group::finish(std::vector<outgoing> last) {
  net::post(ex_, [self = shared_from_this(), last = std::move(last)] {
    self->for_each_member([&last](viewer& v) {
      for (const auto& m : last) v.deliver_on_strand(m);
      v.bout_over();
    });
    self->count_->fetch_sub(static_cast<int>(self->members_.size()), std::memory_order_relaxed);
    self->members_.clear();
  });
}

void viewer_group::close(int code, std::string reason) {
  net::post(ex_, [self = shared_from_this(), code, reason = std::move(reason)] {
    self->for_each_member([&](viewer& v) { v.close(code, reason); });
    self->count_->fetch_sub(static_cast<int>(self->members_.size()), std::memory_order_relaxed);
    self->members_.clear();
  });
}

}  // namespace soda::server::live
