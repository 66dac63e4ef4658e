// Method + path template ("/api/models/{id}") to handler. Templates match
// whole segments; `{name}` captures one segment. Routes are fixed at start-up
// and then only read, from any IO thread. A route's index is its metrics label.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "http/response.hpp"

namespace soda::server::http {

// Must be called exactly once, from any thread.
using responder = std::function<void(reply)>;

struct route_match;
using handler = std::function<void(const request&, const route_match&, responder)>;

struct route {
  beast_http::verb method;
  std::string pattern;
  handler fn;
  std::string name() const;  // "GET /api/models/{id}"
};

struct route_match {
  const route* found = nullptr;   // null: no route
  std::size_t index = 0;          // of `found`, or routes().size()
  std::vector<std::string> params;  // the captures, in order
  std::string allow;              // when the path matched another method: "GET, POST"
  std::string_view query;         // the raw query, without '?'
};

class router {
 public:
  void add(beast_http::verb method, std::string pattern, handler fn);
  route_match find(beast_http::verb method, std::string_view target) const;
  const std::vector<route>& routes() const { return routes_; }
  std::vector<std::string> names() const;

 private:
  std::vector<route> routes_;
};

}  // namespace soda::server::http
