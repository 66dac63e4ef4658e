// A small synchronous HTTP/1.1 client for the tournament server. One request
// per connection (Connection: close), so nothing is shared between calls and a
// failed call leaves no state behind. Every step (resolve, connect, write,
// read) has the same deadline. Transport failures are thrown as cli_error with
// code server_error and one sentence naming the server; HTTP error statuses are
// returned, not thrown, since only the caller knows what they mean.
// Boost stays out of this header so the other CLI files compile quickly.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace soda::cli::http {

// A server address as the user gave it, checked and split up. `base` is the
// normalized form (lowercase scheme and host, explicit port, no trailing
// slash) used in messages and as the credentials key, so
// "HTTP://LocalHost:8080/" and "http://localhost:8080" are the same server.
struct server_url {
  std::string host;
  std::string port;
  std::string path_prefix;  // "" or "/something", prepended to every target
  std::string authority;    // "host:port" as sent in the Host header
  std::string base;
};

// Throws cli_error(usage) with a sentence when `text` is not an http:// URL
// with a host.
server_url parse_server_url(const std::string& text);

// Percent-encodes a query parameter value (RFC 3986 unreserved characters
// pass through), e.g. for ?name=.
std::string query_value(const std::string& value);

using header_list = std::vector<std::pair<std::string, std::string>>;

struct response {
  int status = 0;
  std::string reason;
  header_list headers;
  std::string body;

  // Case-insensitive, as HTTP field names are.
  std::optional<std::string> header(const std::string& name) const;
};

enum class failure {
  refused,        // nothing listens on the port
  timed_out,      // no answer before the deadline
  unresolved,     // the host name does not resolve
  closed,         // the peer hung up before a complete response
  not_http,       // the peer answered something that is not HTTP
  too_large,      // the response body is over the limit
  other,
};

// The one sentence shown for a transport failure, e.g.
// "the server at http://127.0.0.1:8080 refused the connection."
std::string describe_failure(const server_url& server, failure f, std::chrono::milliseconds timeout,
                             const std::string& detail);

class client {
 public:
  explicit client(server_url server, std::chrono::milliseconds timeout = std::chrono::seconds(30));

  const server_url& server() const { return server_; }

  // `target` is the path and query, e.g. "/api/models?offset=0"; the URL's
  // path prefix is added here.
  response get(const std::string& target, const header_list& headers = {});
  response post(const std::string& target, const std::string& body, const std::string& content_type,
                const header_list& headers = {});

 private:
  response send(const std::string& method, const std::string& target, const std::string* body,
                const std::string& content_type, const header_list& headers);

  server_url server_;
  std::chrono::milliseconds timeout_;
  std::size_t body_limit_;
};

}  // namespace soda::cli::http
