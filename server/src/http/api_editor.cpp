// The editor's routes (issue 14): POST /api/models/validate parses a model and
// says what the loader thinks of it; POST /api/preview plays it on a sandbox
// thread (bouts/sandbox.hpp) and answers the replay, storing nothing.
#include <charconv>

#include <fmt/format.h>

#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "http/shared_body.hpp"
#include "json_text.hpp"
#include "soda/bout.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/ruleset.hpp"
#include "storage/models.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

constexpr int max_preview_seconds = 20;
constexpr int default_preview_seconds = 10;

// The body as a model file, before the loader sees it: present, within the
// loader's size limit (the body limit may be set higher), UTF-8.
std::optional<reply> refuse_model_body(const request& req) {
  const std::string_view body = req.body();
  if (body.empty()) {
    return bad_parameter_reply(req, "body", "the body is empty; send the model's XML as the body");
  }
  if (body.size() > soda::default_limits.max_file_bytes) {
    return error_reply(req, status::payload_too_large, "payload_too_large",
                       "a model file is at most " + std::to_string(soda::default_limits.max_file_bytes) +
                           " bytes; this one is " + std::to_string(body.size()),
                       {{"where", "body"}});
  }
  if (auto bad = utf8_problem(body, "body", "the body")) {
    return bad_parameter_reply(req, bad->where, bad->message);
  }
  return std::nullopt;
}

// `name` from the query, an int in [lo, hi], or `fallback` when absent.
tl::expected<int, bad_parameter> int_param(const std::map<std::string, std::string>& q,
                                           const std::string& name, int lo, int hi, int fallback) {
  const auto it = q.find(name);
  if (it == q.end()) return fallback;
  int v = 0;
  const auto& text = it->second;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || text.empty() || v < lo || v > hi) {
    return tl::unexpected(bad_parameter{
        name, name + " must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi)});
  }
  return v;
}

// A stored model's id in query parameter `name`: 400 if malformed, 404 if unknown.
tl::expected<storage::row_id, reply> stored_model_param(const request& req, storage::database& db,
                                                        const std::string& name, const std::string& text) {
  const auto id = parse_id(text);
  if (!id) return tl::unexpected(bad_parameter_reply(req, name, name + " must be a model id"));
  if (!db.read(storage::models::find, *id)) {
    return tl::unexpected(error_reply(req, status::not_found, "not_found",
                                      "there is no model " + text, {{"where", name}}));
  }
  return *id;
}

}  // namespace

reply api::sandbox_refusal(const request& shape, bouts::sandbox_failure failure,
                           const std::string& message, const char* busy_retry_after) {
  if (failure == bouts::sandbox_failure::error) {
    return error_reply(shape, status::internal_server_error, "internal", message);
  }
  const bool busy = failure == bouts::sandbox_failure::busy;
  auto res = error_response(shape, status::service_unavailable, busy ? "busy" : "stopping", message);
  res.set(beast_http::field::retry_after, busy ? busy_retry_after : "30");
  return make_reply(shape, std::move(res));
}

void api::validate_model(const request& req, const route_match&, responder respond) const {
  if (auto refused = refuse_model_body(req)) return respond(std::move(*refused));
  const auto loaded = load_model(req.body());
  if (!loaded) {
    const auto& e = loaded.error();
    nlohmann::json error{{"code", "invalid_model"}, {"message", e.to_string()}};
    if (!e.where.empty()) error["where"] = e.where;
    return respond(json_reply(req, status::ok, nlohmann::json{{"valid", false}, {"error", error}}));
  }
  const auto hash = canonical_hash(*loaded);
  const auto duplicate = s_.db.read(storage::models::by_hash, hash);
  // No natural direction: it costs a 60 s solo run, which POST /api/preview
  // does on a sandbox thread (X-Soda-Natural-Direction); this route only parses.
  respond(json_reply(req, status::ok,
                     nlohmann::json{{"valid", true},
                                    {"name", loaded->name},
                                    {"masses", loaded->masses.size()},
                                    {"springs", loaded->springs.size()},
                                    {"muscles", loaded->muscles.size()},
                                    {"hash", hash},
                                    {"duplicate_of", duplicate ? nlohmann::json(*duplicate)
                                                               : nlohmann::json(nullptr)}}));
}

void api::preview(const request& req, const route_match& m, responder respond) const {
  // A wrong token is refused, not ignored: its owner means to be counted as an account.
  std::optional<identity> who;
  if (!std::string_view(req[beast_http::field::authorization]).empty()) {
    who = authenticate(req);
    if (!who) return respond(unauthorized_reply(req));
  }
  const auto query = parse_query(m.query);
  if (!query) return respond(bad_parameter_reply(req, query.error()));

  bouts::preview_job job;
  if (auto it = query->find("ruleset"); it != query->end()) {
    const auto rules = parse_ruleset(it->second);
    if (!rules) return respond(bad_parameter_reply(req, "ruleset", "ruleset must be classic or arena"));
    job.settings.rules = *rules;
  }
  const auto seconds = int_param(*query, "seconds", 1, max_preview_seconds, default_preview_seconds);
  if (!seconds) return respond(bad_parameter_reply(req, seconds.error()));
  job.settings.seconds = *seconds;
  for (const char* side : {"left", "right"}) {
    const auto it = query->find(side);
    if (it == query->end()) continue;
    const auto d = parse_direction(it->second);
    if (!d) {
      return respond(bad_parameter_reply(req, side, "a direction is as-saved, inverted, mirrored or auto"));
    }
    (std::string_view(side) == "left" ? job.settings.left : job.settings.right) = *d;
  }
  if (auto it = query->find("model"); it != query->end()) {
    if (!req.body().empty()) {
      return respond(bad_parameter_reply(req, "body", "send model=ID or the model's XML as the body, not both"));
    }
    auto id = stored_model_param(req, s_.db, "model", it->second);
    if (!id) return respond(std::move(id.error()));
    job.model_id = *id;
  } else {
    if (auto refused = refuse_model_body(req)) return respond(std::move(*refused));
    auto loaded = load_model(req.body());
    if (!loaded) {
      const auto& e = loaded.error();
      return respond(error_reply(req, status::unprocessable_entity, "invalid_model", e.to_string(),
                                 {{"where", e.where}}));
    }
    job.model = std::make_shared<const soda::model>(std::move(*loaded));
  }
  if (auto it = query->find("opponent"); it != query->end()) {
    auto id = stored_model_param(req, s_.db, "opponent", it->second);
    if (!id) return respond(std::move(id.error()));
    job.opponent_id = *id;
  }
  // Without a token the edge has counted this against the address; with one,
  // it counts against the account once it is known to be playable.
  if (who) {
    if (auto refused = over_account_rate(req, *who, account_previews_, "previews",
                                         s_.settings.account_previews_per_minute, "minute")) {
      return respond(std::move(*refused));
    }
  }
  if (stopping_) {
    auto res = error_response(req, status::service_unavailable, "stopping", "the server is stopping");
    res.set(beast_http::field::retry_after, "30");
    return respond(make_reply(req, std::move(res)));
  }

  // The sandbox answers after the request's owner has moved on: keep what
  // the reply needs by value.
  const unsigned version = req.version();
  const bool keep_alive = req.keep_alive();
  const auto method = req.method();
  s_.sandbox.preview(std::move(job), [version, keep_alive, method,
                                      respond](bouts::sandbox_outcome<bouts::preview_output> out) {
    request shape{method, "/", version};
    shape.keep_alive(keep_alive);
    if (out.failure) return respond(sandbox_refusal(shape, *out.failure, out.message, "5"));
    auto& p = *out.value;
    beast_http::response<shared_bytes_body> res{status::ok, version};
    res.set(beast_http::field::content_type, "application/vnd.sodasumo.replay");
    res.set(beast_http::field::cache_control, "no-store");
    res.set("X-Soda-Distance", fmt::format("{}", p.distance));
    res.set("X-Soda-Natural-Direction", p.natural_direction > 0 ? "right" : "left");
    res.keep_alive(keep_alive);
    res.body() = std::make_shared<const std::vector<std::uint8_t>>(std::move(p.replay));
    res.prepare_payload();
    respond(make_reply(shape, std::move(res)));
  });
}

}  // namespace soda::server::http
