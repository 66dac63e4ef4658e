#include "http/connection_limiter.hpp"

namespace soda::server::http {

connection_limiter::connection_limiter(int max_total, int max_per_address)
    : max_total_(max_total), max_per_address_(max_per_address) {}

std::variant<connection_limiter::ticket, connection_limiter::refusal> connection_limiter::admit(
    const client_address& who, bool per_address) {
  {
    std::scoped_lock lock(mutex_);
    if (open_ >= max_total_) return refusal::server_full;
    if (per_address) {
      auto [it, added] = per_address_.try_emplace(who, 0);
      if (it->second >= max_per_address_) return refusal::address_full;
      ++it->second;
    }
    ++open_;
  }
  // The ticket keeps the limiter alive: sessions may outlive the listener.
  // Not null, so that a ticket tests true.
  return ticket(static_cast<const void*>(this), [self = shared_from_this(), who, per_address](const void*) {
    self->release(who, per_address);
  });
}

void connection_limiter::release(const client_address& who, bool per_address) {
  std::scoped_lock lock(mutex_);
  --open_;
  if (!per_address) return;
  if (auto it = per_address_.find(who); it != per_address_.end() && --it->second <= 0) {
    per_address_.erase(it);
  }
}

bool connection_limiter::full() const {
  std::scoped_lock lock(mutex_);
  return open_ >= max_total_;
}

int connection_limiter::open() const {
  std::scoped_lock lock(mutex_);
  return open_;
}

}  // namespace soda::server::http
