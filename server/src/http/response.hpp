// What a handler answers with: a Beast message_generator plus the status it
// carries (kept for metrics, since a generator hides its header). Every
// error is JSON {"error":{"code","message",...}}: `code` is stable snake_case
// for programs, `message` one plain sentence for people.
#pragma once

#include <string>
#include <string_view>

#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

namespace soda::server::http {

struct bad_parameter;

namespace beast_http = boost::beast::http;
using request = beast_http::request<beast_http::string_body>;

struct reply {
  unsigned status = 200;
  beast_http::message_generator message;
};

// Without a request: only for answers to what is not a valid request.
template <class Body>
reply make_reply(beast_http::response<Body>&& res) {
  const unsigned status = res.result_int();
  return {status, beast_http::message_generator(std::move(res))};
}

// The answer to `req`. To HEAD (which every GET route answers) it is the same
// header, Content-Length included, with no body.
template <class Body>
reply make_reply(const request& req, beast_http::response<Body>&& res) {
  if (req.method() != beast_http::verb::head) return make_reply(std::move(res));
  if (!res.has_content_length() && !res.chunked()) res.prepare_payload();
  return make_reply(beast_http::response<beast_http::empty_body>(std::move(res.base())));
}

using string_response = beast_http::response<beast_http::string_body>;

// Version and keep-alive follow the request. The *_response forms let a
// handler add headers (Location, Retry-After) before make_reply.
string_response json_response(const request& req, beast_http::status status, std::string serialized);
string_response error_response(const request& req, beast_http::status status, std::string_view code,
                               std::string message, nlohmann::json extra = nlohmann::json::object());
reply json_reply(const request& req, beast_http::status status, const nlohmann::json& body);
reply json_reply(const request& req, beast_http::status status, std::string serialized);
reply text_reply(const request& req, beast_http::status status, std::string body,
                 std::string_view content_type);
reply error_reply(const request& req, beast_http::status status, std::string_view code,
                  std::string message, nlohmann::json extra = nlohmann::json::object());
// 400 bad_parameter: `message` is one sentence, `where` names the field or
// query parameter it is about.
reply bad_parameter_reply(const request& req, std::string where, std::string message);
reply bad_parameter_reply(const request& req, const bad_parameter& p);  // request_parsing.hpp
// 401 with WWW-Authenticate: Bearer; the message tells a missing token from a wrong one.
reply unauthorized_reply(const request& req);

// For errors found before a request was read in full (the connection closes after).
reply error_reply(unsigned version, beast_http::status status, std::string_view code,
                  std::string message);

}  // namespace soda::server::http
