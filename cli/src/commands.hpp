// Registration of the subcommands. Each adds itself to the app and sets
// `action` when it is the one chosen; run() calls the action after parsing.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace soda::cli {

struct context {
  std::ostream* out;
  std::ostream* err;
  std::function<int()> action;
  std::string server;  // `sodasumo --server URL COMMAND`, for the client commands
};

void add_bout_command(CLI::App& app, context& ctx);
void add_model_commands(CLI::App& app, context& ctx);  // validate, info
void add_replay_command(CLI::App& app, context& ctx);
// register, upload, models, ladder, challenge, retire (bout ID and replay ID
// -o FILE are the remote forms of the commands above).
void add_client_commands(CLI::App& app, context& ctx);
// import URL|user/model (import_command.cpp).
void add_import_command(CLI::App& app, context& ctx);
// league create, enter, show (league_commands.cpp).
void add_league_commands(CLI::App& app, context& ctx);
// watch BOUT, tv (watch_command.cpp).
void add_watch_commands(CLI::App& app, context& ctx);
// evolve SEED.xml... (evolve/evolve_command.cpp).
void add_evolve_command(CLI::App& app, context& ctx);

}  // namespace soda::cli
