// A part of the server that one node of a fleet runs at a time (the
// matchmaker, the league scheduler): a PostgreSQL session advisory lock, on a
// session of its own. PostgreSQL releases it when the session ends, so when
// the node that held it dies, or loses the database, another node's next
// try takes it over.
//
// held() tries to take the lock when it is not held and checks the session
// while it is, each at most once per `recheck` (one round trip): a node that
// lost its session stops within that long; in the moment between, two
// nodes may both believe they hold it, which the parts it guards allow (their
// writes are safe on several nodes at once; the lock saves the duplicate work).
//
// On SQLite, one process holds the database and every lock. Thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "storage/database.hpp"

namespace soda::server::storage {

class node_lock {
 public:
  node_lock(database& db, std::int32_t key, std::string name,
            std::chrono::milliseconds recheck = std::chrono::seconds(1));
  ~node_lock();
  node_lock(const node_lock&) = delete;
  node_lock& operator=(const node_lock&) = delete;

  // Whether this node holds it now. `taken`, when given, is set when this
  // call is the one that took it (what the holder cached may be stale).
  bool held(bool* taken = nullptr);
  // Lets go (a graceful stop), so another node need not wait for this
  // session to end.
  void release();

 private:
  database& db_;
  const std::int32_t key_;
  const std::string name_;
  const std::chrono::milliseconds recheck_;
  const bool shared_;

  std::mutex mutex_;
  std::unique_ptr<sql::connection> session_;
  bool held_ = false;
  bool released_ = false;
  std::chrono::steady_clock::time_point checked_{};
};

}  // namespace soda::server::storage
