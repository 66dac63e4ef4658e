// `sodasumo replay FILE --svg OUT`: a picture of a recorded bout.
// `sodasumo replay ID -o FILE`: download the replay of a bout on the server.
#include <memory>
#include <ostream>

#include "cli.hpp"
#include "client_commands.hpp"
#include "commands.hpp"
#include "files.hpp"
#include "replay_svg.hpp"
#include "soda/replay.hpp"

namespace soda::cli {

namespace {

struct replay_options {
  std::string file;
  std::string svg;
  std::string output;  // set: `file` is a bout id to download
  remote_options remote;
};

int run_replay(const replay_options& o, context& ctx) {
  if (!o.output.empty()) {
    const auto id = parse_id(o.file);
    if (!id) throw cli_error(usage, "replay -o downloads a bout from the server: '" + o.file + "' is not a bout id.");
    return download_replay(*id, o.output, o.remote, ctx);
  }
  if (o.svg.empty())
    throw cli_error(usage, "replay needs --svg OUT to draw a replay file, or -o FILE to download bout ID's replay.");
  if (!o.remote.server.empty() || o.remote.json)
    throw cli_error(usage, "--server and --json apply to 'replay ID -o FILE' only.");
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
  CLI::App* cmd =
      app.add_subcommand("replay", "Draw a recorded bout as an SVG picture, or download a bout's replay");
  cmd->add_option("file", o->file, "Replay file (from `sodasumo bout --replay`), or a bout id with -o")->required();
  CLI::Option* svg = cmd->add_option("--svg", o->svg, "Write the picture here");
  cmd->add_option("-o,--output", o->output, "Download bout ID's replay from the server to this file")->excludes(svg);
  add_server_option(cmd, o->remote, ctx);
  cmd->callback([o, &ctx] { ctx.action = [o, &ctx] { return run_replay(*o, ctx); }; });
}

}  // namespace soda::cli
