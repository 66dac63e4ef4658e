// The client commands: register, upload, models, ladder, challenge, retire,
// and the remote halves of bout and replay. Each command makes its requests,
// then prints either the server's JSON untouched (--json) or a human summary.
// Failures end the command with one cli_error sentence; only `upload` goes on
// past a failure, because one bad file says nothing about the next. Answers
// the server shapes differently than expected surface as server_error, never
// as an uncaught nlohmann exception.
#include "client_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <ostream>
#include <thread>

#include "cli.hpp"
#include "credentials.hpp"
#include "soda/bout.hpp"
#include "soda/replay.hpp"
#include "soda/ruleset.hpp"

namespace soda::cli {

namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// Long enough for a 600-second bout behind a short queue; past it the user
// is better served by `sodasumo bout ID` later than by a silent terminal.
constexpr auto max_wait = 30min;
// Retry-After values above this are reported instead of waited out.
constexpr int max_retry_after_seconds = 60;
constexpr int max_rate_limit_retries = 3;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string record(const json& j) {
  return text_of(j, "wins") + "-" + text_of(j, "draws") + "-" + text_of(j, "losses");
}

// Fixed widths so the ± lines up down a column for every realistic rating.
std::string rating_cell(const json& j) {
  char buf[96];
  const double spread = j.contains("uncertainty") && j["uncertainty"].is_number() ? j["uncertainty"].get<double>()
                                                                                  : j.at("deviation").get<double>();
  std::snprintf(buf, sizeof buf, "%6.1f ± %5.1f", j.at("rating").get<double>(), spread);
  return buf;
}

class session {
 public:
  explicit session(const remote_options& o) : server_(resolve_server(o)), http_(server_) {}

  const http::server_url& server() const { return server_; }
  http::client& http() { return http_; }

  static http::header_list bearer(const std::string& token) { return {{"Authorization", "Bearer " + token}}; }

  // The JSON of a 2xx answer; anything else becomes the error to exit with.
  json expect(const http::response& r, const std::string& subject = {}) const {
    if (r.status < 200 || r.status > 299) throw api_error(r, server_, subject);
    return parse(r);
  }

  json parse(const http::response& r) const {
    auto j = json::parse(r.body, nullptr, false);
    if (j.is_discarded())
      throw cli_error(server_error, "the server at " + server_.base + " sent an answer that is not JSON.");
    return j;
  }

  json get_json(const std::string& target) { return expect(http_.get(target)); }

 private:
  http::server_url server_;
  http::client http_;
};

std::int64_t id_argument(const std::string& text, const char* what) {
  const auto id = parse_id(text);
  if (!id) throw cli_error(usage, "'" + text + "' is not a " + what + " id; ids are positive whole numbers.");
  return *id;
}

// ---- register ---------------------------------------------------------------

struct register_options {
  remote_options remote;
  std::string name;
  bool force = false;
};

int run_register(const register_options& o, context& ctx) {
  session s(o.remote);
  const auto file = credentials_path();
  if (!o.force) {
    if (const auto existing = load_account(file, s.server().base))
      throw cli_error(usage, "a token for account '" + existing->name + "' on " + s.server().base +
                                 " is already stored in " + file.string() + "; pass --force to replace it.");
  }
  const json body = {{"name", o.name}};
  const json account = s.expect(s.http().post("/api/accounts", body.dump(), "application/json"));
  stored_account a;
  a.token = account.at("token").get<std::string>();
  a.name = account.at("name").get<std::string>();
  a.id = account.at("id").get<std::int64_t>();
  // The token is shown before it is stored: if storing fails, the user
  // still has the only copy there will ever be.
  if (o.remote.json) {
    print_json(ctx, account);
  } else {
    *ctx.out << "registered " << a.name << " (account " << a.id << ") on " << s.server().base << "\n"
             << "token (shown only once): " << a.token << "\n";
  }
  ctx.out->flush();
  store_account(file, s.server().base, a);
  if (!o.remote.json) *ctx.out << "saved to " << file.string() << "\n";
  return ok;
}

// ---- upload -----------------------------------------------------------------

struct upload_options {
  remote_options remote;
  std::vector<std::string> files;
};

struct upload_outcome {
  json model;           // set on success
  json error;           // the server's error object, or one made up for a local failure
  std::string message;  // one sentence that does not repeat the file's name
  bool names_file = false;  // the message already names the file (a local read error)
  int code = ok;
};

std::optional<int> retry_after(const http::response& r) {
  const auto v = r.header("Retry-After");
  if (!v) return std::nullopt;
  const auto id = parse_id(*v);
  if (!id && *v == "0") return 0;
  if (!id || *id > max_retry_after_seconds) return std::nullopt;
  return static_cast<int>(*id);
}

upload_outcome upload_one(session& s, const std::string& token, const std::string& file, const std::string& prefix,
                          bool quiet, context& ctx) {
  upload_outcome out;
  std::string xml;
  try {
    xml = read_text(file);
  } catch (const cli_error& e) {
    out.code = e.code;
    out.message = e.what();
    out.names_file = true;
    out.error = {{"code", "io_error"}, {"message", out.message}};
    return out;
  }
  const std::string target =
      "/api/models?name=" + http::query_value(std::filesystem::path(file).stem().string());
  for (int attempt = 0;; ++attempt) {
    const auto r = s.http().post(target, xml, "application/xml", session::bearer(token));
    if (r.status == 429 && attempt < max_rate_limit_retries) {
      if (const auto wait = retry_after(r)) {
        if (!quiet) *ctx.out << prefix << file << ": rate limited; retrying in " << *wait << " s" << std::endl;
        std::this_thread::sleep_for(std::chrono::seconds(*wait));
        continue;
      }
    }
    if (r.status >= 200 && r.status <= 299) {
      out.model = s.parse(r);
      return out;
    }
    // Without a valid token no file can go up; saying so once beats N times.
    if (r.status == 401) throw api_error(r, s.server());
    const cli_error e = api_error(r, s.server());
    out.code = e.code;
    out.message = e.what();
    const auto j = json::parse(r.body, nullptr, false);
    if (!j.is_discarded() && j.is_object() && j.contains("error"))
      out.error = j["error"];
    else
      out.error = {{"code", "http_" + std::to_string(r.status)}, {"message", out.message}};
    return out;
  }
}

std::string model_summary(const json& m) {
  return "model " + text_of(m, "id") + " (" + text_of(m, "name") + ", " + text_of(m, "masses") + " masses, " +
         text_of(m, "springs") + " springs, " + text_of(m, "muscles") + " muscles)";
}

int run_upload(const upload_options& o, context& ctx) {
  session s(o.remote);
  const std::string token = resolve_token(o.remote, s.server());
  const std::size_t n = o.files.size();
  json all = json::array();
  std::size_t failed = 0;
  int code = ok;
  std::string last_sentence;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& f = o.files[i];
    const std::string prefix = n > 1 ? "[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " : "";
    const auto r = upload_one(s, token, f, prefix, o.remote.json, ctx);
    if (r.code == ok) {
      if (o.remote.json) all.push_back({{"file", f}, {"model", r.model}});
      else *ctx.out << prefix << f << ": " << model_summary(r.model) << std::endl;
      continue;
    }
    ++failed;
    code = std::max(code, static_cast<int>(r.code == server_error ? server_error : bad_input));
    last_sentence = r.names_file ? r.message : f + ": " + r.message;
    if (o.remote.json) all.push_back({{"file", f}, {"error", r.error}});
    // One file: its error is the command's one sentence, on stderr only.
    else if (n > 1) *ctx.out << prefix << f << ": error: " << r.message << std::endl;
  }
  if (o.remote.json) print_json(ctx, all);
  if (failed == 0) return ok;
  if (n == 1) throw cli_error(code, last_sentence);
  throw cli_error(code, std::to_string(failed) + " of " + std::to_string(n) + " files were not uploaded.");
}

// ---- models, ladder -----------------------------------------------------------

struct list_options {
  remote_options remote;
  std::string id;  // models only: one model in detail
  int offset = 0;
  int limit = 50;
  bool matrix = false;  // ladder only: the head-to-head of the top `top`
  int top = 16;
};

std::string page_query(const list_options& o) {
  return "?offset=" + std::to_string(o.offset) + "&limit=" + std::to_string(o.limit);
}

int run_models(const list_options& o, context& ctx) {
  session s(o.remote);
  if (o.id.empty()) {
    const json j = s.get_json("/api/models" + page_query(o));
    if (o.remote.json) print_json(ctx, j);
    else *ctx.out << format_models(j);
    return ok;
  }
  const std::string path = "/api/models/" + std::to_string(id_argument(o.id, "model"));
  json model = s.get_json(path);
  // A server from before the ladder's facts answers 404 here for a model it
  // has just shown: that model is then shown without them.
  json facts = nullptr;
  if (const auto r = s.http().get(path + "/facts"); r.status != 404) facts = s.expect(r);
  if (o.remote.json) {
    if (!facts.is_null()) model["ladder_facts"] = facts;
    print_json(ctx, model);
  } else {
    *ctx.out << format_model(model, facts);
  }
  return ok;
}

int run_ladder(const list_options& o, context& ctx) {
  session s(o.remote);
  const json j = o.matrix ? s.get_json("/api/ladder/matrix?top=" + std::to_string(o.top))
                          : s.get_json("/api/ladder" + page_query(o));
  if (o.remote.json) print_json(ctx, j);
  else *ctx.out << (o.matrix ? format_ladder_matrix(j) : format_ladder(j));
  return ok;
}

// ---- challenge ----------------------------------------------------------------

struct challenge_options {
  remote_options remote;
  std::string left, right;
  bool wait = false;
  bool live = false;
  std::string ruleset;
  int seconds = 0;
  std::string left_dir, right_dir;
};

std::string checked_direction(const std::string& name) {
  if (!parse_direction(name))
    throw cli_error(usage, "unknown direction '" + name + "'; use as-saved, inverted, mirrored or auto.");
  return name;
}

int wait_for_bout(session& s, std::int64_t id, bool json_out, context& ctx) {
  const auto start = std::chrono::steady_clock::now();
  auto pause = 250ms;
  std::string last;
  for (;;) {
    const json b = s.get_json("/api/bouts/" + std::to_string(id));
    const std::string status = text_of(b, "status");
    if (!json_out && status != last && status != "done" && status != "failed")
      *ctx.out << "bout " << id << ": " << status << std::endl;
    last = status;
    if (status == "done" || status == "failed") {
      if (json_out) print_json(ctx, b);
      else if (status == "done") *ctx.out << format_bout(b);
      if (status == "failed")
        throw cli_error(server_error, sentence("bout " + std::to_string(id) + " failed: " +
                                               (b.contains("error") && b["error"].is_string()
                                                    ? b["error"].get<std::string>()
                                                    : std::string("the server gave no reason"))));
      return ok;
    }
    if (std::chrono::steady_clock::now() - start > max_wait)
      throw cli_error(server_error, "bout " + std::to_string(id) +
                                        " did not finish within 30 minutes; 'sodasumo bout " + std::to_string(id) +
                                        "' shows it later.");
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(2s));
  }
}

int run_challenge(const challenge_options& o, context& ctx) {
  json body = {{"left", id_argument(o.left, "model")}, {"right", id_argument(o.right, "model")}};
  if (!o.ruleset.empty()) {
    if (!parse_ruleset(o.ruleset))
      throw cli_error(usage, "unknown ruleset '" + o.ruleset + "'; use classic or arena.");
    body["ruleset"] = o.ruleset;
  }
  if (o.seconds) body["seconds"] = o.seconds;
  if (o.live) body["live"] = true;
  if (!o.left_dir.empty() || !o.right_dir.empty())
    body["directions"] = {{"left", checked_direction(o.left_dir.empty() ? "auto" : o.left_dir)},
                          {"right", checked_direction(o.right_dir.empty() ? "auto" : o.right_dir)}};
  session s(o.remote);
  const std::string token = resolve_token(o.remote, s.server());
  const json queued = s.expect(s.http().post("/api/bouts", body.dump(), "application/json", session::bearer(token)));
  const auto id = queued.at("id").get<std::int64_t>();
  if (o.wait) return wait_for_bout(s, id, o.remote.json, ctx);
  if (o.remote.json) print_json(ctx, queued);
  else *ctx.out << "bout " << id << " " << text_of(queued, "status") << "; 'sodasumo bout " << id << "' shows it\n";
  return ok;
}

// ---- retire -------------------------------------------------------------------

struct retire_options {
  remote_options remote;
  std::string id;
};

int run_retire(const retire_options& o, context& ctx) {
  const auto id = id_argument(o.id, "model");
  session s(o.remote);
  const std::string token = resolve_token(o.remote, s.server());
  const json m = s.expect(
      s.http().post("/api/models/" + std::to_string(id) + "/retire", "", "", session::bearer(token)));
  if (o.remote.json) print_json(ctx, m);
  else *ctx.out << "retired model " << id << " (" << text_of(m, "name") << ")\n";
  return ok;
}

// ---- formatting helpers -------------------------------------------------------

std::string owner_name(const json& m) {
  const auto it = m.find("owner");
  return it != m.end() && it->is_object() ? text_of(*it, "name") : "";
}

std::string side_name(const json& bout, const char* side) {
  const auto it = bout.find(side);
  if (it == bout.end() || !it->is_object()) return side;
  const std::string name = text_of(*it, "name");
  return name.empty() ? "model " + text_of(*it, "id") : name;
}

std::string side_decorated(const json& bout, const char* side) {
  std::string n = side_name(bout, side);
  const auto& result = bout.at("result");
  if (const auto it = result.find(side); it != result.end() && it->is_object()) {
    if (it->value("inverted", false)) n += " (inverted)";
    if (it->value("mirrored", false)) n += " (mirrored)";
  }
  return n;
}

// "climber by 37", "draw", or "" when there is no result yet.
std::string outcome_cell(const json& b) {
  const auto it = b.find("result");
  if (it == b.end() || !it->is_object()) return "";
  const std::string w = text_of(*it, "winner");
  if (w == "draw") return "draw";
  const auto score = it->value("score", 0);
  return side_name(b, w == "left" ? "left" : "right") + " by " + std::to_string(std::abs(score));
}

}  // namespace

void throw_unexpected_answer(const remote_options& o) {
  std::string base;
  try {
    base = resolve_server(o).base;
  } catch (const cli_error&) {
    base = o.server;
  }
  throw cli_error(server_error, "the server at " + base + " sent an answer this sodasumo does not understand.");
}

void print_json(context& ctx, const nlohmann::json& j) { *ctx.out << j.dump(2) << "\n"; }

// ---- shared with the other commands and the tests -------------------------------

std::size_t display_width(const std::string& s) {
  // Count UTF-8 lead bytes: continuation bytes are 10xxxxxx.
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// "showing 51-100 of 230; --offset 100 for more", or "" when all are shown.
std::string page_footer(const nlohmann::json& page, std::size_t shown) {
  const auto total = page.value("total", std::int64_t{0});
  const auto offset = page.value("offset", std::int64_t{0});
  const auto end = offset + static_cast<std::int64_t>(shown);
  if (offset == 0 && end >= total) return "";
  std::string s = "showing " + std::to_string(shown ? offset + 1 : offset) + "-" + std::to_string(end) + " of " +
                  std::to_string(total);
  if (end < total) s += "; --offset " + std::to_string(end) + " for more";
  return s + "\n";
}

void add_server_option(CLI::App* cmd, remote_options& o, context& ctx) {
  o.top_server = &ctx.server;
  cmd->add_option("--server", o.server, "Server URL (else $SODASUMO_SERVER, else " + std::string(default_server) + ")");
  cmd->add_flag("--json", o.json, "Print the server's JSON");
}

void add_token_option(CLI::App* cmd, remote_options& o) {
  cmd->add_option("--token", o.token, "Account token (else $SODASUMO_TOKEN, else the one 'register' stored)");
}

http::server_url resolve_server(const remote_options& o) {
  if (!o.server.empty()) return http::parse_server_url(o.server);
  if (o.top_server && !o.top_server->empty()) return http::parse_server_url(*o.top_server);
  const std::string from_env = env("SODASUMO_SERVER");
  return http::parse_server_url(from_env.empty() ? default_server : from_env);
}

std::string resolve_token(const remote_options& o, const http::server_url& server) {
  if (!o.token.empty()) return o.token;
  if (auto t = env("SODASUMO_TOKEN"); !t.empty()) return t;
  if (const auto a = load_account(credentials_path(), server.base)) return a->token;
  throw cli_error(usage, "no token for " + server.base +
                             ": run 'sodasumo register NAME' first, or pass --token or set SODASUMO_TOKEN.");
}

std::optional<std::int64_t> parse_id(const std::string& text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::int64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  if (v == 0) return std::nullopt;
  return v;
}

std::string text_of(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return "";
  if (it->is_string()) return it->get<std::string>();
  return it->dump();
}

std::string sentence(std::string text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\n')) text.pop_back();
  if (text.empty()) return text;
  const char last = text.back();
  if (last != '.' && last != '!' && last != '?') text += '.';
  return text;
}

cli_error api_error(const http::response& r, const http::server_url& server, const std::string& subject) {
  const int code = r.status >= 500 ? server_error : bad_input;
  std::string message;
  const auto j = json::parse(r.body, nullptr, false);
  if (!j.is_discarded() && j.is_object()) {
    const auto e = j.find("error");
    if (e != j.end() && e->is_object()) message = text_of(*e, "message");
  }
  if (message.empty()) {
    message = "the server at " + server.base + " answered " + std::to_string(r.status);
    if (!r.reason.empty()) message += " " + r.reason;
  }
  // Say how long to wait, unless the server's message already does.
  if (const auto v = r.header("Retry-After"); v && r.status == 429 && message.find(*v) == std::string::npos) {
    message = sentence(message);
    message.pop_back();
    message += " (retry after " + *v + " s)";
  }
  return cli_error(code, sentence(subject.empty() ? message : subject + ": " + message));
}

std::string format_table(const std::vector<column>& columns, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) width[c] = display_width(columns[c].title);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < columns.size() && c < row.size(); ++c)
      width[c] = std::max(width[c], display_width(row[c]));
  auto line = [&](auto cell) {
    std::string out;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string v = cell(c);
      const std::string pad(width[c] - display_width(v), ' ');
      if (c) out += "  ";
      out += columns[c].right_aligned ? pad + v : v + pad;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out + "\n";
  };
  std::string out = line([&](std::size_t c) { return columns[c].title; });
  for (const auto& row : rows) out += line([&](std::size_t c) { return c < row.size() ? row[c] : std::string(); });
  return out;
}

std::string format_models(const json& page) {
  const auto& models = page.at("models");
  if (models.empty()) return "no models\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : models) {
    std::string status;
    if (m.value("retired", false))
      status = "retired";
    else if (const auto left = m.value("placement_remaining", 0); left > 0)
      status = "placement, " + std::to_string(left) + " left";
    rows.push_back({text_of(m, "id"), text_of(m, "name"), owner_name(m), text_of(m, "rank"), rating_cell(m),
                    text_of(m, "matches"), record(m), status});
  }
  return format_table({{"ID", true},
                       {"NAME", false},
                       {"OWNER", false},
                       {"RANK", true},
                       {"RATING", true},
                       {"MATCHES", true},
                       {"W-D-L", true},
                       {"STATUS", false}},
                      rows) +
         page_footer(page, models.size());
}

std::string format_model(const json& m, const json& facts) {
  std::string out = "model " + text_of(m, "id") + ": " + text_of(m, "name") + " by " + owner_name(m) +
                    (m.value("retired", false) ? " (retired)" : "") + "\n";
  out += "  size      " + text_of(m, "masses") + " masses, " + text_of(m, "springs") + " springs, " +
         text_of(m, "muscles") + " muscles\n";
  out += "  rating    " + rating_cell(m);
  // Glicko-2's volatility means nothing to the ladder's fit, which sends an uncertainty instead.
  if (const auto v = m.find("volatility"); v != m.end() && v->is_number() && !m.contains("uncertainty"))
    out += ", volatility " + fixed(v->get<double>(), 3);
  const std::string rank = text_of(m, "rank");
  out += rank.empty() ? ", unranked\n" : ", rank " + rank + "\n";
  const bool by_facts = m.contains("facts") && m["facts"].is_number();
  out += "  record    " + text_of(m, by_facts ? "facts" : "matches") + (by_facts ? " facts, " : " matches, ") + record(m) +
         " (W-D-L)";
  if (const auto left = m.value("placement_remaining", 0); left > 0)
    out += ", " + std::to_string(left) + " placement bouts to go";
  out += "\n  uploaded  " + text_of(m, "created") + "\n  hash      " + text_of(m, "hash") + "\n";
  if (facts.is_object()) out += format_model_facts(facts);
  const auto it = m.find("recent_bouts");
  if (it != m.end() && it->is_array() && !it->empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& b : *it)
      rows.push_back({text_of(b, "id"), text_of(b, "kind"), text_of(b, "status"), side_name(b, "left"),
                      side_name(b, "right"), outcome_cell(b)});
    out += "recent bouts:\n" + format_table({{"BOUT", true},
                                             {"KIND", false},
                                             {"STATUS", false},
                                             {"LEFT", false},
                                             {"RIGHT", false},
                                             {"RESULT", false}},
                                            rows);
  }
  return out;
}

std::string format_bout(const json& b) {
  std::string out = "bout " + text_of(b, "id") + " (" + text_of(b, "kind") + "): " + side_name(b, "left") +
                    " vs " + side_name(b, "right") + " (" + text_of(b, "ruleset") + ", " + text_of(b, "seconds") +
                    " s): " + text_of(b, "status") + "\n";
  const auto it = b.find("result");
  if (it != b.end() && it->is_object()) {
    const json& r = *it;
    std::string line = "  " + side_decorated(b, "left") + " vs " + side_decorated(b, "right") + ": ";
    const std::string w = text_of(r, "winner");
    if (w == "draw")
      line += "draw";
    else
      line += side_name(b, w == "left" ? "left" : "right") + " wins by " + std::to_string(std::abs(r.value("score", 0)));
    const auto c = r.find("contact");
    if (c != r.end() && c->is_object())
      line += "; first contact at frame " + text_of(*c, "frame") + ", x = " + fixed(c->value("x", 0.0), 2);
    else
      line += "; no contact";
    if (const auto t = r.value("tunnelled", 0); t > 0) line += "; " + std::to_string(t) + " tunnelled";
    line += "; " + text_of(r, "frames") + " frames\n";
    out += line;
  }
  if (const std::string e = text_of(b, "error"); !e.empty()) out += "  failed: " + e + "\n";
  return out;
}

int show_remote_bout(std::int64_t id, const remote_options& o, context& ctx) {
  return guarded(o, [&] {
    session s(o);
    const json b = s.get_json("/api/bouts/" + std::to_string(id));
    if (o.json) print_json(ctx, b);
    else *ctx.out << format_bout(b);
    return static_cast<int>(ok);
  });
}

int download_replay(std::int64_t id, const std::string& file, const remote_options& o, context& ctx) {
  return guarded(o, [&] {
    session s(o);
    const auto r = s.http().get("/api/bouts/" + std::to_string(id) + "/replay",
                                {{"Accept", "application/octet-stream, application/json"}});
    if (r.status != 200) throw api_error(r, s.server());
    write_bytes(file, r.body.data(), r.body.size());
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(r.body.data());
    const auto replay = decode_replay(std::span<const std::uint8_t>(bytes, r.body.size()));
    if (!replay)
      throw cli_error(server_error, file + " was saved, but it is not a replay this sodasumo can read: " +
                                        sentence(replay.error().to_string()));
    const auto& h = replay->header;
    if (o.json) {
      print_json(ctx, {{"bout", id},
                       {"file", file},
                       {"bytes", r.body.size()},
                       {"left", h.left.name},
                       {"right", h.right.name},
                       {"frames", h.frames},
                       {"score", replay->result.score}});
    } else {
      *ctx.out << file << ": bout " << id << ", " << h.left.name << " vs " << h.right.name << ", " << h.frames
               << " frames, score " << replay->result.score << " (" << r.body.size() << " bytes)\n";
    }
    return static_cast<int>(ok);
  });
}

void add_client_commands(CLI::App& app, context& ctx) {
  app.add_option("--server", ctx.server,
                 "Server URL for the client commands (else $SODASUMO_SERVER, else " + std::string(default_server) + ")");

  auto reg = std::make_shared<register_options>();
  CLI::App* r = app.add_subcommand("register", "Create an account on the server and store its token");
  r->add_option("name", reg->name, "Account name")->required();
  r->add_flag("--force", reg->force, "Replace a token already stored for this server");
  add_server_option(r, reg->remote, ctx);
  r->callback([reg, &ctx] { ctx.action = [reg, &ctx] { return guarded(reg->remote, [&] { return run_register(*reg, ctx); }); }; });

  auto up = std::make_shared<upload_options>();
  CLI::App* u = app.add_subcommand("upload", "Upload model files; exit non-zero if any was refused");
  u->add_option("files", up->files, "Model files (each is named after its file's stem)")->required();
  add_server_option(u, up->remote, ctx);
  add_token_option(u, up->remote);
  u->callback([up, &ctx] { ctx.action = [up, &ctx] { return guarded(up->remote, [&] { return run_upload(*up, ctx); }); }; });

  auto models = std::make_shared<list_options>();
  CLI::App* m = app.add_subcommand("models", "List the server's models, or show one with its recent bouts");
  m->add_option("id", models->id, "Show this model in detail");
  m->add_option("--offset", models->offset, "Skip this many")->check(CLI::NonNegativeNumber)->capture_default_str();
  m->add_option("--limit", models->limit, "Show at most this many")->check(CLI::Range(1, 200))->capture_default_str();
  add_server_option(m, models->remote, ctx);
  m->callback([models, &ctx] {
    ctx.action = [models, &ctx] { return guarded(models->remote, [&] { return run_models(*models, ctx); }); };
  });

  auto ladder = std::make_shared<list_options>();
  CLI::App* l = app.add_subcommand("ladder", "Show the ladder: rank, rating, record, name, owner, progress");
  auto* offset =
      l->add_option("--offset", ladder->offset, "Skip this many")->check(CLI::NonNegativeNumber)->capture_default_str();
  auto* limit =
      l->add_option("--limit", ladder->limit, "Show at most this many")->check(CLI::Range(1, 200))->capture_default_str();
  auto* matrix = l->add_flag("--matrix", ladder->matrix, "Show the head-to-head matrix of the top models instead");
  matrix->excludes(offset)->excludes(limit);
  l->add_option("--top", ladder->top, "With --matrix: how many of the top models")
      ->check(CLI::Range(2, 64))
      ->capture_default_str()
      ->needs(matrix);
  add_server_option(l, ladder->remote, ctx);
  l->callback([ladder, &ctx] {
    ctx.action = [ladder, &ctx] { return guarded(ladder->remote, [&] { return run_ladder(*ladder, ctx); }); };
  });

  auto ch = std::make_shared<challenge_options>();
  CLI::App* c = app.add_subcommand("challenge", "Queue a bout between two models on the server");
  c->add_option("left", ch->left, "Model id on the left")->required();
  c->add_option("right", ch->right, "Model id on the right")->required();
  c->add_flag("--wait", ch->wait, "Show progress until the bout is done, then its result");
  c->add_flag("--live", ch->live, "Broadcast it at real-time pace, to watch with 'sodasumo watch ID'");
  c->add_option("--ruleset", ch->ruleset, "classic or arena (else the server's default)");
  c->add_option("--seconds", ch->seconds, "Time limit (else the server's default)")->check(CLI::Range(1, max_bout_seconds));
  c->add_option("--left", ch->left_dir, "Left model's direction: as-saved, inverted, mirrored or auto");
  c->add_option("--right", ch->right_dir, "Right model's direction: as-saved, inverted, mirrored or auto");
  add_server_option(c, ch->remote, ctx);
  add_token_option(c, ch->remote);
  c->callback([ch, &ctx] { ctx.action = [ch, &ctx] { return guarded(ch->remote, [&] { return run_challenge(*ch, ctx); }); }; });

  auto ret = std::make_shared<retire_options>();
  CLI::App* t = app.add_subcommand("retire", "Retire one of your models from the ladder");
  t->add_option("id", ret->id, "Model id")->required();
  add_server_option(t, ret->remote, ctx);
  add_token_option(t, ret->remote);
  t->callback([ret, &ctx] { ctx.action = [ret, &ctx] { return guarded(ret->remote, [&] { return run_retire(*ret, ctx); }); }; });
}

}  // namespace soda::cli
