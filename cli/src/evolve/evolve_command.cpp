// `sodasumo evolve SEED.xml... --out DIR`: the command-line face of the GA
// (ga.hpp). It reads the seeds and opponents (a folder, or a server's top N),
// draws a progress bar on stderr, writes per generation the champion's XML and
// a CSV row, and at the end the SVG plot and champion.xml; --upload sends the
// champion to the server. The GA's result depends only on the inputs and
// --seed, never on --threads.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "client_commands.hpp"
#include "commands.hpp"
#include "evolve/breeder.hpp"
#include "evolve/fitness_plot.hpp"
#include "evolve/ga.hpp"
#include "files.hpp"
#include "http_client.hpp"
#include "soda/model_xml.hpp"

namespace soda::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct evolve_options {
  std::vector<std::string> seeds;
  std::string opponents;
  int top = 16;
  std::string out_dir;
  std::string rules = "arena";
  int seconds = 20;
  std::uint64_t seed = 1;
  evolve::ga_settings ga;
  std::string breeder;
  bool upload = false;
  std::string name;
  bool quiet = false;
  remote_options remote;
};

bool is_url(const std::string& s) { return s.rfind("http://", 0) == 0 || s.rfind("https://", 0) == 0; }

std::vector<model> opponents_from_folder(const std::string& dir) {
  if (!fs::is_directory(dir)) throw cli_error(io_error, "the opponents folder '" + dir + "' does not exist.");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<model> out;
  for (const auto& f : files) out.push_back(load_model_file(f.string()));
  if (out.empty()) throw cli_error(bad_input, "the opponents folder '" + dir + "' holds no .xml models.");
  return out;
}

// The top N of the server's ladder, in ladder order.
std::vector<model> opponents_from_server(const std::string& url, int top) {
  http::client client(http::parse_server_url(url));
  const auto ladder = client.get("/api/ladder?limit=" + std::to_string(top));
  if (ladder.status != 200) throw api_error(ladder, client.server());
  const json page = json::parse(ladder.body, nullptr, false);
  if (page.is_discarded() || !page.contains("ladder") || !page["ladder"].is_array())
    throw cli_error(server_error, "the server at " + client.server().base + " sent a ladder this sodasumo does not understand.");
  std::vector<model> out;
  for (const auto& entry : page["ladder"]) {
    const std::string id = text_of(entry.value("model", json::object()), "id");
    const auto r = client.get("/api/models/" + id + "/xml");
    if (r.status != 200) throw api_error(r, client.server(), "model " + id);
    auto m = load_model(r.body);
    if (!m) throw cli_error(bad_input, "model " + id + " from the server: " + m.error().to_string() + ".");
    m->name = text_of(entry["model"], "name");
    out.push_back(std::move(*m));
  }
  if (out.empty()) throw cli_error(bad_input, "the ladder at " + client.server().base + " has no models yet.");
  return out;
}

std::string fixed(double v, int decimals = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string bar(double fraction, int width = 20) {
  const int full = std::clamp(static_cast<int>(fraction * width + 0.5), 0, width);
  std::string s;
  for (int i = 0; i < width; ++i) s += i < full ? "#" : ".";
  return s;
}

void write_text(const fs::path& p, const std::string& text) { write_bytes(p.string(), text.data(), text.size()); }

// Where --upload sends the champion, and with which token. An explicit
// --server wins; else a server given as --opponents, since the champion of a
// server's ladder belongs on that ladder; else $SODASUMO_SERVER or the default.
struct upload_target {
  http::server_url server;
  std::string token;
};

upload_target resolve_upload_target(const evolve_options& o) {
  const bool server_given = !o.remote.server.empty() || (o.remote.top_server && !o.remote.top_server->empty());
  upload_target t;
  t.server = server_given || !is_url(o.opponents) ? resolve_server(o.remote) : http::parse_server_url(o.opponents);
  t.token = resolve_token(o.remote, t.server);
  return t;
}

std::string upload_champion(const model& champion, const std::string& name, const upload_target& target) {
  http::client client(target.server);
  const auto r = client.post("/api/models?name=" + http::query_value(name), export_model(champion), "application/xml",
                             {{"Authorization", "Bearer " + target.token}});
  if (r.status < 200 || r.status > 299) throw api_error(r, target.server, "the champion");
  const json j = json::parse(r.body, nullptr, false);
  return j.is_discarded() ? std::string() : text_of(j, "id");
}

int run_evolve(evolve_options o, context& ctx) {
  const auto rules = parse_ruleset(o.rules);
  if (!rules) throw cli_error(usage, "unknown ruleset '" + o.rules + "'; use classic or arena.");
  o.ga.bout.rules = *rules;
  o.ga.bout.seconds = o.seconds;
  o.ga.seed = o.seed;
  if (o.ga.elites >= o.ga.population) throw cli_error(usage, "--elites must be smaller than --population.");
  // Before any bout: a missing token found after an hour of evolving would
  // cost the user the upload, or the hour.
  std::optional<upload_target> upload;
  if (o.upload) upload = resolve_upload_target(o);

  std::vector<model> seeds;
  for (const auto& f : o.seeds) seeds.push_back(load_model_file(f));
  std::vector<model> opponents;
  if (!o.opponents.empty())
    opponents = is_url(o.opponents) ? opponents_from_server(o.opponents, o.top) : opponents_from_folder(o.opponents);

  const fs::path out(o.out_dir);
  std::error_code ec;
  fs::create_directories(out / "champions", ec);
  if (ec) throw cli_error(io_error, "cannot create '" + (out / "champions").string() + "': " + ec.message() + ".");

  std::string csv =
      "generation,best,median,mean,champion_opponent_points,champion_hash,champion_masses,champion_links,"
      "champion_origin,bouts_played,bouts_cached,failed_variations,seconds\n";
  write_text(out / "fitness.csv", csv);
  std::vector<evolve::plot_row> rows;
  const auto start = std::chrono::steady_clock::now();
  auto generation_start = start;
  int shown_generation = 0;

  evolve::callbacks cb;
  cb.on_bouts = [&](std::int64_t done, std::int64_t total) {
    if (o.quiet) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - generation_start).count();
    *ctx.err << "\rgeneration " << shown_generation + 1 << "/" << o.ga.generations << " ["
             << bar(total ? static_cast<double>(done) / static_cast<double>(total) : 1) << "] " << done << "/" << total
             << " bouts, " << fixed(s > 0 ? static_cast<double>(done) / s : 0, 0) << " bouts/s   " << std::flush;
  };
  cb.on_generation = [&](const evolve::generation_report& r) {
    const auto now = std::chrono::steady_clock::now();
    const double gen_s = std::chrono::duration<double>(now - generation_start).count();
    const double total_s = std::chrono::duration<double>(now - start).count();
    const auto& champ = r.population[r.champion];
    char name[32];
    std::snprintf(name, sizeof name, "gen-%03d.xml", r.generation);
    model saved = champ.creature;
    saved.name = "evolved-g" + std::to_string(r.generation) + "-" + champ.hash.substr(0, 8);
    write_text(out / "champions" / name, export_model(saved));
    csv += std::to_string(r.generation) + "," + fixed(r.best, 0) + "," + fixed(r.median) + "," + fixed(r.mean, 2) +
           "," + fixed(champ.opponent_points, 0) + "," + champ.hash + "," + std::to_string(champ.creature.masses.size()) +
           "," + std::to_string(champ.creature.springs.size() + champ.creature.muscles.size()) + "," + champ.origin + "," +
           std::to_string(r.bouts_played) + "," + std::to_string(r.bouts_cached) + "," +
           std::to_string(r.failed_variations) + "," + fixed(total_s, 2) + "\n";
    write_text(out / "fitness.csv", csv);
    rows.push_back({r.generation, r.best, r.median, champ.opponent_points});
    if (!o.quiet)
      *ctx.err << "\rgeneration " << r.generation + 1 << "/" << o.ga.generations << " [" << bar(1) << "] best "
               << fixed(r.best, 0) << ", median " << fixed(r.median) << ", champion vs opponents "
               << fixed(champ.opponent_points, 0) << ", " << r.bouts_played << " bouts, "
               << fixed(gen_s > 0 ? static_cast<double>(r.bouts_played) / gen_s : 0, 0) << " bouts/s" << std::endl;
    shown_generation = r.generation + 1;
    generation_start = std::chrono::steady_clock::now();
  };
  if (!o.breeder.empty())
    cb.breed = [&](const evolve::generation_report& r, std::uint64_t seed) {
      return evolve::run_breeder(o.breeder, out, r, seed, o.ga);
    };

  evolve::generation_report last;
  try {
    last = evolve::run(seeds, opponents, o.ga, cb);
  } catch (const std::invalid_argument& e) {
    throw cli_error(usage, std::string(e.what()) + ".");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const cli_error*>(&e)) throw;
    throw cli_error(bad_input, std::string(e.what()) + ".");
  }
  const auto& champ = last.population[last.champion];
  model champion = champ.creature;
  champion.name = o.name.empty() ? "evolved-" + champ.hash.substr(0, 8) : o.name;
  write_text(out / "champion.xml", export_model(champion));
  write_text(out / "fitness.svg",
             evolve::fitness_svg(rows, "sodasumo evolve: " + std::to_string(o.ga.population) + " x " +
                                           std::to_string(o.ga.generations) + ", " + o.rules + " " +
                                           std::to_string(o.seconds) + " s, seed " + std::to_string(o.seed)));
  std::string uploaded;
  if (upload) uploaded = upload_champion(champion, champion.name, *upload);

  if (o.remote.json) {
    json j{{"champion_hash", champ.hash},
           {"fitness", champ.fitness},
           {"opponent_points", champ.opponent_points},
           {"generations", o.ga.generations},
           {"opponents", opponents.size()},
           {"champion", (out / "champion.xml").string()}};
    if (o.upload) j["uploaded_model_id"] = uploaded;
    *ctx.out << j.dump(2) << "\n";
  } else {
    *ctx.out << "champion " << champ.hash << ": fitness " << fixed(champ.fitness, 0) << ", " << fixed(champ.opponent_points, 0)
             << " match points against the " << opponents.size() << " opponents; written to "
             << (out / "champion.xml").string() << "\n";
    if (o.upload) *ctx.out << "uploaded as model " << uploaded << "\n";
  }
  return ok;
}

}  // namespace

void add_evolve_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<evolve_options>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve creatures from seed models by co-evolution (docs/evolve.md)");
  cmd->add_option("seeds", o->seeds, "Seed model files")->required();
  cmd->add_option("--opponents", o->opponents, "A folder of models, or a server URL whose top --top models are fetched");
  cmd->add_option("--top", o->top, "With a server URL: how many of the ladder's top models")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  cmd->add_option("--population", o->ga.population, "Models per generation")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  cmd->add_option("--generations", o->ga.generations, "Generations")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--threads", o->ga.threads, "Threads for bouts (0: one per core); the result does not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "Folder for champions/, fitness.csv, fitness.svg, champion.xml")->required();
  cmd->add_option("--ruleset", o->rules, "Rules of the bouts: classic or arena")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Length of each bout")
      ->check(CLI::Range(1, max_bout_seconds))
      ->capture_default_str();
  cmd->add_option("--elites", o->ga.elites, "Best models carried over unchanged")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--tournament", o->ga.tournament, "Contestants per parent pick")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--crossover", o->ga.crossover_rate, "Share of children made by crossover")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--hall-of-fame", o->ga.hall_of_fame, "Recent champions kept as opponents")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--breeder", o->breeder, "A program that breeds each next generation (protocol: docs/evolve.md)");
  cmd->add_flag("--upload", o->upload, "Upload the final champion to the server");
  cmd->add_option("--name", o->name, "The champion's name (default evolved-HASH)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  add_server_option(cmd, o->remote, ctx);
  add_token_option(cmd, o->remote);
  cmd->callback([o, &ctx] { ctx.action = [o, &ctx] { return run_evolve(*o, ctx); }; });
}

}  // namespace soda::cli
