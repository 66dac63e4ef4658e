// Open connections, in total and per client address. A connection holds a
// ticket from accept to close (the HTTP session, then its WebSocket session);
// the count drops when the last copy goes. The per-address table holds only
// addresses with open connections, so it is bounded by the total.
//
// The total stays below the process's file limit (raised to its hard limit
// at start, fd_limit.hpp): the listener stops accepting while it is reached,
// rather than letting accept() fail with EMFILE.
#pragma once

#include <memory>
#include <mutex>
#include <unordered_map>
#include <variant>

#include "http/client_address.hpp"

namespace soda::server::http {

class connection_limiter : public std::enable_shared_from_this<connection_limiter> {
 public:
  using ticket = std::shared_ptr<const void>;
  enum class refusal { address_full, server_full };

  connection_limiter(int max_total, int max_per_address);
  // `per_address` false: only the total applies (a trusted proxy's connections).
  std::variant<ticket, refusal> admit(const client_address& who, bool per_address = true);
  bool full() const;
  int open() const;
  int max_total() const { return max_total_; }
  int max_per_address() const { return max_per_address_; }

 private:
  void release(const client_address& who, bool per_address);

  int max_total_;
  int max_per_address_;
  mutable std::mutex mutex_;
  int open_ = 0;
  std::unordered_map<client_address, int, client_address_hash> per_address_;
};

}  // namespace soda::server::http
