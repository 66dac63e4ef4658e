// A small pool of PostgreSQL connections for the database type: at most
// `size` sessions, one handed out per transaction. `acquire` blocks while all
// are out. Connections open on first need, so a pool costs one session until
// there is concurrency; one that comes back broken or inside a transaction is
// closed, and the next `acquire` opens a fresh one in its place.
//
// Threading: acquire and the lease's release are thread-safe; a lease (and
// its connection) is used by one thread at a time and must not outlive the pool.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "storage/sql/postgres_connection.hpp"

namespace soda::server::storage::sql {

class postgres_pool {
 public:
  class lease {
   public:
    lease(postgres_pool& pool, std::unique_ptr<postgres_connection> c)
        : pool_(&pool), c_(std::move(c)) {}
    lease(lease&& other) noexcept = default;
    lease& operator=(lease&&) = delete;
    lease(const lease&) = delete;
    ~lease() {
      if (c_) pool_->release(std::move(c_));
    }
    connection& operator*() const { return *c_; }
    connection* operator->() const { return c_.get(); }

   private:
    postgres_pool* pool_;
    std::unique_ptr<postgres_connection> c_;
  };

  // Opens one connection now, so a wrong URL fails at start-up (sql::error).
  postgres_pool(std::string url, std::size_t size);

  lease acquire();
  std::size_t size() const { return size_; }

 private:
  void release(std::unique_ptr<postgres_connection> c);

  const std::string url_;
  const std::size_t size_;
  std::mutex mutex_;
  std::condition_variable returned_;
  std::vector<std::unique_ptr<postgres_connection>> idle_;
  std::size_t open_ = 0;  // idle plus leased
};

}  // namespace soda::server::storage::sql
