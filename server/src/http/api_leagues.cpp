// Community leagues (docs/leagues.md): create, enter, list, show. The
// handlers only check and store; the league scheduler's thread starts
// seasons and rounds. Standings are computed here from the stored results on
// every GET, so they can never disagree with the fixtures shown beside them.
#include <algorithm>
#include <chrono>
#include <map>

#include "http/api.hpp"
#include "http/request_parsing.hpp"
#include "json_text.hpp"
#include "leagues/standings.hpp"
#include "utc_time.hpp"
#include "soda/ruleset.hpp"
#include "storage/leagues.hpp"
#include "storage/models.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;
using nlohmann::json;

// The limits of docs/leagues.md.
constexpr int min_entries = 2, max_entries = 64;
constexpr int max_league_seconds = 300;
constexpr int max_round_interval = 7 * 86400;
constexpr int default_round_interval = 3600;
constexpr int default_max_entries = 16;
constexpr int default_league_seconds = 60;
// A start a little in the past is a clock or a slow client, not a mistake.
constexpr std::chrono::seconds start_grace{60};
constexpr std::chrono::hours max_start_ahead{24 * 366};

// An enum as the API spells it (json would print its number).
template <class E>
std::string word(E e) {
  using soda::to_string;
  using storage::to_string;
  return std::string(to_string(e));
}

template <class T>
json or_null(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

json league_json(const storage::league_record& l) {
  return {{"id", l.id},
          {"name", l.name},
          {"owner", {{"id", l.owner_id}, {"name", l.owner_name}}},
          {"ruleset", word(l.ruleset)},
          {"seconds", l.seconds},
          {"start_at", l.start_at},
          {"round_interval", l.round_interval},
          {"recurrence", word(l.recurrence)},
          {"max_entries", l.max_entries},
          {"entry_count", l.entries},
          {"status", word(l.status)},
          {"reason", or_null(l.reason)},
          {"season", l.season},
          {"series", l.series_id},
          {"previous", or_null(l.previous_id)},
          {"next", or_null(l.next_id)},
          {"rounds", l.rounds},
          {"current_round", l.current_round},
          {"next_round_due", or_null(l.next_round_due)},
          {"created", l.created},
          {"started", or_null(l.started)},
          {"finished", or_null(l.finished)},
          {"url", "/api/leagues/" + std::to_string(l.id)}};
}

json entry_json(const storage::league_entry& e) {
  return {{"model", {{"id", e.model_id}, {"name", e.model_name}}},
          {"owner", {{"id", e.owner_id}, {"name", e.owner_name}}},
          {"entered", e.entered},
          {"retired", e.retired}};
}

bool finished(const std::optional<storage::bout_status>& s) {
  return s == storage::bout_status::done || s == storage::bout_status::failed;
}

json fixture_json(const storage::league_fixture& f) {
  json result = nullptr;
  if (f.score) result = {{"score", *f.score}, {"winner", word(*f.winner)}};
  return {{"id", f.id},
          {"left", {{"id", f.left_id}, {"name", f.left_name}}},
          {"right", {{"id", f.right_id}, {"name", f.right_name}}},
          {"bout", or_null(f.bout_id)},
          {"status", f.bout_status ? word(*f.bout_status) : "scheduled"},
          {"result", result}};
}

json schedule_json(const storage::league_detail& d) {
  json rounds = json::array();
  for (const auto& r : d.rounds) {
    json fixtures = json::array();
    bool all_finished = true;
    for (const auto& f : d.fixtures) {
      if (f.round != r.round) continue;
      fixtures.push_back(fixture_json(f));
      all_finished = all_finished && finished(f.bout_status);
    }
    const char* state = r.round > d.league.current_round ? "scheduled" : all_finished ? "done" : "playing";
    rounds.push_back({{"round", r.round}, {"due", r.due}, {"status", state}, {"fixtures", std::move(fixtures)}});
  }
  return rounds;
}

json standings_json(const storage::league_detail& d) {
  // Once the season has started its entrants are those with fixtures (an
  // entry retired before the start got none); before, every entry.
  std::map<storage::row_id, std::string> names;
  for (const auto& f : d.fixtures) {
    names[f.left_id] = f.left_name;
    names[f.right_id] = f.right_name;
  }
  if (d.fixtures.empty()) {
    for (const auto& e : d.entries) names[e.model_id] = e.model_name;
  }
  std::vector<std::int64_t> entrants;
  for (const auto& [id, name] : names) entrants.push_back(id);
  std::vector<leagues::bout_result> results;
  for (const auto& f : d.fixtures) {
    if (f.score) results.push_back({f.left_id, f.right_id, *f.score, *f.winner});
  }
  json out = json::array();
  int rank = 0;
  for (const auto& s : leagues::compute_standings(entrants, results)) {
    out.push_back({{"rank", ++rank},
                   {"model", {{"id", s.model}, {"name", names[s.model]}}},
                   {"played", s.played},
                   {"wins", s.wins},
                   {"draws", s.draws},
                   {"losses", s.losses},
                   {"points", s.points},
                   {"head_to_head", s.head_to_head},
                   {"sonneborn_berger", s.sonneborn_berger},
                   {"score_difference", s.score_difference}});
  }
  return out;
}

// An optional whole-number field within [lo, hi]; the default when absent.
std::optional<int> int_or(const json& body, const char* key, int fallback, int lo, int hi) {
  const auto v = int_field(body, key, lo, hi);
  if (!v) return std::nullopt;
  return *v ? static_cast<int>(**v) : fallback;
}

}  // namespace

void api::create_league(const request& req, const route_match&, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  if (!who->account) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "the admin token owns no leagues; create one with an account's token"));
  }
  const auto parsed =
      parse_json_object(req.body(), "{\"name\":\"friday\",\"start_at\":\"2030-01-01T18:00:00Z\"}");
  if (!parsed) {
    return respond(error_reply(req, status::bad_request, "bad_request", parsed.error().message,
                               {{"where", parsed.error().where}}));
  }
  const auto& body = *parsed;
  storage::new_league l;
  l.owner_id = who->account->id;
  const auto name = body.find("name");
  if (name == body.end() || !name->is_string() || !valid_model_name(name->get<std::string>())) {
    return respond(bad_parameter_reply(req, "name", "a league name is 1 to 64 printable characters"));
  }
  l.name = name->get<std::string>();
  l.ruleset = s_.settings.ladder_settings.ruleset;
  if (auto it = body.find("ruleset"); it != body.end()) {
    const auto rules = it->is_string() ? parse_ruleset(it->get<std::string>()) : std::nullopt;
    if (!rules) return respond(bad_parameter_reply(req, "ruleset", "ruleset must be \"classic\" or \"arena\""));
    l.ruleset = *rules;
  }
  const auto seconds = int_or(body, "seconds", default_league_seconds, 1, max_league_seconds);
  if (!seconds) {
    return respond(bad_parameter_reply(req, "seconds", "seconds must be a whole number from 1 to " +
                                                 std::to_string(max_league_seconds)));
  }
  l.seconds = *seconds;
  const auto start = body.find("start_at");
  const auto start_at = start != body.end() && start->is_string()
                            ? parse_utc(start->get<std::string>())
                            : std::nullopt;
  if (!start_at) {
    return respond(bad_parameter_reply(req, "start_at",
                             "start_at must be an ISO 8601 UTC time such as 2030-01-01T18:00:00Z"));
  }
  // Compared in start_at's milliseconds: a start as far as year 9999 fits them,
  // while the clock's nanoseconds overflow past 2262 (found by fuzz_http_handler).
  const auto now = std::chrono::time_point_cast<utc_ms::duration>(std::chrono::system_clock::now());
  if (*start_at < now - start_grace) {
    return respond(bad_parameter_reply(req, "start_at", "start_at is in the past"));
  }
  if (*start_at > now + max_start_ahead) {
    return respond(bad_parameter_reply(req, "start_at", "start_at is more than a year ahead"));
  }
  l.start_at = format_utc(*start_at);
  const int min_interval = s_.settings.min_round_interval;
  const auto interval = int_or(body, "round_interval",
                                  std::max(default_round_interval, min_interval), min_interval,
                                  max_round_interval);
  if (!interval) {
    return respond(bad_parameter_reply(req, "round_interval",
                             "round_interval must be a whole number of seconds from " +
                                 std::to_string(min_interval) + " to " +
                                 std::to_string(max_round_interval)));
  }
  l.round_interval = *interval;
  if (auto it = body.find("recurrence"); it != body.end()) {
    const auto r = it->is_string() ? storage::parse_recurrence(it->get<std::string>()) : std::nullopt;
    if (!r) {
      return respond(bad_parameter_reply(req, "recurrence", "recurrence must be \"none\", \"daily\" or \"weekly\""));
    }
    l.recurrence = *r;
  }
  const auto entries = int_or(body, "max_entries", default_max_entries, min_entries, max_entries);
  if (!entries) {
    return respond(bad_parameter_reply(req, "max_entries", "max_entries must be a whole number from " +
                                                     std::to_string(min_entries) + " to " +
                                                     std::to_string(max_entries)));
  }
  l.max_entries = *entries;
  const auto created = s_.db.write(storage::leagues::create, l, s_.settings.max_leagues_per_account);
  if (!created) {
    return respond(error_reply(req, status::conflict, "too_many_leagues",
                               "this account already has " +
                                   std::to_string(s_.settings.max_leagues_per_account) +
                                   " open or running leagues"));
  }
  s_.events.publish(events::league_changed{created->id, events::league_change::created});
  auto res = json_response(req, status::created, to_json_text(league_json(*created)));
  res.set(beast_http::field::location, "/api/leagues/" + std::to_string(created->id));
  respond(make_reply(req, std::move(res)));
}

void api::list_leagues(const request& req, const route_match& m, responder respond) const {
  const auto query = parse_query(m.query);
  if (!query) return respond(bad_parameter_reply(req, query.error()));
  const auto page = parse_paging(*query);
  if (!page) return respond(bad_parameter_reply(req, page.error()));
  std::optional<storage::league_status> wanted;
  if (auto it = query->find("status"); it != query->end()) {
    wanted = storage::parse_league_status(it->second);
    if (!wanted) return respond(bad_parameter_reply(req, "status", "status must be open, running, done or cancelled"));
  }
  json list = json::array();
  for (const auto& l : s_.db.read(storage::leagues::list, page->offset, page->limit, wanted)) list.push_back(league_json(l));
  respond(json_reply(req, status::ok,
                     json{{"leagues", std::move(list)},
                          {"total", s_.db.read(storage::leagues::count, wanted)},
                          {"offset", page->offset},
                          {"limit", page->limit}}));
}

void api::get_league(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  const auto detail = id ? s_.db.read(storage::leagues::detail, *id) : std::nullopt;
  if (!detail) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no league " + m.params.at(0)));
  }
  auto out = league_json(detail->league);
  json entries = json::array();
  for (const auto& e : detail->entries) entries.push_back(entry_json(e));
  out["entries"] = std::move(entries);
  out["schedule"] = schedule_json(*detail);
  out["standings"] = standings_json(*detail);
  respond(json_reply(req, status::ok, out));
}

void api::enter_league(const request& req, const route_match& m, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  if (!who->account) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "the admin token owns no models; enter with the owner's token"));
  }
  const auto league_id = parse_id(m.params.at(0));
  if (!league_id || !s_.db.read(storage::leagues::find, *league_id)) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no league " + m.params.at(0)));
  }
  const auto parsed = parse_json_object(req.body(), "{\"model_id\":3}");
  if (!parsed) {
    return respond(error_reply(req, status::bad_request, "bad_request", parsed.error().message,
                               {{"where", parsed.error().where}}));
  }
  const auto field = model_id_field(*parsed, "model_id");
  if (!field) return respond(bad_parameter_reply(req, field.error()));
  const auto model_id = *field;
  const auto model = s_.db.read(storage::models::find, model_id);
  if (!model) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + std::to_string(model_id), {{"where", "model_id"}}));
  }
  if (model->owner_id != who->account->id) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "only the owner of model " + std::to_string(model_id) +
                                   " may enter it in a league",
                               {{"where", "model_id"}}));
  }
  if (model->retired) {
    return respond(error_reply(req, status::conflict, "model_retired",
                               "model " + std::to_string(model_id) + " is retired",
                               {{"where", "model_id"}}));
  }
  const auto entered = s_.db.write(storage::leagues::enter, *league_id, model_id, utc_now_text());
  if (const auto* refusal = std::get_if<storage::league_entry_refusal>(&entered)) {
    using r = storage::league_entry_refusal;
    switch (*refusal) {
      case r::no_league:
        return respond(error_reply(req, status::not_found, "not_found",
                                   "there is no league " + m.params.at(0)));
      case r::started:
        return respond(error_reply(req, status::conflict, "league_started",
                                   "league " + m.params.at(0) +
                                       " has started (or ended); entries close at its start"));
      case r::full:
        return respond(error_reply(req, status::conflict, "league_full",
                                   "league " + m.params.at(0) + " is full"));
      case r::already_entered:
        return respond(error_reply(req, status::conflict, "already_entered",
                                   "model " + std::to_string(model_id) + " is already in league " +
                                       m.params.at(0),
                                   {{"where", "model_id"}}));
    }
  }
  s_.events.publish(events::league_changed{*league_id, events::league_change::entered});
  auto out = entry_json(std::get<storage::league_entry>(entered));
  out["league"] = *league_id;
  respond(json_reply(req, status::created, out));
}

}  // namespace soda::server::http
