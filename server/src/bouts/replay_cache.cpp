#include "bouts/replay_cache.hpp"

namespace soda::server::bouts {

replay_bytes replay_cache::find(storage::row_id bout) {
  std::scoped_lock lock(mutex_);
  auto it = entries_.find(bout);
  if (it == entries_.end()) return nullptr;
  order_.splice(order_.begin(), order_, it->second.at);
  return it->second.bytes;
}

void replay_cache::insert(storage::row_id bout, replay_bytes bytes) {
  if (!bytes || bytes->size() > capacity_) return;
  std::scoped_lock lock(mutex_);
  if (entries_.contains(bout)) return;
  size_ += bytes->size();
  order_.push_front(bout);
  entries_.emplace(bout, entry{std::move(bytes), order_.begin()});
  while (size_ > capacity_) {
    auto victim = entries_.find(order_.back());
    size_ -= victim->second.bytes->size();
    entries_.erase(victim);
    order_.pop_back();
  }
}

std::size_t replay_cache::bytes() const {
  std::scoped_lock lock(mutex_);
  return size_;
}

}  // namespace soda::server::bouts
