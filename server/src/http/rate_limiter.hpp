// A request rate per key (a client address, or an account): a token bucket
// of `burst` tokens that refills at `per_second`; a request takes one token or
// is refused with the seconds until the next one (the 429's Retry-After).
//
// Memory is bounded: at most `max_entries` keys are remembered, the least
// recently seen one forgotten to make room. Forgetting only ever forgives (a
// forgotten key starts again with a full bucket), so under a flood of fresh
// addresses the table stays its size and the cost of the flood is that some
// buckets refill early. Thread-safe (one mutex; each call is a hash lookup and
// a list splice).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "http/client_address.hpp"

namespace soda::server::http {

struct rate {
  double burst = 1;
  double per_second = 1;
};

template <class Key, class Hash = std::hash<Key>>
class keyed_rate_limiter {
 public:
  using clock = std::chrono::steady_clock;

  keyed_rate_limiter(rate r, std::size_t max_entries);
  // Nothing when allowed (a token was taken); else the wait before one is.
  std::optional<std::chrono::seconds> take(const Key& who, clock::time_point now = clock::now());
  std::size_t size() const;

 private:
  struct bucket {
    Key who;
    double tokens = 0;
    clock::time_point at;
  };
  using order = std::list<bucket>;  // most recent first

  rate rate_;
  std::size_t max_entries_;
  mutable std::mutex mutex_;
  order order_;
  std::unordered_map<Key, typename order::iterator, Hash> index_;
};

// Instantiated once, in rate_limiter.cpp.
extern template class keyed_rate_limiter<client_address, client_address_hash>;
extern template class keyed_rate_limiter<std::int64_t>;

using rate_limiter = keyed_rate_limiter<client_address, client_address_hash>;
using account_rate_limiter = keyed_rate_limiter<std::int64_t>;  // by account id

}  // namespace soda::server::http
