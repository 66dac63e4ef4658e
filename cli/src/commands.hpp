// Registration of the subcommands. Each adds itself to the app and sets
// `action` when it is the one chosen; run() calls the action after parsing.
#pragma once

#include <functional>
#include <iosfwd>

#include <CLI/CLI.hpp>

namespace soda::cli {

struct context {
  std::ostream* out;
  std::ostream* err;
  std::function<int()> action;
};

void add_bout_command(CLI::App& app, context& ctx);
void add_model_commands(CLI::App& app, context& ctx);  // validate, info
void add_replay_command(CLI::App& app, context& ctx);

}  // namespace soda::cli
