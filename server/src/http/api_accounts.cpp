// POST /api/accounts, GET /api/accounts/me.
#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "json_views.hpp"
#include "storage/accounts.hpp"
#include "storage/models.hpp"
#include "tokens.hpp"

namespace soda::server::http {

void api::create_account(const request& req, const route_match&, responder respond) const {
  using status = beast_http::status;
  const auto parsed = parse_json_object(req.body(), "{\"name\":\"alice\"}");
  if (!parsed) {
    return respond(error_reply(req, status::bad_request, "bad_request", parsed.error().message,
                               {{"where", parsed.error().where}}));
  }
  const auto& body = *parsed;
  const auto it = body.find("name");
  const auto name = it != body.end() && it->is_string() ? it->get<std::string>() : std::string();
  if (!valid_account_name(name)) {
    return respond(error_reply(req, status::bad_request, "bad_name",
                               "an account name is 1 to 32 letters, digits, '_', '-' or '.'",
                               {{"where", "name"}}));
  }
  if (name == "house") {
    return respond(error_reply(req, status::conflict, "name_taken",
                               "the name 'house' is kept for the server's own models",
                               {{"where", "name"}}));
  }
  const auto token = new_token();
  const auto created = s_.db.write(storage::accounts::create, name, token_hash(token));
  if (!created) {
    return respond(error_reply(req, status::conflict, "name_taken",
                               "the account name '" + name + "' is taken", {{"where", "name"}}));
  }
  auto out = account_json(*created);
  out["token"] = token;
  respond(json_reply(req, status::created, out));
}

void api::me(const request& req, const route_match&, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  if (!who->account) {
    return respond(json_reply(req, beast_http::status::ok, nlohmann::json{{"admin", true}}));
  }
  auto out = account_json(*who->account);
  out["admin"] = false;
  out["models"] = s_.db.read(storage::models::count, who->account->id);
  respond(json_reply(req, beast_http::status::ok, out));
}

}  // namespace soda::server::http
