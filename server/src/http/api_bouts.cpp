// Bouts on request, bout status and lists, replays.
#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "http/shared_body.hpp"
#include "json_text.hpp"
#include "json_views.hpp"
#include "soda/bout.hpp"
#include "soda/ruleset.hpp"
#include "storage/bouts.hpp"
#include "storage/models.hpp"
#include "utc_time.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

}  // namespace

void api::create_bout(const request& req, const route_match&, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  const auto parsed = parse_json_object(req.body(), "{\"left\":1,\"right\":2}");
  if (!parsed) {
    return respond(error_reply(req, status::bad_request, "bad_request", parsed.error().message,
                               {{"where", parsed.error().where}}));
  }
  const auto& body = *parsed;
  storage::bout_spec spec;
  spec.kind = storage::bout_kind::challenge;
  spec.ruleset = s_.settings.ladder_settings.ruleset;
  if (who->account) spec.requested_by = who->account->id;
  for (const char* side : {"left", "right"}) {
    const auto field = model_id_field(body, side);
    if (!field) return respond(bad_parameter_reply(req, field.error()));
    const auto id = *field;
    const auto model = s_.db.read(storage::models::find, id);
    if (!model) {
      return respond(error_reply(req, status::not_found, "not_found",
                                 "there is no model " + std::to_string(id), {{"where", side}}));
    }
    if (model->retired) {
      return respond(error_reply(req, status::conflict, "model_retired",
                                 "model " + std::to_string(id) + " is retired", {{"where", side}}));
    }
    (std::string_view(side) == "left" ? spec.left_id : spec.right_id) = id;
  }
  if (auto it = body.find("ruleset"); it != body.end()) {
    const auto rules = it->is_string() ? parse_ruleset(it->get<std::string>()) : std::nullopt;
    if (!rules) return respond(bad_parameter_reply(req, "ruleset", "ruleset must be \"classic\" or \"arena\""));
    spec.ruleset = *rules;
  }
  const auto seconds = int_field(body, "seconds", 1, max_bout_seconds);
  if (!seconds) return respond(bad_parameter_reply(req, seconds.error()));
  if (*seconds) spec.seconds = static_cast<int>(**seconds);
  if (auto it = body.find("directions"); it != body.end()) {
    if (!it->is_object()) {
      return respond(bad_parameter_reply(req, "directions", "directions must be an object {\"left\",\"right\"}"));
    }
    for (const char* side : {"left", "right"}) {
      const auto d = it->find(side);
      if (d == it->end()) continue;
      const auto dir = d->is_string() ? parse_direction(d->get<std::string>()) : std::nullopt;
      if (!dir) {
        return respond(bad_parameter_reply(req, std::string("directions.") + side,
                                 "a direction is as-saved, inverted, mirrored or auto"));
      }
      (std::string_view(side) == "left" ? spec.left_dir : spec.right_dir) = *dir;
    }
  }
  if (auto it = body.find("live"); it != body.end()) {
    if (!it->is_boolean()) return respond(bad_parameter_reply(req, "live", "live must be true or false"));
    spec.live = it->get<bool>();
  }
  const auto id = s_.db.write(storage::bouts::insert_within, storage::new_bout{spec, storage::priority_challenge},
                              s_.settings.max_queued_challenges, utc_now_text());
  if (!id) {
    auto res = error_response(req, status::too_many_requests, "rate_limited",
                              "this account already has " +
                                  std::to_string(s_.settings.max_queued_challenges) +
                                  " bouts waiting; try again when they finish");
    res.set(beast_http::field::retry_after, "10");
    return respond(make_reply(req, std::move(res)));
  }
  s_.events.publish(events::bouts_queued{1});
  const auto url = "/api/bouts/" + std::to_string(*id);
  auto res = json_response(req, status::accepted,
                           to_json_text({{"id", *id}, {"status", "queued"}, {"url", url}}));
  res.set(beast_http::field::location, url);
  respond(make_reply(req, std::move(res)));
}

void api::get_bout(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  const auto bout = id ? s_.db.read(storage::bouts::find, *id) : std::nullopt;
  if (!bout) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no bout " + m.params.at(0)));
  }
  auto j = bout_json(*bout);
  if (const auto viewers = s_.live.viewers_of(bout->id)) j["viewers"] = *viewers;
  respond(json_reply(req, status::ok, j));
}

void api::list_bouts(const request& req, const route_match& m, responder respond) const {
  const auto query = parse_query(m.query);
  if (!query) {
    return respond(bad_parameter_reply(req, query.error()));
  }
  const auto page = parse_paging(*query);
  if (!page) return respond(bad_parameter_reply(req, page.error()));
  std::optional<storage::row_id> model;
  if (auto it = query->find("model"); it != query->end()) {
    model = parse_id(it->second);
    if (!model) return respond(bad_parameter_reply(req, "model", "model must be a model id"));
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& b : s_.db.read(storage::bouts::list, model, page->offset, page->limit)) list.push_back(bout_json(b));
  respond(json_reply(req, status::ok, nlohmann::json{{"bouts", std::move(list)}}));
}

void api::get_replay(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  if (!id) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no bout " + m.params.at(0)));
  }
  // The worker answers after the request's owner has moved on, so keep what
  // the reply needs by value.
  const unsigned version = req.version();
  const bool keep_alive = req.keep_alive();
  const auto method = req.method();
  s_.replays.fetch(*id, [version, keep_alive, method, id = *id, respond](bouts::replay_outcome out) {
    request shape{method, "/", version};
    shape.keep_alive(keep_alive);
    if (out.failure) {
      using f = bouts::replay_failure;
      switch (*out.failure) {
        case f::not_found:
          return respond(error_reply(shape, status::not_found, "not_found", out.message));
        case f::not_finished:
          return respond(error_reply(shape, status::conflict, "not_finished", out.message));
        case f::engine_changed:
          return respond(error_reply(shape, status::conflict, "engine_changed", out.message));
        case f::mismatch:
          return respond(error_reply(shape, status::internal_server_error, "replay_mismatch",
                                     out.message));
        case f::error:
          return respond(error_reply(shape, status::internal_server_error, "internal", out.message));
        case f::too_large:
          return respond(error_reply(shape, status::internal_server_error, "replay_too_large",
                                     out.message));
        case f::busy:
        case f::stopping: {
          const bool busy = *out.failure == f::busy;
          auto res = error_response(shape, status::service_unavailable, busy ? "busy" : "stopping",
                                    out.message);
          res.set(beast_http::field::retry_after, busy ? "5" : "30");
          return respond(make_reply(shape, std::move(res)));
        }
      }
    }
    beast_http::response<shared_bytes_body> res{status::ok, version};
    res.set(beast_http::field::content_type, "application/vnd.sodasumo.replay");
    res.set(beast_http::field::content_disposition,
            "attachment; filename=\"bout-" + std::to_string(id) + ".ssrp\"");
    res.set(beast_http::field::cache_control, "public, max-age=31536000, immutable");
    res.keep_alive(keep_alive);
    res.body() = std::move(out.bytes);  // shared with the cache, not copied
    res.prepare_payload();
    respond(make_reply(shape, std::move(res)));
  });
}

}  // namespace soda::server::http
