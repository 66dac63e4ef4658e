#include "http/api.hpp"

#include "tokens.hpp"

namespace soda::server::http {
namespace {

using verb = beast_http::verb;

struct route_spec {
  verb method;
  const char* pattern;
};

// The one list of routes; docs/openapi.yaml must describe exactly these
// (tests/openapi_test.cpp checks).
constexpr route_spec route_table[] = {
    {verb::get, "/healthz"},
    {verb::get, "/metrics"},
    {verb::post, "/api/accounts"},
    {verb::get, "/api/accounts/me"},
    {verb::post, "/api/models"},
    {verb::get, "/api/models"},
    {verb::get, "/api/models/{id}"},
    {verb::get, "/api/models/{id}/xml"},
    {verb::post, "/api/models/{id}/retire"},
    {verb::get, "/api/ladder"},
    {verb::post, "/api/bouts"},
    {verb::get, "/api/bouts"},
    {verb::get, "/api/bouts/{id}"},
    {verb::get, "/api/bouts/{id}/replay"},
    {verb::get, "/api/bouts/{id}/live"},
    {verb::get, "/api/tv"},
    {verb::post, "/api/leagues"},
    {verb::get, "/api/leagues"},
    {verb::get, "/api/leagues/{id}"},
    {verb::post, "/api/leagues/{id}/entries"},
    {verb::get, "/api/ladder/progress"},
    {verb::get, "/api/ladder/matrix"},
    {verb::get, "/api/models/{id}/facts"},
};

}  // namespace

std::vector<std::string> api::route_names() {
  std::vector<std::string> out;
  for (const auto& r : route_table) {
    out.push_back(std::string(beast_http::to_string(r.method)) + " " + r.pattern);
  }
  return out;
}

api::api(services s) : s_(s) { add_routes(); }

void api::add_routes() {
  using self = api;
  using member = void (self::*)(const request&, const route_match&, responder) const;
  const member handlers[] = {
      &self::healthz,     &self::get_metrics, &self::create_account, &self::me,
      &self::upload_model, &self::list_models, &self::get_model,     &self::get_model_xml,
      &self::retire_model, &self::get_ladder,  &self::create_bout,    &self::list_bouts,
      &self::get_bout,     &self::get_replay,  &self::live_bout,      &self::tv,
      &self::create_league, &self::list_leagues, &self::get_league, &self::enter_league,
      &self::get_ladder_progress, &self::get_ladder_matrix, &self::get_model_facts,
  };
  static_assert(std::size(handlers) == std::size(route_table));
  for (std::size_t i = 0; i < std::size(route_table); ++i) {
    router_.add(route_table[i].method, route_table[i].pattern,
                [this, fn = handlers[i]](const request& req, const route_match& m, responder r) {
                  (this->*fn)(req, m, std::move(r));
                });
  }
}

void api::handle(const request& req, const route_match& m, responder respond) const {
  if (m.found) return m.found->fn(req, m, std::move(respond));
  if (!m.allow.empty()) {
    auto r = error_reply(req, beast_http::status::method_not_allowed, "method_not_allowed",
                         std::string(req.method_string()) + " is not allowed here; use " + m.allow);
    return respond(std::move(r));
  }
  const auto target = std::string_view(req.target());
  if ((req.method() == verb::get || req.method() == verb::head) && !target.starts_with("/api/") &&
      !s_.settings.web_root.empty()) {
    return static_file(req, m, std::move(respond));
  }
  respond(error_reply(req, beast_http::status::not_found, "not_found",
                      "there is nothing at " + std::string(target.substr(0, target.find('?')))));
}

std::optional<identity> api::authenticate(const request& req) const {
  const auto header = std::string_view(req[beast_http::field::authorization]);
  constexpr std::string_view scheme = "Bearer ";
  if (!header.starts_with(scheme)) return std::nullopt;
  const auto token = header.substr(scheme.size());
  if (token.empty()) return std::nullopt;
  identity who;
  if (!s_.settings.admin_token.empty() && constant_time_equal(token, s_.settings.admin_token)) {
    who.admin = true;
    return who;
  }
  who.account = s_.store.account_by_token(token_hash(token));
  if (!who.account) return std::nullopt;
  return who;
}

}  // namespace soda::server::http
