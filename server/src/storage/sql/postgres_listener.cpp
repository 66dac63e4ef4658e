#include "storage/sql/postgres_listener.hpp"

#include <cerrno>
#include <cstdint>
#include <system_error>

#include <libpq-fe.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

namespace soda::server::storage::sql {
namespace {

std::string quoted_identifier(PGconn* conn, const std::string& name) {
  char* quoted = PQescapeIdentifier(conn, name.data(), name.size());
  if (!quoted) throw error(error_kind::other, "PostgreSQL: " + std::string(PQerrorMessage(conn)));
  std::string out(quoted);
  PQfreemem(quoted);
  return out;
}

}  // namespace

postgres_listener::postgres_listener(const std::string& url) : conn_(url) {
  wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::system_error(errno, std::generic_category(), "eventfd");
}

postgres_listener::~postgres_listener() { close(wake_fd_); }

void postgres_listener::listen(const std::string& channel) {
  conn_.run_script("LISTEN " + quoted_identifier(conn_.native(), channel));
}

void postgres_listener::unlisten(const std::string& channel) {
  conn_.run_script("UNLISTEN " + quoted_identifier(conn_.native(), channel));
}

void postgres_listener::notify(const std::string& channel, const std::string& payload) {
  const value params[] = {channel, payload};
  conn_.run("SELECT pg_notify(?, ?)", params);
}

int postgres_listener::backend_pid() const { return PQbackendPID(conn_.native()); }

void postgres_listener::interrupt() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = write(wake_fd_, &one, sizeof one);
}

std::optional<notification> postgres_listener::take() {
  PGnotify* n = PQnotifies(conn_.native());
  if (!n) return std::nullopt;
  notification out{n->relname, n->extra ? n->extra : "", n->be_pid};
  PQfreemem(n);
  return out;
}

std::optional<notification> postgres_listener::wait(std::chrono::milliseconds timeout) {
  PGconn* conn = conn_.native();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto n = take()) return n;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd fds[2] = {{PQsocket(conn), POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    if (fds[0].fd < 0) throw error(error_kind::busy, "PostgreSQL: the listening session is gone");
    const int ready = poll(fds, 2, static_cast<int>(left.count()));
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "poll");
    }
    if (fds[1].revents & POLLIN) {
      std::uint64_t count = 0;
      [[maybe_unused]] const ssize_t got = read(wake_fd_, &count, sizeof count);
      return std::nullopt;
    }
    if (fds[0].revents && !PQconsumeInput(conn)) {
      throw error(error_kind::busy, "PostgreSQL: lost the listening session: " +
                                        std::string(PQerrorMessage(conn)));
    }
  }
}

}  // namespace soda::server::storage::sql
