#include "http/response.hpp"

#include "http/request_parsing.hpp"

#include "json_text.hpp"

namespace soda::server::http {
namespace {

constexpr std::string_view server_name = "sodasumo-server/0.1.0";

beast_http::response<beast_http::string_body> base(unsigned version, bool keep_alive,
                                                   beast_http::status status,
                                                   std::string_view content_type, std::string body) {
  beast_http::response<beast_http::string_body> res{status, version};
  res.set(beast_http::field::server, server_name);
  res.set(beast_http::field::content_type, content_type);
  res.keep_alive(keep_alive);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

}  // namespace

string_response json_response(const request& req, beast_http::status status, std::string serialized) {
  return base(req.version(), req.keep_alive(), status, "application/json", std::move(serialized));
}

string_response error_response(const request& req, beast_http::status status, std::string_view code,
                               std::string message, nlohmann::json extra) {
  nlohmann::json error = std::move(extra);
  error["code"] = code;
  error["message"] = std::move(message);
  return json_response(req, status, to_json_text({{"error", std::move(error)}}));
}

reply json_reply(const request& req, beast_http::status status, std::string serialized) {
  return make_reply(req, json_response(req, status, std::move(serialized)));
}

reply json_reply(const request& req, beast_http::status status, const nlohmann::json& body) {
  return json_reply(req, status, to_json_text(body));
}

reply text_reply(const request& req, beast_http::status status, std::string body,
                 std::string_view content_type) {
  return make_reply(req, base(req.version(), req.keep_alive(), status, content_type, std::move(body)));
}

reply error_reply(const request& req, beast_http::status status, std::string_view code,
                  std::string message, nlohmann::json extra) {
  return make_reply(req, error_response(req, status, code, std::move(message), std::move(extra)));
}

reply unauthorized_reply(const request& req) {
  const bool sent = !std::string_view(req[beast_http::field::authorization]).empty();
  nlohmann::json body{
      {"error",
       {{"code", "unauthorized"},
        {"message", sent ? "the API token is not valid"
                         : "this needs an API token: send 'Authorization: Bearer <token>' "
                           "(POST /api/accounts gives you one)"}}}};
  auto res = base(req.version(), req.keep_alive(), beast_http::status::unauthorized,
                  "application/json", to_json_text(body));
  res.set(beast_http::field::www_authenticate, "Bearer");
  return make_reply(req, std::move(res));
}

reply error_reply(unsigned version, beast_http::status status, std::string_view code,
                  std::string message) {
  nlohmann::json body{{"error", {{"code", code}, {"message", std::move(message)}}}};
  return make_reply(base(version, false, status, "application/json", to_json_text(body)));
}

reply bad_parameter_reply(const request& req, std::string where, std::string message) {
  return error_reply(req, beast_http::status::bad_request, "bad_parameter", std::move(message),
                     {{"where", std::move(where)}});
}

reply bad_parameter_reply(const request& req, const bad_parameter& p) {
  return bad_parameter_reply(req, p.where, p.message);
}

}  // namespace soda::server::http
