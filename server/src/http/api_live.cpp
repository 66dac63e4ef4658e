// The WebSocket routes (docs/live.md): checking an upgrade request before the
// handshake, so a bad id or speed is an ordinary HTTP error, and the answer
// to a plain GET on them.
#include "http/api.hpp"
#include "http/handler_guard.hpp"
#include "http/request_parsing.hpp"
#include "storage/bouts.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

constexpr double min_speed = 0.25;
constexpr double max_speed = 16;

// A browser cannot set Authorization on a WebSocket, so the web client offers
// its token as a second subprotocol, `sodasumo.bearer.<token>`, beside
// `sodasumo`; the server answers with `sodasumo` only, so the token is never
// echoed, and it stays out of URLs and access logs (unlike ?token=).
constexpr std::string_view bearer_protocol = "sodasumo.bearer.";

struct offered_protocols {
  bool sodasumo = false;
  std::string token;
};

offered_protocols parse_protocols(std::string_view header) {
  offered_protocols out;
  while (!header.empty()) {
    const auto comma = header.find(',');
    auto item = header.substr(0, comma);
    header = comma == std::string_view::npos ? std::string_view() : header.substr(comma + 1);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    if (item == "sodasumo") out.sodasumo = true;
    if (item.starts_with(bearer_protocol)) out.token = std::string(item.substr(bearer_protocol.size()));
  }
  return out;
}

}  // namespace

std::variant<watch_target, reply> api::websocket_target(const request& req,
                                                        const route_match& m) const {
  try {
    return check_websocket_target(req, m);
  } catch (...) {
    const auto kind = classify(std::current_exception());
    report_failure(s_.stats, failure_source::websocket, kind, describe_request(req),
                   current_exception_text());
    return failure_reply(req.version(), req.keep_alive(), req.method(), kind);
  }
}

std::variant<watch_target, reply> api::check_websocket_target(const request& req,
                                                              const route_match& m) const {
  if (auto refused = refuse_target(req)) return std::move(*refused);
  if (stopping_) {
    return error_reply(req, status::service_unavailable, "stopping", "the server is stopping");
  }
  if (m.found == nullptr || m.found->method != beast_http::verb::get ||
      (m.found->pattern != "/api/tv" && m.found->pattern != "/api/bouts/{id}/live")) {
    return error_reply(req, status::not_found, "not_found",
                       "there is no WebSocket endpoint at " + std::string(req.target()));
  }
  watch_target t;
  if (m.found->pattern == "/api/tv") {
    t.tv = true;
    t.answer_protocol = parse_protocols(req[beast_http::field::sec_websocket_protocol]).sodasumo;
  } else {
    const auto id = parse_id(m.params.at(0));
    if (!id || !s_.db.read(storage::bouts::find, *id)) {
      return error_reply(req, status::not_found, "not_found", "there is no bout " + m.params.at(0));
    }
    t.bout = *id;
    const auto bout = s_.db.read(storage::bouts::find, *id);
    const auto offered = parse_protocols(req[beast_http::field::sec_websocket_protocol]);
    t.answer_protocol = offered.sodasumo;
    std::optional<identity> who = authenticate(req);
    if (!who && !offered.token.empty()) who = authenticate_token(offered.token);
    t.may_turn_live = who && bout &&
                      (who->admin || (who->account && bout->spec.requested_by == who->account->id));
    const auto query = parse_query(m.query);
    if (!query) {
      return error_reply(req, status::bad_request, "bad_parameter", query.error().message,
                         {{"where", query.error().where}});
    }
    if (auto it = query->find("speed"); it != query->end()) {
      double speed = 0;
      std::size_t used = 0;
      try {
        speed = std::stod(it->second, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != it->second.size() || !(speed >= min_speed && speed <= max_speed)) {
        return error_reply(req, status::bad_request, "bad_parameter",
                           "speed must be a number from 0.25 to 16", {{"where", "speed"}});
      }
      t.speed = speed;
    }
  }
  auto ticket = s_.live.admit();
  if (!ticket) {
    return error_reply(req, status::service_unavailable, "too_many_viewers",
                       "the server has as many viewers as it takes; try again later");
  }
  t.ticket = std::move(*ticket);
  return t;
}

void api::live_bout(const request& req, const route_match&, responder respond) const {
  auto res = error_response(req, status::upgrade_required, "upgrade_required",
                            "this is a WebSocket endpoint: connect with Upgrade: websocket");
  res.set(beast_http::field::upgrade, "websocket");
  respond(make_reply(req, std::move(res)));
}

void api::tv(const request& req, const route_match& m, responder respond) const {
  live_bout(req, m, std::move(respond));
}

}  // namespace soda::server::http
