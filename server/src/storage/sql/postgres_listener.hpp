// LISTEN/NOTIFY on a dedicated PostgreSQL session: how events reach the other
// nodes of a fleet (events/postgres_relay). A notification sent inside a transaction
// (`SELECT pg_notify(?, ?)` through the seam) goes out only when it commits,
// so whoever hears it can already read the change. PostgreSQL delivers each
// notification to every session listening on its channel at commit time;
// identical notices of one transaction may be folded into one.
//
// If the session is lost, `wait` throws sql::error (busy): notices sent
// meanwhile are gone, so a caller reconnects, listens again and treats every
// cache as stale.
//
// Threading: one thread calls listen, notify and wait; `interrupt` may be
// called from any thread, and makes a running or the next `wait` return early.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "storage/sql/postgres_connection.hpp"

namespace soda::server::storage::sql {

struct notification {
  std::string channel;
  std::string payload;
  int sender_pid = 0;  // the sending session's backend (PostgreSQL's pid)
};

class postgres_listener {
 public:
  explicit postgres_listener(const std::string& url);
  ~postgres_listener();
  postgres_listener(const postgres_listener&) = delete;
  postgres_listener& operator=(const postgres_listener&) = delete;

  void listen(const std::string& channel);
  void unlisten(const std::string& channel);
  // Sends at once (this session is outside any transaction).
  void notify(const std::string& channel, const std::string& payload);
  // The next notification, or nullopt after `timeout` or an interrupt.
  std::optional<notification> wait(std::chrono::milliseconds timeout);
  void interrupt();

  // This session's backend pid, to tell one's own notices from other nodes'.
  int backend_pid() const;

 private:
  std::optional<notification> take();

  postgres_connection conn_;
  int wake_fd_ = -1;  // an eventfd that `interrupt` writes
};

}  // namespace soda::server::storage::sql
