// `sodasumo league create|enter|show`: community leagues on the server
// (docs/leagues.md). Like the other client commands, each prints the
// server's JSON untouched with --json, else a plain summary or table, and
// ends a failure with one cli_error sentence (exit 4 for the server or the
// network, 1 for a refusal, 2 for a bad command line).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <ostream>

#include "cli.hpp"
#include "client_commands.hpp"

namespace soda::cli {
namespace {

using nlohmann::json;

json expect_json(const http::response& r, const http::server_url& server) {
  if (r.status < 200 || r.status > 299) throw api_error(r, server);
  auto j = json::parse(r.body, nullptr, false);
  if (j.is_discarded())
    throw cli_error(server_error, "the server at " + server.base + " sent an answer that is not JSON.");
  return j;
}

http::header_list bearer(const std::string& token) { return {{"Authorization", "Bearer " + token}}; }

// "+90" is 90 seconds from now, in the server's form; anything else goes to
// the server as it is, which checks it.
std::string start_time(const std::string& text) {
  if (text.empty() || text[0] != '+') return text;
  const auto seconds = parse_id(text.substr(1));
  if (!seconds) throw cli_error(usage, "'" + text + "' is not a start time; use +SECONDS or an ISO 8601 UTC time.");
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now()) +
                 static_cast<std::time_t>(*seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

std::string league_line(const json& l) {
  std::string out = "league " + text_of(l, "id") + " (" + text_of(l, "name") + "), season " +
                    text_of(l, "season") + ": " + text_of(l, "status");
  if (const auto reason = text_of(l, "reason"); !reason.empty()) out += " (" + reason + ")";
  return out + "\n";
}

// ---- create -------------------------------------------------------------------

struct create_options {
  remote_options remote;
  std::string name, start, ruleset, recurrence;
  int seconds = 0, interval = -1, max_entries = 0;
};

int run_create(const create_options& o, context& ctx) {
  const auto server = resolve_server(o.remote);
  const auto token = resolve_token(o.remote, server);
  json body = {{"name", o.name}, {"start_at", start_time(o.start)}};
  if (!o.ruleset.empty()) body["ruleset"] = o.ruleset;
  if (!o.recurrence.empty()) body["recurrence"] = o.recurrence;
  if (o.seconds > 0) body["seconds"] = o.seconds;
  if (o.interval >= 0) body["round_interval"] = o.interval;
  if (o.max_entries > 0) body["max_entries"] = o.max_entries;
  http::client client(server);
  const json l = expect_json(client.post("/api/leagues", body.dump(), "application/json", bearer(token)), server);
  if (o.remote.json) {
    print_json(ctx, l);
    return ok;
  }
  *ctx.out << league_line(l) << "  starts " << text_of(l, "start_at") << ", a round every "
           << text_of(l, "round_interval") << " s, " << text_of(l, "seconds") << " s " << text_of(l, "ruleset")
           << " bouts, up to " << text_of(l, "max_entries") << " entries, recurrence "
           << text_of(l, "recurrence") << "\n  enter with: sodasumo league enter " << text_of(l, "id")
           << " MODEL\n";
  return ok;
}

// ---- enter --------------------------------------------------------------------

struct enter_options {
  remote_options remote;
  std::string league, model;
};

int run_enter(const enter_options& o, context& ctx) {
  const auto league = parse_id(o.league);
  if (!league) throw cli_error(usage, "'" + o.league + "' is not a league id; ids are positive whole numbers.");
  const auto model = parse_id(o.model);
  if (!model) throw cli_error(usage, "'" + o.model + "' is not a model id; ids are positive whole numbers.");
  const auto server = resolve_server(o.remote);
  const auto token = resolve_token(o.remote, server);
  http::client client(server);
  const json e = expect_json(client.post("/api/leagues/" + std::to_string(*league) + "/entries",
                                         json{{"model_id", *model}}.dump(), "application/json", bearer(token)),
                             server);
  if (o.remote.json) print_json(ctx, e);
  else
    *ctx.out << "model " << text_of(e.at("model"), "id") << " (" << text_of(e.at("model"), "name")
             << ") entered in league " << *league << "\n";
  return ok;
}

// ---- show ---------------------------------------------------------------------

struct show_options {
  remote_options remote;
  std::string league;
};

std::string result_cell(const json& f) {
  const auto it = f.find("result");
  if (it == f.end() || !it->is_object()) return "";
  const std::string w = text_of(*it, "winner");
  if (w == "draw") return "draw";
  const int score = it->value("score", 0);
  return text_of(f.at(w == "left" ? "left" : "right"), "name") + " by " + std::to_string(score < 0 ? -score : score);
}

std::string half_points(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v == static_cast<double>(static_cast<long long>(v)) ? "%.0f" : "%.1f", v);
  return buf;
}

std::string format_league(const json& l) {
  std::string out = league_line(l);
  out += "  by " + text_of(l.at("owner"), "name") + "; " + text_of(l, "seconds") + " s " + text_of(l, "ruleset") +
         " bouts; starts " + text_of(l, "start_at") + ", a round every " + text_of(l, "round_interval") +
         " s; recurrence " + text_of(l, "recurrence") + "\n";
  out += "  " + std::to_string(l.at("entries").size()) + " of " + text_of(l, "max_entries") + " entries; round " +
         text_of(l, "current_round") + " of " + text_of(l, "rounds");
  if (const auto due = text_of(l, "next_round_due"); !due.empty()) out += "; next round due " + due;
  if (const auto next = text_of(l, "next"); !next.empty()) out += "; next season: league " + next;
  out += "\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : l.at("standings")) {
    rows.push_back({text_of(s, "rank"), text_of(s.at("model"), "name"), text_of(s.at("model"), "id"),
                    text_of(s, "played"), text_of(s, "wins"), text_of(s, "draws"), text_of(s, "losses"),
                    text_of(s, "points"), text_of(s, "head_to_head"),
                    half_points(s.value("sonneborn_berger", 0.0)), text_of(s, "score_difference")});
  }
  if (!rows.empty()) {
    out += "standings:\n" + format_table({{"RANK", true},
                                          {"MODEL", false},
                                          {"ID", true},
                                          {"P", true},
                                          {"W", true},
                                          {"D", true},
                                          {"L", true},
                                          {"PTS", true},
                                          {"H2H", true},
                                          {"SB", true},
                                          {"DIFF", true}},
                                         rows);
  }
  rows.clear();
  for (const auto& r : l.at("schedule")) {
    for (const auto& f : r.at("fixtures")) {
      rows.push_back({text_of(r, "round"), text_of(r, "due"), text_of(f.at("left"), "name"),
                      text_of(f.at("right"), "name"), text_of(f, "bout"), text_of(f, "status"), result_cell(f)});
    }
  }
  if (!rows.empty()) {
    out += "fixtures:\n" + format_table({{"ROUND", true},
                                         {"DUE", false},
                                         {"LEFT", false},
                                         {"RIGHT", false},
                                         {"BOUT", true},
                                         {"STATUS", false},
                                         {"RESULT", false}},
                                        rows);
  }
  return out;
}

int run_show(const show_options& o, context& ctx) {
  const auto league = parse_id(o.league);
  if (!league) throw cli_error(usage, "'" + o.league + "' is not a league id; ids are positive whole numbers.");
  const auto server = resolve_server(o.remote);
  http::client client(server);
  const json l = expect_json(client.get("/api/leagues/" + std::to_string(*league)), server);
  if (o.remote.json) print_json(ctx, l);
  else *ctx.out << format_league(l);
  return ok;
}

}  // namespace

void add_league_commands(CLI::App& app, context& ctx) {
  CLI::App* league = app.add_subcommand("league", "Create, enter and show community leagues on the server");
  league->require_subcommand(1);

  auto cr = std::make_shared<create_options>();
  CLI::App* c = league->add_subcommand("create", "Create a league (a double round robin) that starts at --start");
  c->add_option("name", cr->name, "League name")->required();
  c->add_option("--start", cr->start, "Start time: ISO 8601 UTC (2030-01-01T18:00:00Z) or +SECONDS from now")
      ->required();
  c->add_option("--interval", cr->interval, "Seconds from one round's start to the next (else the server's default)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--seconds", cr->seconds, "Bout length, 1 to 300 (else 60)")->check(CLI::Range(1, 300));
  c->add_option("--ruleset", cr->ruleset, "classic or arena (else the server's default)");
  c->add_option("--recurrence", cr->recurrence, "none, daily or weekly (else none)");
  c->add_option("--max-entries", cr->max_entries, "2 to 64 (else 16)")->check(CLI::Range(2, 64));
  add_server_option(c, cr->remote, ctx);
  add_token_option(c, cr->remote);
  c->callback([cr, &ctx] { ctx.action = [cr, &ctx] { return guarded(cr->remote, [&] { return run_create(*cr, ctx); }); }; });

  auto en = std::make_shared<enter_options>();
  CLI::App* e = league->add_subcommand("enter", "Enter one of your models in a league before it starts");
  e->add_option("league", en->league, "League id")->required();
  e->add_option("model", en->model, "Model id")->required();
  add_server_option(e, en->remote, ctx);
  add_token_option(e, en->remote);
  e->callback([en, &ctx] { ctx.action = [en, &ctx] { return guarded(en->remote, [&] { return run_enter(*en, ctx); }); }; });

  auto sh = std::make_shared<show_options>();
  CLI::App* s = league->add_subcommand("show", "Show a league: standings and fixtures");
  s->add_option("league", sh->league, "League id")->required();
  add_server_option(s, sh->remote, ctx);
  s->callback([sh, &ctx] { ctx.action = [sh, &ctx] { return guarded(sh->remote, [&] { return run_show(*sh, ctx); }); }; });
}

}  // namespace soda::cli
