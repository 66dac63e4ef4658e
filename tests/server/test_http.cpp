#include "test_http.hpp"

#include "contract_recorder.hpp"

#include <algorithm>
#include <cctype>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>

namespace soda::test {

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace net = boost::asio;

nlohmann::json http_result::json() const { return nlohmann::json::parse(body); }

std::string http_result::header(const std::string& lower_name) const {
  auto it = headers.find(lower_name);
  return it == headers.end() ? std::string() : it->second;
}

connection::connection(unsigned short port) : stream_(ioc_) {
  stream_.connect(net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
}

bool connection::is_open() const { return stream_.socket().is_open(); }

http_result connection::request(const std::string& method, const std::string& target,
                                const std::string& body, const header_map& headers) {
  http::request<http::string_body> req{http::string_to_verb(method), target, 11};
  req.set(http::field::host, "127.0.0.1");
  for (const auto& [k, v] : headers) req.set(k, v);
  req.body() = body;
  req.prepare_payload();
  stream_.expires_after(std::chrono::seconds(60));
  http::write(stream_, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 << 20);
  parser.skip(req.method() == http::verb::head);  // a HEAD answer's Content-Length has no body
  http::read(stream_, buffer, parser);
  const auto& res = parser.get();
  http_result out;
  out.status = res.result_int();
  for (const auto& f : res) {
    std::string name(f.name_string());
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    out.headers[name] = std::string(f.value());
  }
  out.body = res.body();
  std::string request_type;
  for (const auto& [k, v] : headers) {
    if (beast::iequals(k, "content-type")) request_type = v;
  }
  contract::record_http(method, target, request_type, body, out);
  return out;
}

http_result http_get(unsigned short port, const std::string& target, const header_map& headers) {
  connection c(port);
  return c.request("GET", target, {}, headers);
}

http_result http_post(unsigned short port, const std::string& target, const std::string& body,
                      const header_map& headers) {
  connection c(port);
  return c.request("POST", target, body, headers);
}

header_map bearer(const std::string& token) { return {{"Authorization", "Bearer " + token}}; }

}  // namespace soda::test
