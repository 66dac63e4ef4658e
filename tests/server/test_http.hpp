// A plain synchronous HTTP/1.1 client for the server tests: one connection
// per call unless a `connection` is reused, real sockets on loopback.
#pragma once

#include <map>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <nlohmann/json.hpp>

namespace soda::test {

struct http_result {
  unsigned status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  nlohmann::json json() const;  // throws if the body is not JSON
  std::string header(const std::string& lower_name) const;
};

using header_map = std::map<std::string, std::string>;

class connection {
 public:
  explicit connection(unsigned short port);
  http_result request(const std::string& method, const std::string& target,
                      const std::string& body = {}, const header_map& headers = {});
  bool is_open() const;

 private:
  boost::asio::io_context ioc_;
  boost::beast::tcp_stream stream_;
};

http_result http_get(unsigned short port, const std::string& target, const header_map& headers = {});
http_result http_post(unsigned short port, const std::string& target, const std::string& body,
                      const header_map& headers = {});
header_map bearer(const std::string& token);

}  // namespace soda::test
