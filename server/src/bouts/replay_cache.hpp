// Replays regenerated on request, kept while they are asked for: a
// least-recently-used map bounded by total bytes. Thread-safe.
#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "storage/records.hpp"

namespace soda::server::bouts {

using replay_bytes = std::shared_ptr<const std::vector<std::uint8_t>>;

class replay_cache {
 public:
  explicit replay_cache(std::size_t capacity_bytes) : capacity_(capacity_bytes) {}
  replay_bytes find(storage::row_id bout);
  void insert(storage::row_id bout, replay_bytes bytes);
  std::size_t bytes() const;
  std::size_t capacity() const { return capacity_; }

 private:
  using order = std::list<storage::row_id>;  // most recent first
  struct entry {
    replay_bytes bytes;
    order::iterator at;
  };
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  order order_;
  std::unordered_map<storage::row_id, entry> entries_;
};

}  // namespace soda::server::bouts
