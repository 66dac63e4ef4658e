#include "fd_limit.hpp"

#include <sys/resource.h>

#include <algorithm>

namespace soda::server {

file_limit raise_file_limit() {
  file_limit out;
  rlimit r{};
  if (::getrlimit(RLIMIT_NOFILE, &r) != 0) return out;
  out.before = static_cast<long>(r.rlim_cur);
  out.hard = r.rlim_max == RLIM_INFINITY ? -1 : static_cast<long>(r.rlim_max);
  if (r.rlim_cur != r.rlim_max) {
    rlimit raised = r;
    raised.rlim_cur = r.rlim_max;
    if (::setrlimit(RLIMIT_NOFILE, &raised) == 0) r = raised;
  }
  out.now = r.rlim_cur == RLIM_INFINITY ? 1 << 20 : static_cast<long>(r.rlim_cur);
  return out;
}

int connection_cap(const file_limit& f, int configured) {
  // Room for SQLite (database, WAL, shm), the log, the listener, the
  // eventfds and timers of Asio, and a moment of two descriptors per socket
  // while a WebSocket changes strands.
  constexpr long reserve = 128;
  const long by_files = std::max(16L, (f.now > 0 ? f.now : 1024) - reserve);
  if (configured > 0) return static_cast<int>(std::min<long>(configured, by_files));
  return static_cast<int>(std::min<long>(by_files, 1 << 20));
}

}  // namespace soda::server
