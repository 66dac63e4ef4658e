#include "http/api.hpp"
#include "storage/accounts.hpp"

#include "http/handler_guard.hpp"
#include "soda/utf8.hpp"
#include "tokens.hpp"

namespace soda::server::http {
namespace {

using verb = beast_http::verb;

struct route_spec {
  verb method;
  const char* pattern;
  route_cost cost = route_cost::cheap;  // which per-address limit applies (edge_limits)
};

constexpr auto costly = route_cost::costly;

// The one list of routes; docs/openapi.yaml must describe exactly these
// (tests/openapi_test.cpp checks).
constexpr route_spec route_table[] = {
    {verb::get, "/healthz"},
    {verb::get, "/metrics"},
    {verb::post, "/api/accounts", route_cost::account},
    {verb::get, "/api/accounts/me"},
    {verb::post, "/api/models", costly},
    {verb::get, "/api/models"},
    {verb::get, "/api/models/{id}"},
    {verb::get, "/api/models/{id}/xml"},
    {verb::post, "/api/models/{id}/retire"},
    {verb::get, "/api/ladder"},
    {verb::post, "/api/bouts", costly},
    {verb::get, "/api/bouts"},
    {verb::get, "/api/bouts/{id}"},
    {verb::get, "/api/bouts/{id}/replay", costly},
    {verb::get, "/api/bouts/{id}/live", costly},
    {verb::get, "/api/tv", costly},
    {verb::post, "/api/leagues", costly},
    {verb::get, "/api/leagues"},
    {verb::get, "/api/leagues/{id}"},
    {verb::post, "/api/leagues/{id}/entries", costly},
    {verb::get, "/api/ladder/progress"},
    {verb::get, "/api/ladder/matrix"},
    {verb::get, "/api/models/{id}/facts"},
    {verb::get, "/api/openapi.yaml"},
    {verb::post, "/api/models/import", costly},
    {verb::post, "/api/models/validate", costly},
    {verb::post, "/api/preview", route_cost::preview},
    {verb::post, "/api/evaluate", costly},
};

}  // namespace

std::vector<std::string> api::route_names() {
  std::vector<std::string> out;
  for (const auto& r : route_table) {
    out.push_back(std::string(beast_http::to_string(r.method)) + " " + r.pattern);
  }
  return out;
}

route_cost api::cost_of(std::size_t route) {
  return route < std::size(route_table) ? route_table[route].cost : route_cost::cheap;
}

api::api(services s)
    : s_(s),
      account_previews_({static_cast<double>(s.settings.account_previews_per_minute),
                         s.settings.account_previews_per_minute / 60.0},
                        static_cast<std::size_t>(s.settings.rate_table_size)),
      account_evaluations_({static_cast<double>(s.settings.evaluations_per_hour),
                            s.settings.evaluations_per_hour / 3600.0},
                           static_cast<std::size_t>(s.settings.rate_table_size)) {
  add_routes();
}

std::optional<reply> api::over_account_rate(const request& req, const identity& who,
                                            account_rate_limiter& limiter, const std::string& what,
                                            int per, const char* period) const {
  if (!who.account) return std::nullopt;
  const auto wait = limiter.take(who.account->id);
  if (!wait) return std::nullopt;
  const auto seconds = std::to_string(wait->count());
  auto res = error_response(req, beast_http::status::too_many_requests, "rate_limited",
                            "this account has asked for " + std::to_string(per) + " " + what +
                                " in the last " + period + "; try again in " + seconds + " s",
                            {{"retry_after", wait->count()}});
  res.set(beast_http::field::retry_after, seconds);
  return make_reply(req, std::move(res));
}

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
      &self::get_openapi,
      &self::import_model,
      &self::validate_model, &self::preview, &self::evaluate,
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
  guard(req, s_.stats, std::move(respond), [&](responder answer) { dispatch(req, m, std::move(answer)); });
}

std::optional<reply> api::refuse_target(const request& req) {
  if (valid_utf8(req.target())) return std::nullopt;
  return error_reply(req, beast_http::status::bad_request, "bad_request",
                     "the request target is not valid UTF-8 (" +
                         describe_invalid_utf8(req.target()) + ")",
                     {{"where", "target"}});
}

void api::dispatch(const request& req, const route_match& m, responder respond) const {
  // The target is the one part of a request every route quotes back (a path
  // segment in "there is no bout ..."); refuse it whole before any route
  // sees it. Percent-escapes stay undecoded in paths, and queries check
  // what they decode to (request_parsing).
  if (auto refused = refuse_target(req)) return respond(std::move(*refused));
  if (s_.settings.role == node_role::worker) {
    // A worker answers its orchestrator only; clients use the api nodes.
    const auto path = std::string_view(req.target()).substr(0, std::string_view(req.target()).find('?'));
    if (path != "/healthz" && path != "/metrics") {
      return respond(error_reply(req, beast_http::status::not_found, "worker_node",
                                 "this node only plays bouts (--role worker); the API is on the api nodes",
                                 {{"where", "target"}}));
    }
  }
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
  return authenticate_token(header.substr(scheme.size()));
}

std::optional<identity> api::authenticate_token(std::string_view token) const {
  if (token.empty()) return std::nullopt;
  identity who;
  if (!s_.settings.admin_token.empty() && constant_time_equal(token, s_.settings.admin_token)) {
    who.admin = true;
    return who;
  }
  who.account = s_.db.read(storage::accounts::by_token, token_hash(token));
  if (!who.account) return std::nullopt;
  return who;
}

}  // namespace soda::server::http
