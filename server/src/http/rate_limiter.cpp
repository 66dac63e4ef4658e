#include "http/rate_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace soda::server::http {

template <class Key, class Hash>
keyed_rate_limiter<Key, Hash>::keyed_rate_limiter(rate r, std::size_t max_entries)
    : rate_(r), max_entries_(std::max<std::size_t>(1, max_entries)) {}

template <class Key, class Hash>
std::optional<std::chrono::seconds> keyed_rate_limiter<Key, Hash>::take(const Key& who,
                                                                        clock::time_point now) {
  std::scoped_lock lock(mutex_);
  auto it = index_.find(who);
  if (it == index_.end()) {
    if (index_.size() >= max_entries_) {
      index_.erase(order_.back().who);
      order_.pop_back();
    }
    order_.push_front({who, rate_.burst, now});
    it = index_.emplace(who, order_.begin()).first;
  } else {
    order_.splice(order_.begin(), order_, it->second);
  }
  bucket& b = *it->second;
  const std::chrono::duration<double> dt = now - b.at;
  b.tokens = std::min(rate_.burst, b.tokens + std::max(0.0, dt.count()) * rate_.per_second);
  b.at = now;
  if (b.tokens >= 1) {
    b.tokens -= 1;
    return std::nullopt;
  }
  const double wait = (1 - b.tokens) / rate_.per_second;
  return std::chrono::seconds(static_cast<long long>(std::ceil(std::max(1.0, wait))));
}

template <class Key, class Hash>
std::size_t keyed_rate_limiter<Key, Hash>::size() const {
  std::scoped_lock lock(mutex_);
  return index_.size();
}

template class keyed_rate_limiter<client_address, client_address_hash>;
template class keyed_rate_limiter<std::int64_t>;

}  // namespace soda::server::http
