#include "cli.hpp"

#include <cstdlib>
#include <ostream>

#include "commands.hpp"
#include "files.hpp"
#include "soda/vector_kernels.hpp"

namespace soda::cli {

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (const char* word = std::getenv("SODASUMO_VECTOR_KERNELS")) {
    const auto kernels = parse_vector_kernels(word);
    if (!kernels) {
      err << "sodasumo: SODASUMO_VECTOR_KERNELS must be 'widest' or 'baseline', not '" << word << "'.\n";
      return usage;
    }
    use_vector_kernels(*kernels);
  }
  CLI::App app{"SodaSumo: sumo wrestling for SodaConstructor creatures", "sodasumo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sodasumo 0.1.0");
  context ctx{&out, &err, {}, {}};
  add_bout_command(app, ctx);
  add_model_commands(app, ctx);
  add_replay_command(app, ctx);
  add_client_commands(app, ctx);
  add_import_command(app, ctx);
  add_league_commands(app, ctx);
  add_watch_commands(app, ctx);
  add_evolve_command(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return ok;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return ok;
  } catch (const CLI::CallForVersion& v) {
    out << v.what() << "\n";
    return ok;
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    if (!message.empty() && message.back() != '.') message += '.';
    err << "sodasumo: " << message << " See 'sodasumo --help'.\n";
    return usage;
  }
  try {
    return ctx.action ? ctx.action() : ok;
  } catch (const cli_error& e) {
    err << "sodasumo: " << e.what() << "\n";
    return e.code;
  }
}

}  // namespace soda::cli
