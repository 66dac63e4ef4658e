// `sodasumo watch BOUT` and `sodasumo tv`: a live bout (or the TV channel)
// over the server's WebSocket (docs/live.md), decoded with the same stream
// decoder as any replay. On a terminal it draws each frame in text with the
// score line; otherwise it prints one line of progress per second of bout,
// so logs and pipes stay readable. --json prints each bout's final JSON.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "cli.hpp"
#include "client_commands.hpp"
#include "soda/replay.hpp"

namespace soda::cli {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
namespace websocket = beast::websocket;
using nlohmann::json;

struct watch_options {
  remote_options remote;
  std::string bout;
  double speed = 1;
  int bouts = 0;  // tv: stop after this many (0: never)
  bool plain = false;
};

// Draws frames as text: left masses 'o', right masses 'x', the ground '='.
class text_screen {
 public:
  static constexpr int width = 78, height = 20;

  void draw(std::ostream& out, const replay_header& h, const frame_positions& p,
            const std::string& status) {
    std::vector<std::string> rows(height, std::string(width, ' '));
    double lo = h.centre_x - h.arena_width / 2, hi = h.centre_x + h.arena_width / 2;
    double top = 1;
    for (const auto* ys : {&p.left_y, &p.right_y})
      for (double y : *ys) top = std::max(top, y);
    const auto plot = [&](double x, double y, char c) {
      const int col = static_cast<int>(std::lround((x - lo) / (hi - lo) * (width - 1)));
      const int row = height - 2 - static_cast<int>(std::lround(y / top * (height - 2)));
      if (col >= 0 && col < width && row >= 0 && row < height - 1) {
        rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)] = c;
      }
    };
    for (std::size_t i = 0; i < p.left_x.size(); ++i) plot(p.left_x[i], p.left_y[i], 'o');
    for (std::size_t i = 0; i < p.right_x.size(); ++i) plot(p.right_x[i], p.right_y[i], 'x');
    rows.back() = std::string(width, '=');
    out << "\x1b[H\x1b[2J";
    for (const auto& r : rows) out << r << '\n';
    out << status << std::flush;
  }
};

std::string describe_result(const json& bout) {
  const auto& r = bout.at("result");
  if (r.is_null()) return "no result (" + bout.value("status", std::string("?")) + ")";
  const std::string winner = r.at("winner").get<std::string>();
  const std::string left = bout.at("left").at("name").get<std::string>();
  const std::string right = bout.at("right").at("name").get<std::string>();
  const int score = r.at("score").get<int>();
  if (winner == "draw") return "draw, score " + std::to_string(score);
  return (winner == "left" ? left : right) + " (" + winner + ") wins, score " + std::to_string(score);
}

class watcher {
 public:
  watcher(const watch_options& o, context& ctx) : o_(o), ctx_(ctx) {}

  int run(const std::string& target) {
    const auto server = resolve_server(o_.remote);
    net::io_context ioc;
    websocket::stream<beast::tcp_stream> ws(ioc);
    try {
      net::ip::tcp::resolver resolver(ioc);
      beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(10));
      beast::get_lowest_layer(ws).connect(resolver.resolve(server.host, server.port));
      beast::get_lowest_layer(ws).expires_never();
    } catch (const boost::system::system_error& e) {
      throw cli_error(server_error, "cannot reach the server at " + server.base + ": " +
                                        e.code().message() + ".");
    }
    // The bout's requester (or the admin) turns a queued bout live by
    // watching it; so the stored token goes along when there is one. Anyone
    // may watch without one.
    std::string token;
    try {
      token = resolve_token(o_.remote, server);
    } catch (const cli_error&) {
    }
    if (!token.empty()) {
      ws.set_option(websocket::stream_base::decorator([token](websocket::request_type& req) {
        req.set(beast::http::field::authorization, "Bearer " + token);
      }));
    }
    websocket::response_type res;
    beast::error_code ec;
    ws.handshake(res, server.authority, server.path_prefix + target, ec);
    if (ec == websocket::error::upgrade_declined) {
      http::response r;
      r.status = static_cast<int>(res.result_int());
      r.reason = std::string(res.reason());
      r.body = res.body();
      throw api_error(r, server);
    }
    if (ec) throw cli_error(server_error, "the server at " + server.base + " did not open the stream: " + ec.message() + ".");
    const bool terminal = !o_.plain && !o_.remote.json && ctx_.out == &std::cout && ::isatty(1);
    int shown = 0;
    beast::flat_buffer buffer;
    while (true) {
      buffer.clear();
      ws.read(buffer, ec);
      if (ec == websocket::error::closed) return 0;
      if (ec) throw cli_error(server_error, "the stream from " + server.base + " broke off: " + ec.message() + ".");
      const auto data = beast::buffers_to_string(buffer.data());
      if (ws.got_binary()) {
        on_binary(data, terminal);
        continue;
      }
      const auto j = json::parse(data, nullptr, false);
      if (j.is_discarded()) continue;
      const auto type = j.value("type", std::string());
      if (type == "waiting") {
        if (!o_.remote.json) *ctx_.out << "waiting for the bout to start..." << std::endl;
      } else if (type == "idle") {
        if (!o_.remote.json && !idle_said_) *ctx_.out << "nothing is being played; waiting..." << std::endl;
        idle_said_ = true;
      } else if (type == "bout") {
        idle_said_ = false;
        bout_ = j.at("bout");
        decoder_ = replay_stream_decoder{};
        if (!o_.remote.json) {
          *ctx_.out << "bout " << bout_.at("id") << ": " << bout_.at("left").at("name").get<std::string>()
                    << " (left) v " << bout_.at("right").at("name").get<std::string>() << " (right), "
                    << j.value("mode", std::string()) << (j.contains("channel") ? " on tv" : "") << ", "
                    << j.value("viewers", 0) << " watching" << std::endl;
        }
      } else if (type == "skipped") {
        if (!o_.remote.json && !terminal) *ctx_.out << "(skipped frames " << j.value("from", 0) << "-" << j.value("to", 0) << ")" << std::endl;
      } else if (type == "result") {
        const auto& b = j.at("bout");
        if (o_.remote.json) {
          *ctx_.out << b.dump() << std::endl;
        } else {
          if (terminal) *ctx_.out << '\n';
          *ctx_.out << "result: " << describe_result(b) << std::endl;
        }
        ++shown;
        if (o_.bouts > 0 && shown >= o_.bouts) {
          ws.close(websocket::close_code::normal, ec);
          return 0;
        }
      } else if (type == "error") {
        throw cli_error(server_error, sentence(j.at("error").value("message", std::string("the server sent an error"))));
      }
    }
  }

 private:
  void on_binary(const std::string& data, bool terminal) {
    std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    if (!decoder_.has_header()) {
      if (auto ok = decoder_.accept_header(bytes); !ok)
        throw cli_error(server_error, "the server sent a replay header this client cannot read: " + ok.error().to_string() + ".");
      return;
    }
    const auto kind = decoder_.accept_record(bytes);
    if (!kind) throw cli_error(server_error, "the server sent a frame this client cannot read: " + kind.error().to_string() + ".");
    if (*kind == record_kind::trailer || o_.remote.json) return;
    const int f = decoder_.frame(), frames = decoder_.header().frames;
    if (terminal) {
      if (f % 2 == 0 || f == frames) {
        const std::string status = "frame " + std::to_string(f) + "/" + std::to_string(frames) + "   " +
                                   bout_.at("left").at("name").get<std::string>() + " (o) v " +
                                   bout_.at("right").at("name").get<std::string>() + " (x)";
        screen_.draw(*ctx_.out, decoder_.header(), decoder_.positions(), status);
      }
    } else if (f % frames_per_second == 0) {
      *ctx_.out << "  " << f / frames_per_second << " s  frame " << f << "/" << frames << std::endl;
    }
  }

  const watch_options& o_;
  context& ctx_;
  replay_stream_decoder decoder_;
  json bout_ = json::object();
  text_screen screen_;
  bool idle_said_ = false;
};

}  // namespace

void add_watch_commands(CLI::App& app, context& ctx) {
  auto o = std::make_shared<watch_options>();
  CLI::App* w = app.add_subcommand("watch", "Watch a bout on the server: live, or as a replay once it has finished");
  w->add_option("bout", o->bout, "Bout id")->required();
  w->add_option("--speed", o->speed, "Replay speed of a finished bout")->check(CLI::Range(0.25, 16.0));
  w->add_flag("--plain", o->plain, "Progress lines instead of the animation, even on a terminal");
  add_server_option(w, o->remote, ctx);
  add_token_option(w, o->remote);
  w->callback([o, &ctx] {
    ctx.action = [o, &ctx] {
      const auto id = parse_id(o->bout);
      if (!id) throw cli_error(usage, "the bout id '" + o->bout + "' is not a positive whole number.");
      std::string target = "/api/bouts/" + std::to_string(*id) + "/live";
      if (o->speed != 1) target += "?speed=" + std::to_string(o->speed);
      return watcher(*o, ctx).run(target);
    };
  });

  auto t = std::make_shared<watch_options>();
  CLI::App* tv = app.add_subcommand("tv", "Watch the server's TV channel: one bout after another");
  tv->add_option("--bouts", t->bouts, "Stop after this many bouts (default: never)")->check(CLI::NonNegativeNumber);
  tv->add_flag("--plain", t->plain, "Progress lines instead of the animation, even on a terminal");
  add_server_option(tv, t->remote, ctx);
  tv->callback([t, &ctx] {
    ctx.action = [t, &ctx] { return watcher(*t, ctx).run("/api/tv"); };
  });
}

}  // namespace soda::cli
