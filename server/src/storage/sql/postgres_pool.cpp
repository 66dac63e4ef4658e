#include "storage/sql/postgres_pool.hpp"

#include <stdexcept>

namespace soda::server::storage::sql {

postgres_pool::postgres_pool(std::string url, std::size_t size) : url_(std::move(url)), size_(size) {
  if (size_ == 0) throw std::invalid_argument("a PostgreSQL pool needs at least one connection");
  idle_.push_back(std::make_unique<postgres_connection>(url_));
  open_ = 1;
}

postgres_pool::lease postgres_pool::acquire() {
  std::unique_lock lock(mutex_);
  returned_.wait(lock, [&] { return !idle_.empty() || open_ < size_; });
  if (!idle_.empty()) {
    std::unique_ptr<postgres_connection> c = std::move(idle_.back());
    idle_.pop_back();
    return lease(*this, std::move(c));
  }
  ++open_;  // reserved while connecting, outside the lock
  lock.unlock();
  try {
    return lease(*this, std::make_unique<postgres_connection>(url_));
  } catch (...) {
    lock.lock();
    --open_;
    returned_.notify_one();
    throw;
  }
}

void postgres_pool::release(std::unique_ptr<postgres_connection> c) {
  if (!c->idle()) {
    c->rollback();  // a transaction left open, or a session already gone
    if (!c->idle()) c.reset();
  }
  std::lock_guard lock(mutex_);
  if (c) {
    idle_.push_back(std::move(c));
  } else {
    --open_;
  }
  returned_.notify_one();
}

}  // namespace soda::server::storage::sql
