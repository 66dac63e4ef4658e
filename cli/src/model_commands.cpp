// `sodasumo validate FILE...` and `sodasumo info FILE`: what the loader makes
// of model files.
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "commands.hpp"
#include "files.hpp"
#include "soda/bout.hpp"
#include "soda/model_hash.hpp"

namespace soda::cli {

namespace {

struct validate_options {
  std::vector<std::string> files;
  bool json = false;
};

struct info_options {
  std::string file;
  bool json = false;
};

std::string counts(const model& m) {
  return std::to_string(m.masses.size()) + " masses, " + std::to_string(m.springs.size()) +
         " springs, " + std::to_string(m.muscles.size()) + " muscles";
}

int run_validate(const validate_options& o, context& ctx) {
  int bad = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& f : o.files) {
    try {
      const model m = load_model_file(f);
      if (o.json)
        all.push_back({{"file", f}, {"ok", true}, {"masses", m.masses.size()},
                       {"springs", m.springs.size()}, {"muscles", m.muscles.size()}});
      else
        *ctx.out << f << ": ok (" << counts(m) << ")\n";
    } catch (const cli_error& e) {
      ++bad;
      if (e.code == io_error) {
        if (o.json) all.push_back({{"file", f}, {"ok", false}, {"error", e.what()}});
        else *ctx.out << f << ": error: " << e.what() << "\n";
        continue;
      }
      // e.what() is "FILE: where: message."; keep the part after the file name.
      std::string what = e.what();
      if (what.rfind(f + ": ", 0) == 0) what = what.substr(f.size() + 2);
      if (o.json) all.push_back({{"file", f}, {"ok", false}, {"error", what}});
      else *ctx.out << f << ": error: " << what << "\n";
    }
  }
  if (o.json) *ctx.out << all.dump(2) << "\n";
  if (bad) {
    *ctx.err << "sodasumo: " << bad << " of " << o.files.size() << " files are not valid models.\n";
    return bad_input;
  }
  return ok;
}

int run_info(const info_options& o, context& ctx) {
  const model m = load_model_file(o.file);
  const bounds b = model_bounds(m);
  const int walks = natural_direction(m);
  nlohmann::json j = {
      {"name", m.name},
      {"masses", m.masses.size()},
      {"springs", m.springs.size()},
      {"muscles", m.muscles.size()},
      {"nodes", m.nodes.size()},
      {"bounds", {{"min_x", b.min_x}, {"max_x", b.max_x}, {"min_y", b.min_y}, {"max_y", b.max_y}}},
      {"friction", m.friction},
      {"gravity", m.gravity},
      {"springyness", m.springyness},
      {"wave", {{"amplitude", m.wave_.amplitude}, {"phase", m.wave_.phase}, {"speed", m.wave_.speed},
                {"direction", m.wave_.direction}}},
      {"natural_direction", walks > 0 ? "right" : "left"},
      {"canonical_hash", canonical_hash(m)},
  };
  if (o.json) {
    *ctx.out << j.dump(2) << "\n";
    return ok;
  }
  auto& out = *ctx.out;
  out << m.name << ": " << counts(m) << ", " << m.nodes.size() << " fixed nodes\n"
      << "  bounds     x " << b.min_x << " .. " << b.max_x << ", y " << b.min_y << " .. " << b.max_y << "\n"
      << "  friction   " << m.friction << "\n"
      << "  gravity    " << m.gravity << "\n"
      << "  springyness " << m.springyness << "\n"
      << "  wave       amplitude " << m.wave_.amplitude << ", phase " << m.wave_.phase
      << ", speed " << m.wave_.speed << " (" << m.wave_.direction << ")\n"
      << "  walks      " << (walks > 0 ? "right" : "left") << " when alone (classic rules)\n"
      << "  hash       " << canonical_hash(m) << "\n";
  return ok;
}

}  // namespace

void add_model_commands(CLI::App& app, context& ctx) {
  auto v = std::make_shared<validate_options>();
  CLI::App* validate = app.add_subcommand("validate", "Check model files; exit 1 if any is bad");
  validate->add_option("files", v->files, "Model files")->required();
  validate->add_flag("--json", v->json, "Print a JSON array, one object per file");
  validate->callback([v, &ctx] { ctx.action = [v, &ctx] { return run_validate(*v, ctx); }; });

  auto i = std::make_shared<info_options>();
  CLI::App* info = app.add_subcommand("info", "Counts, bounds, parameters and walking direction of a model");
  info->add_option("file", i->file, "Model file")->required();
  info->add_flag("--json", i->json, "Print one JSON object");
  info->callback([i, &ctx] { ctx.action = [i, &ctx] { return run_info(*i, ctx); }; });
}

}  // namespace soda::cli
