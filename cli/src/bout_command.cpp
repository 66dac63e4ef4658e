// `sodasumo bout A.xml B.xml`: one local bout, printed as a summary or JSON,
// optionally recorded as a replay file. `sodasumo bout ID` (one argument, a
// number) instead shows a bout played on the server.
#include <iomanip>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "client_commands.hpp"
#include "commands.hpp"
#include "files.hpp"
#include "soda/bout.hpp"
#include "soda/replay.hpp"

namespace soda::cli {

namespace {

struct bout_options {
  std::string left_file, right_file;
  std::string rules = "classic";
  int seconds = 60;
  std::string left_dir = "auto", right_dir = "auto";
  bool json = false;
  std::string replay_file;
  remote_options remote;  // bout ID only; remote.json mirrors `json`
  // Set for the options that only a local bout has, to refuse them with an ID.
  std::vector<CLI::Option*> local_only;
};

std::string hex64(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << v;
  return s.str();
}

direction to_direction(const std::string& name) {
  auto d = parse_direction(name);
  if (!d) throw cli_error(usage, "unknown direction '" + name + "'; use as-saved, inverted, mirrored or auto.");
  return *d;
}

nlohmann::json to_json(const bout_result& r, const bout_settings& s) {
  nlohmann::json j;
  j["ruleset"] = to_string(r.rules);
  j["seconds"] = s.seconds;
  j["frames"] = r.frames;
  j["score"] = r.score;
  j["winner"] = to_string(r.result);
  j["first_contact"] = r.contact ? nlohmann::json{{"frame", r.contact->frame}, {"x", r.contact->x}}
                                 : nlohmann::json(nullptr);
  auto side = [](const side_result& sr, direction d) {
    return nlohmann::json{{"name", sr.name},          {"flipped", sr.flipped}, {"inverted", sr.inverted},
                          {"mirrored", sr.mirrored}, {"direction", to_string(d)}};
  };
  j["left"] = side(r.left, s.left);
  j["right"] = side(r.right, s.right);
  j["tunnelled"] = r.tunnelled;
  j["trajectory_hash"] = hex64(r.trajectory_hash);
  return j;
}

int run_bout_command(const bout_options& o, context& ctx) {
  if (o.right_file.empty()) {
    const auto id = parse_id(o.left_file);
    if (!id) throw cli_error(usage, "bout needs two model files, or one bout id to show a bout from the server.");
    for (const CLI::Option* opt : o.local_only)
      if (opt->count() > 0)
        throw cli_error(usage, opt->get_name() + " applies to local bouts only, not to 'bout " + o.left_file + "'.");
    remote_options remote = o.remote;
    remote.json = o.json;
    return show_remote_bout(*id, remote, ctx);
  }
  if (!o.remote.server.empty())
    throw cli_error(usage, "--server applies to 'bout ID' only; a bout of two files is played here.");
  bout_settings s;
  const auto rules = parse_ruleset(o.rules);
  if (!rules) throw cli_error(usage, "unknown ruleset '" + o.rules + "'; use classic or arena.");
  s.rules = *rules;
  s.seconds = o.seconds;
  s.left = to_direction(o.left_dir);
  s.right = to_direction(o.right_dir);
  const model left = load_model_file(o.left_file);
  const model right = load_model_file(o.right_file);

  std::unique_ptr<replay_recorder> recorder;
  if (!o.replay_file.empty()) recorder = std::make_unique<replay_recorder>();
  const bout_result r = run_bout(left, right, s, recorder.get());
  if (recorder) {
    const auto& bytes = recorder->bytes();
    write_bytes(o.replay_file, bytes.data(), bytes.size());
  }
  if (o.json)
    *ctx.out << to_json(r, s).dump(2) << "\n";
  else
    *ctx.out << describe(r) << "\n";
  return ok;
}

}  // namespace

void add_bout_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<bout_options>();
  CLI::App* cmd = app.add_subcommand("bout", "Play one bout between two model files, or show bout ID from the server");
  cmd->add_option("left", o->left_file, "Model on the left (or a bout id on the server)")->required();
  cmd->add_option("right", o->right_file, "Model on the right");
  o->local_only = {
      cmd->add_option("--ruleset", o->rules, "Rules: classic (the 2008 engine) or arena (fair collisions)")
          ->capture_default_str(),
      cmd->add_option("--seconds", o->seconds, "Time limit; the bout runs seconds*50+1 frames")
          ->check(CLI::Range(1, max_bout_seconds))
          ->capture_default_str(),
      cmd->add_option("--left", o->left_dir, "Left model's direction: as-saved, inverted, mirrored or auto")
          ->capture_default_str(),
      cmd->add_option("--right", o->right_dir, "Right model's direction: as-saved, inverted, mirrored or auto")
          ->capture_default_str(),
      cmd->add_option("--replay", o->replay_file, "Also write the bout's replay to this file"),
  };
  cmd->add_flag("--json", o->json, "Print the result as one JSON object");
  o->remote.top_server = &ctx.server;
  cmd->add_option("--server", o->remote.server,
                  "With a bout id: the server URL (else $SODASUMO_SERVER, else " + std::string(default_server) + ")");
  cmd->callback([o, &ctx] { ctx.action = [o, &ctx] { return run_bout_command(*o, ctx); }; });
}

}  // namespace soda::cli
