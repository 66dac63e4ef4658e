// Models and the ladder: upload, list, show, download, retire; GET /api/ladder.
#include <variant>

#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "json_text.hpp"
#include "json_views.hpp"
#include "ladder/match_completion.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "storage/accounts.hpp"
#include "storage/bouts.hpp"
#include "storage/models.hpp"
#include "storage/pairings.hpp"
#include "utc_time.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

// GET /api/models/{id} lists at most this many children (the newest).
constexpr int max_family_children = 50;
// A ladder search is a name or owner fragment: longer than any name can be is a mistake.
constexpr std::size_t max_ladder_query = 64;

}  // namespace

void api::upload_model(const request& req, const route_match& m, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  if (!who->account) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "the admin token owns no models; upload with an account's token"));
  }
  const auto query = parse_query(m.query);
  if (!query) return respond(bad_parameter_reply(req, query.error()));
  std::optional<std::string> name;
  if (auto it = query->find("name"); it != query->end()) name = it->second;
  std::optional<storage::row_id> parent;
  if (auto it = query->find("parent"); it != query->end()) {
    parent = parse_id(it->second);
    if (!parent) {
      return respond(error_reply(req, status::bad_request, "bad_parameter",
                                 "parent must be a model id", {{"where", "parent"}}));
    }
  }
  accept_model(req, *who->account, req.body(), std::move(name), "unnamed", parent, respond);
}

void api::accept_model(const request& req, const storage::account& owner, std::string_view xml,
                       std::optional<std::string> name, const std::string& fallback_name,
                       std::optional<storage::row_id> parent, const responder& respond) const {
  if (xml.empty()) {
    return respond(error_reply(req, status::unprocessable_entity, "invalid_model",
                               "the body is empty; send the model's XML as the body",
                               {{"where", "body"}}));
  }
  auto loaded = load_model(xml);
  if (!loaded) {
    const auto& e = loaded.error();
    return respond(error_reply(req, status::unprocessable_entity, "invalid_model", e.to_string(),
                               {{"where", e.where}}));
  }
  storage::new_model nm;
  nm.owner_id = owner.id;
  nm.name = name ? std::move(*name) : loaded->name;
  if (nm.name.empty()) nm.name = fallback_name;
  if (nm.name.empty()) nm.name = "unnamed";
  if (!valid_model_name(nm.name)) {
    return respond(error_reply(req, status::bad_request, "bad_parameter",
                               "a model name is 1 to 64 printable characters",
                               {{"where", "name"}}));
  }
  if (parent) {
    if (!s_.db.read(storage::models::find, *parent)) {
      return respond(error_reply(req, status::not_found, "not_found",
                                 "there is no model " + std::to_string(*parent) +
                                     " to be this one's parent",
                                 {{"where", "parent"}}));
    }
    nm.parent_id = parent;
  }
  nm.xml = std::string(xml);
  nm.hash = canonical_hash(*loaded);
  nm.masses = static_cast<int>(loaded->masses.size());
  nm.springs = static_cast<int>(loaded->springs.size());
  nm.muscles = static_cast<int>(loaded->muscles.size());

  auto outcome = s_.db.write(storage::models::insert, nm, std::optional(s_.settings.upload_quota),
                             s_.settings.ladder_settings.prior(), utc_now());
  if (auto* refusal = std::get_if<storage::upload_refusal>(&outcome)) {
    if (const auto* dup = std::get_if<storage::duplicate_model>(refusal)) {
      return respond(error_reply(req, status::conflict, "duplicate_model",
                                 "this creature is already on the server as model " +
                                     std::to_string(dup->existing_id),
                                 {{"existing_id", dup->existing_id}}));
    }
    const auto& quota = std::get<storage::over_quota>(*refusal);
    const auto wait = quota.retry_after.count();
    auto res = error_response(req, status::too_many_requests, "rate_limited",
                              "this account has uploaded " +
                                  std::to_string(s_.settings.upload_quota.models) +
                                  " models within the quota window; try again in " +
                                  std::to_string(wait) + " s",
                              {{"retry_after", wait}});
    res.set(beast_http::field::retry_after, std::to_string(wait));
    return respond(make_reply(req, std::move(res)));
  }
  const auto& model = std::get<storage::model_record>(outcome);
  s_.events.publish(events::model_changed{model.id, events::model_change::uploaded});
  auto res = json_response(req, status::created, to_json_text(model_json(model, std::nullopt)));
  res.set(beast_http::field::location, "/api/models/" + std::to_string(model.id));
  respond(make_reply(req, std::move(res)));
}

void api::list_models(const request& req, const route_match& m, responder respond) const {
  const auto query = parse_query(m.query);
  if (!query) return respond(bad_parameter_reply(req, query.error()));
  const auto page = parse_paging(*query);
  if (!page) return respond(bad_parameter_reply(req, page.error()));
  std::optional<storage::row_id> owner;
  if (auto it = query->find("owner"); it != query->end()) {
    // A name no account could have (a NUL, which PostgreSQL's text cannot
    // even hold) is looked up nowhere.
    const auto account = valid_account_name(it->second)
                             ? s_.db.read(storage::accounts::by_name, it->second)
                             : std::nullopt;
    if (!account) {
      return respond(error_reply(req, status::not_found, "not_found",
                                 "there is no account named '" + it->second + "'",
                                 {{"where", "owner"}}));
    }
    owner = account->id;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& model : s_.db.read(storage::models::list, page->offset, page->limit, owner)) {
    list.push_back(model_json(model, s_.ladder.rank_of(model.id)));
  }
  respond(json_reply(req, status::ok,
                     nlohmann::json{{"models", std::move(list)},
                                    {"total", s_.db.read(storage::models::count, owner)},
                                    {"offset", page->offset},
                                    {"limit", page->limit}}));
}

void api::get_model(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  const auto model = id ? s_.db.read(storage::models::find, *id) : std::nullopt;
  if (!model) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + m.params.at(0)));
  }
  auto out = model_json(*model, s_.ladder.rank_of(model->id));
  nlohmann::json recent = nlohmann::json::array();
  for (const auto& b : s_.db.read(storage::bouts::list, model->id, 0, 10)) recent.push_back(bout_json(b));
  out["recent_bouts"] = std::move(recent);
  nlohmann::json history = nlohmann::json::array();
  for (const auto& match : s_.db.read(storage::pairings::matches_of, model->id, 100)) {
    history.push_back(match_json(match, model->id));
  }
  out["matches_history"] = std::move(history);
  out["family"] = family_json(s_.db.read(storage::models::family_of, model->id, max_family_children));
  respond(json_reply(req, status::ok, out));
}

void api::get_model_xml(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  const auto xml = id ? s_.db.read(storage::models::xml, *id) : std::nullopt;
  if (!xml) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + m.params.at(0)));
  }
  beast_http::response<beast_http::string_body> res{status::ok, req.version()};
  res.set(beast_http::field::content_type, "application/xml");
  res.set(beast_http::field::content_disposition,
          "attachment; filename=\"model-" + std::to_string(*id) + ".xml\"");
  res.set(beast_http::field::cache_control, "public, max-age=31536000, immutable");
  res.keep_alive(req.keep_alive());
  res.body() = *xml;
  res.prepare_payload();
  respond(make_reply(req, std::move(res)));
}

void api::retire_model(const request& req, const route_match& m, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  const auto id = parse_id(m.params.at(0));
  const auto model = id ? s_.db.read(storage::models::find, *id) : std::nullopt;
  if (!model) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + m.params.at(0)));
  }
  if (!who->admin && (!who->account || who->account->id != model->owner_id)) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "only the owner of model " + std::to_string(model->id) +
                                   " (or the admin) may retire it"));
  }
  auto retired = ladder::retire_model(s_.db, model->id);
  if (!retired) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + m.params.at(0)));
  }
  s_.events.publish(events::model_changed{model->id, events::model_change::retired});
  for (auto& b : retired->cancelled) s_.events.publish(events::bout_stored{std::move(b), false});
  respond(json_reply(req, status::ok, model_json(retired->model, std::nullopt)));
}

void api::get_ladder(const request& req, const route_match& m, responder respond) const {
  const auto query = parse_query(m.query);
  if (!query) return respond(bad_parameter_reply(req, query.error()));
  const auto page = parse_paging(*query);
  if (!page) return respond(bad_parameter_reply(req, page.error()));
  if (auto it = query->find("q"); it != query->end() && !it->second.empty()) {
    if (it->second.size() > max_ladder_query) {
      return respond(error_reply(req, status::bad_request, "bad_parameter",
                                 "q is at most " + std::to_string(max_ladder_query) + " bytes",
                                 {{"where", "q"}}));
    }
    return respond(json_reply(req, status::ok,
                              *s_.ladder.search(it->second, page->offset, page->limit)));
  }
  respond(json_reply(req, status::ok, *s_.ladder.page(page->offset, page->limit)));
}

}  // namespace soda::server::http
