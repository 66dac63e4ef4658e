// The abuse limits applied before a request reaches its handler
// (docs/security.md, "Budgets and abuse limits"): per client address, a
// bucket for account creation and one for the costly routes (uploads,
// challenges, replays, league writes, WebSocket upgrades, previews,
// validations, evaluations), and one for anonymous previews (a preview with a
// token is limited per account instead, by the api), each refused with 429,
// Retry-After and a JSON error; and the connection limiter the listener
// admits connections with.
//
// The client address is the peer's, except behind `trusted_proxy`: from that
// peer, the last address in X-Forwarded-For (the one the proxy added). Any
// other peer's X-Forwarded-For is ignored, since anyone can send one.
#pragma once

#include <memory>
#include <optional>

#include <boost/asio/ip/tcp.hpp>

#include "http/client_address.hpp"
#include "http/connection_limiter.hpp"
#include "http/rate_limiter.hpp"
#include "http/response.hpp"

namespace soda::server::http {

enum class route_cost {
  cheap,    // reads
  account,  // POST /api/accounts
  costly,   // CPU, storage or a long-lived connection per request
  preview,  // costly, and without a token also the address's preview bucket
};

struct edge_settings {
  int accounts_per_hour = 20;
  int costly_per_minute = 120;
  int previews_per_minute = 10;  // anonymous previews per address
  int rate_table_size = 16384;
  int max_connections = 1024;
  int max_connections_per_address = 64;
  std::optional<boost::asio::ip::address> trusted_proxy;
};

class edge_limits {
 public:
  explicit edge_limits(edge_settings s);

  client_address client_of(const boost::asio::ip::address& peer, const request& req) const;
  // The 429 to answer instead of handling the request, or nothing.
  std::optional<reply> check(const request& req, route_cost cost, const client_address& who);
  connection_limiter& connections() { return *connections_; }
  // The proxy's connections are many clients: not capped per address.
  bool is_trusted_proxy(const boost::asio::ip::address& peer) const;

 private:
  edge_settings settings_;
  rate_limiter accounts_;
  rate_limiter costly_;
  rate_limiter previews_;
  std::shared_ptr<connection_limiter> connections_;
};

}  // namespace soda::server::http
