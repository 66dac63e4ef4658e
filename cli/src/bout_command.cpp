// `sodasumo bout A.xml B.xml`: one local bout, printed as a summary or JSON,
// optionally recorded as a replay file.
#include <iomanip>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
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
  CLI::App* cmd = app.add_subcommand("bout", "Play one bout between two model files");
  cmd->add_option("left", o->left_file, "Model on the left")->required();
  cmd->add_option("right", o->right_file, "Model on the right")->required();
  cmd->add_option("--ruleset", o->rules, "Rules: classic (the 2008 engine) or arena (fair collisions)")
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Time limit; the bout runs seconds*50+1 frames")
      ->check(CLI::Range(1, max_bout_seconds))
      ->capture_default_str();
  cmd->add_option("--left", o->left_dir, "Left model's direction: as-saved, inverted, mirrored or auto")
      ->capture_default_str();
  cmd->add_option("--right", o->right_dir, "Right model's direction: as-saved, inverted, mirrored or auto")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the result as one JSON object");
  cmd->add_option("--replay", o->replay_file, "Also write the bout's replay to this file");
  cmd->callback([o, &ctx] { ctx.action = [o, &ctx] { return run_bout_command(*o, ctx); }; });
}

}  // namespace soda::cli
