// `sodasumo replay FILE --svg OUT`: a picture of a recorded bout.
#include <memory>
#include <ostream>

#include "cli.hpp"
#include "commands.hpp"
#include "files.hpp"
#include "replay_svg.hpp"
#include "soda/replay.hpp"

namespace soda::cli {

namespace {

struct replay_options {
  std::string file;
  std::string svg;
};

int run_replay(const replay_options& o, context& ctx) {
  const auto bytes = read_bytes(o.file);
  const auto r = decode_replay(bytes);
  if (!r) throw cli_error(bad_input, o.file + " is not a valid replay: " + r.error().to_string() + ".");
  const std::string svg = render_replay_svg(*r);
  write_bytes(o.svg, svg.data(), svg.size());
  *ctx.out << o.svg << ": " << r->header.left.name << " vs " << r->header.right.name << ", "
           << r->header.frames << " frames, score " << r->result.score << "\n";
  return ok;
}

}  // namespace

void add_replay_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<replay_options>();
  CLI::App* cmd = app.add_subcommand("replay", "Draw a recorded bout as an SVG picture");
  cmd->add_option("file", o->file, "Replay file (from `sodasumo bout --replay`)")->required();
  cmd->add_option("--svg", o->svg, "Write the picture here")->required();
  cmd->callback([o, &ctx] { ctx.action = [o, &ctx] { return run_replay(*o, ctx); }; });
}

}  // namespace soda::cli
