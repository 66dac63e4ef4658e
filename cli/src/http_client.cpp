// Beast over plain TCP. Synchronous to the caller, but each step is an async
// operation run to completion on a private io_context: only async operations
// honour tcp_stream's expiry, and a deadline is what turns a silent server
// into an error instead of a hang.
#include "http_client.hpp"

#include <algorithm>
#include <cctype>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http.hpp>
#include <boost/url/parse.hpp>

#include "cli.hpp"
#include "files.hpp"

namespace soda::cli::http {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;
using boost::system::error_code;

// Replays are the largest responses: about 1.6 MB per 60 seconds of bout, so
// some 16 MB for the longest; the limit leaves room without trusting the peer.
constexpr std::size_t default_body_limit = 256u * 1024u * 1024u;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

[[noreturn]] void bad_url(const std::string& text, const std::string& why) {
  throw cli_error(usage, "'" + text + "' is not a usable server URL: " + why + ".");
}

std::string duration_text(std::chrono::milliseconds t) {
  const auto ms = t.count();
  if (ms % 1000 != 0) return std::to_string(ms) + " ms";
  const auto s = ms / 1000;
  return std::to_string(s) + (s == 1 ? " second" : " seconds");
}

failure classify(const error_code& ec) {
  if (ec == asio::error::connection_refused) return failure::refused;
  if (ec == beast::error::timeout || ec == asio::error::timed_out) return failure::timed_out;
  if (ec == asio::error::host_not_found || ec == asio::error::host_not_found_try_again ||
      ec == asio::error::no_data || ec == asio::error::service_not_found)
    return failure::unresolved;
  if (ec == bhttp::error::body_limit) return failure::too_large;
  if (ec == bhttp::error::end_of_stream || ec == bhttp::error::partial_message || ec == asio::error::eof ||
      ec == asio::error::connection_reset || ec == asio::error::broken_pipe)
    return failure::closed;
  if (ec.category() == bhttp::make_error_code(bhttp::error::bad_version).category()) return failure::not_http;
  return failure::other;
}

}  // namespace

server_url parse_server_url(const std::string& text) {
  const auto parsed = boost::urls::parse_uri(text);
  if (!parsed) bad_url(text, "write it like http://127.0.0.1:8080");
  const boost::urls::url_view u = *parsed;
  const std::string scheme = lower(std::string(u.scheme()));
  if (scheme == "https") bad_url(text, "https is not supported; use http:// (or a local TLS proxy)");
  if (scheme != "http") bad_url(text, "only http:// is supported");
  if (!u.has_authority() || u.encoded_host().empty()) bad_url(text, "it has no host");
  if (u.has_userinfo()) bad_url(text, "user names in the URL are not supported; use --token");
  if (u.has_query() || u.has_fragment()) bad_url(text, "it must not have a query or fragment");

  server_url s;
  s.host = lower(std::string(u.host_address()));
  if (u.has_port()) {
    if (u.port().empty() || u.port_number() == 0) bad_url(text, "the port must be 1 to 65535");
    s.port = std::to_string(u.port_number());
  } else {
    s.port = "80";
  }
  std::string path(u.encoded_path());
  while (!path.empty() && path.back() == '/') path.pop_back();
  s.path_prefix = path;
  const std::string host_part =
      u.host_type() == boost::urls::host_type::ipv6 ? "[" + s.host + "]" : lower(std::string(u.encoded_host()));
  s.authority = host_part + ":" + s.port;
  s.base = "http://" + s.authority + s.path_prefix;
  return s;
}

std::string query_value(const std::string& value) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : value) {
    const auto c = static_cast<unsigned char>(ch);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                            c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::optional<std::string> response::header(const std::string& name) const {
  const std::string want = lower(name);
  for (const auto& [k, v] : headers)
    if (lower(k) == want) return v;
  return std::nullopt;
}

std::string describe_failure(const server_url& server, failure f, std::chrono::milliseconds timeout,
                             const std::string& detail) {
  const std::string at = "the server at " + server.base;
  switch (f) {
    case failure::refused: return at + " refused the connection.";
    case failure::timed_out: return at + " did not answer within " + duration_text(timeout) + ".";
    case failure::unresolved: return "the host '" + server.host + "' of " + at + " could not be found.";
    case failure::closed: return at + " closed the connection before answering.";
    case failure::not_http: return at + " did not answer in HTTP.";
    case failure::too_large: return at + " sent a response larger than " + detail + ".";
    case failure::other: break;
  }
  std::string d = detail.empty() ? "unknown error" : detail;
  d[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(d[0])));
  return "the connection to " + at + " failed: " + d + ".";
}

client::client(server_url server, std::chrono::milliseconds timeout)
    : server_(std::move(server)), timeout_(timeout), body_limit_(default_body_limit) {}

response client::get(const std::string& target, const header_list& headers) {
  return send("GET", target, nullptr, {}, headers);
}

response client::post(const std::string& target, const std::string& body, const std::string& content_type,
                      const header_list& headers) {
  return send("POST", target, &body, content_type, headers);
}

response client::send(const std::string& method, const std::string& target, const std::string* body,
                      const std::string& content_type, const header_list& headers) {
  auto fail = [&](const error_code& ec) -> void {
    const failure f = classify(ec);
    const std::string detail =
        f == failure::too_large ? std::to_string(body_limit_ / (1024 * 1024)) + " MiB" : ec.message();
    throw cli_error(server_error, describe_failure(server_, f, timeout_, detail));
  };

  asio::io_context ioc;
  auto run = [&ioc] {
    ioc.restart();
    ioc.run();
  };
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  error_code ec;

  // The resolver has no expiry of its own; a timer cancels it.
  tcp::resolver resolver(ioc);
  tcp::resolver::results_type endpoints;
  bool resolve_expired = false;
  asio::steady_timer timer(ioc, deadline);
  timer.async_wait([&](const error_code& e) {
    if (e) return;
    resolve_expired = true;
    resolver.cancel();
  });
  resolver.async_resolve(server_.host, server_.port, [&](const error_code& e, tcp::resolver::results_type r) {
    ec = e;
    endpoints = std::move(r);
    timer.cancel();
  });
  run();
  if (resolve_expired) fail(beast::error::timeout);
  if (ec) fail(ec);

  beast::tcp_stream stream(ioc);
  stream.expires_at(deadline);
  stream.async_connect(endpoints, [&](const error_code& e, const tcp::endpoint&) { ec = e; });
  run();
  if (ec) fail(ec);

  bhttp::request<bhttp::string_body> req;
  req.method_string(method);
  req.target(server_.path_prefix + target);
  req.version(11);
  req.set(bhttp::field::host, server_.authority);
  req.set(bhttp::field::user_agent, "sodasumo/0.1.0");
  req.set(bhttp::field::accept, "application/json");
  req.set(bhttp::field::connection, "close");
  for (const auto& [name, value] : headers) req.set(name, value);
  if (body) {
    if (!content_type.empty()) req.set(bhttp::field::content_type, content_type);
    req.body() = *body;
  }
  req.prepare_payload();

  bhttp::async_write(stream, req, [&](const error_code& e, std::size_t) { ec = e; });
  run();
  // A server may answer early (413, 401) and close before reading the whole
  // body; its answer is still worth reading, so a failed write only counts
  // if no response follows.
  const error_code write_ec = ec;

  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(body_limit_);
  bhttp::async_read(stream, buffer, parser, [&](const error_code& e, std::size_t) { ec = e; });
  run();
  if (ec) fail(write_ec && classify(ec) == failure::closed ? write_ec : ec);

  error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);

  auto& res = parser.get();
  response out;
  out.status = static_cast<int>(res.result_int());
  out.reason = std::string(res.reason());
  for (const auto& field : res) out.headers.emplace_back(std::string(field.name_string()), std::string(field.value()));
  out.body = std::move(res.body());
  return out;
}

}  // namespace soda::cli::http
