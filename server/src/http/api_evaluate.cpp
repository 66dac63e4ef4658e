// POST /api/evaluate (issue 15): candidate models, not stored, each in a match
// (two legs, automatic directions) against each of some stored models, played
// on the sandbox's evaluation threads (bouts/sandbox.hpp). Token required;
// limited per account, bounded by max_candidates x max_opponents x max_seconds.
#include "bouts/bout_runner.hpp"
#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/ruleset.hpp"
#include "storage/models.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

constexpr std::size_t max_candidates = 16;
constexpr std::size_t max_opponents = 16;
constexpr int max_evaluation_seconds = 60;
constexpr int default_evaluation_seconds = 20;

// The array in `key`, of 1 to `most` elements.
const nlohmann::json* bounded_array(const nlohmann::json& body, const char* key, std::size_t most) {
  const auto it = body.find(key);
  if (it == body.end() || !it->is_array() || it->empty() || it->size() > most) return nullptr;
  return &*it;
}

nlohmann::json leg_json(const soda::bout_result& r, const char* side) {
  return {{"side", side},
          {"score", r.score},
          {"winner", std::string(to_string(r.result))},
          {"trajectory_hash", bouts::hash_hex(r.trajectory_hash)}};
}

}  // namespace

void api::evaluate(const request& req, const route_match&, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  const auto parsed = parse_json_object(req.body(), R"({"candidates":["<xml>"],"opponents":[7]})");
  if (!parsed) {
    return respond(error_reply(req, status::bad_request, "bad_request", parsed.error().message,
                               {{"where", parsed.error().where}}));
  }
  const auto& body = *parsed;
  bouts::evaluation_job job;
  const auto* candidates = bounded_array(body, "candidates", max_candidates);
  if (!candidates) {
    return respond(bad_parameter_reply(req, "candidates",
                             "candidates must be an array of 1 to " + std::to_string(max_candidates) +
                                 " model files (XML text)"));
  }
  std::vector<std::string> hashes;
  for (std::size_t i = 0; i < candidates->size(); ++i) {
    const auto& c = (*candidates)[i];
    const auto at = "candidates[" + std::to_string(i) + "]";
    if (!c.is_string()) return respond(bad_parameter_reply(req, at, at + " must be a model file (XML text)"));
    auto loaded = load_model(c.get_ref<const std::string&>());
    if (!loaded) {
      const auto& e = loaded.error();
      return respond(error_reply(req, status::unprocessable_entity, "invalid_model",
                                 at + ": " + e.to_string(),
                                 {{"where", e.where.empty() ? at : at + ": " + e.where}}));
    }
    hashes.push_back(canonical_hash(*loaded));
    job.candidates.push_back(std::make_shared<const soda::model>(std::move(*loaded)));
  }
  const auto* opponents = bounded_array(body, "opponents", max_opponents);
  if (!opponents) {
    return respond(bad_parameter_reply(req, "opponents",
                             "opponents must be an array of 1 to " + std::to_string(max_opponents) +
                                 " model ids"));
  }
  for (std::size_t i = 0; i < opponents->size(); ++i) {
    const auto& o = (*opponents)[i];
    const auto at = "opponents[" + std::to_string(i) + "]";
    if (!o.is_number_integer() || o.get<std::int64_t>() <= 0) {
      return respond(bad_parameter_reply(req, at, at + " must be a model id"));
    }
    const auto id = o.get<std::int64_t>();
    if (!s_.db.read(storage::models::find, id)) {
      return respond(error_reply(req, status::not_found, "not_found",
                                 "there is no model " + std::to_string(id), {{"where", at}}));
    }
    job.opponents.push_back(id);
  }
  if (auto it = body.find("ruleset"); it != body.end()) {
    const auto rules = it->is_string() ? parse_ruleset(it->get<std::string>()) : std::nullopt;
    if (!rules) return respond(bad_parameter_reply(req, "ruleset", "ruleset must be \"classic\" or \"arena\""));
    job.settings.rules = *rules;
  }
  const auto seconds = int_field(body, "seconds", 1, max_evaluation_seconds);
  if (!seconds) return respond(bad_parameter_reply(req, seconds.error()));
  job.settings.seconds = static_cast<int>(seconds->value_or(default_evaluation_seconds));
  // Counted once it is known to be playable: a refused request costs the
  // account nothing (the address's costly bucket has counted it).
  if (auto refused = over_account_rate(req, *who, account_evaluations_, "evaluations",
                                       s_.settings.evaluations_per_hour, "hour")) {
    return respond(std::move(*refused));
  }

  const unsigned version = req.version();
  const bool keep_alive = req.keep_alive();
  const auto method = req.method();
  s_.sandbox.evaluate(
      std::move(job),
      [version, keep_alive, method, respond, hashes = std::move(hashes)](
          bouts::sandbox_outcome<std::vector<bouts::candidate_evaluation>> out) {
        request shape{method, "/", version};
        shape.keep_alive(keep_alive);
        if (out.failure) return respond(sandbox_refusal(shape, *out.failure, out.message, "30"));
        nlohmann::json results = nlohmann::json::array();
        nlohmann::json points = nlohmann::json::array();
        for (std::size_t i = 0; i < out.value->size(); ++i) {
          const auto& e = (*out.value)[i];
          nlohmann::json per_opponent = nlohmann::json::array();
          for (const auto& m : e.matches) {
            per_opponent.push_back({{"id", m.opponent},
                                    {"points", m.points},
                                    {"bouts", {leg_json(m.legs[0], "left"), leg_json(m.legs[1], "right")}}});
          }
          results.push_back({{"candidate", i}, {"hash", hashes[i]}, {"opponents", std::move(per_opponent)}});
          points.push_back(e.points);
        }
        respond(json_reply(shape, status::ok,
                           nlohmann::json{{"results", std::move(results)}, {"points", std::move(points)}}));
      });
}

}  // namespace soda::server::http
