#include "http/edge_limits.hpp"

#include <string>

namespace soda::server::http {

edge_limits::edge_limits(edge_settings s)
    : settings_(s),
      accounts_({static_cast<double>(s.accounts_per_hour), s.accounts_per_hour / 3600.0},
                static_cast<std::size_t>(s.rate_table_size)),
      costly_({static_cast<double>(s.costly_per_minute), s.costly_per_minute / 60.0},
              static_cast<std::size_t>(s.rate_table_size)),
      previews_({static_cast<double>(s.previews_per_minute), s.previews_per_minute / 60.0},
                static_cast<std::size_t>(s.rate_table_size)),
      connections_(std::make_shared<connection_limiter>(s.max_connections,
                                                        s.max_connections_per_address)) {}

bool edge_limits::is_trusted_proxy(const boost::asio::ip::address& peer) const {
  return settings_.trusted_proxy && *settings_.trusted_proxy == peer;
}

client_address edge_limits::client_of(const boost::asio::ip::address& peer,
                                      const request& req) const {
  if (is_trusted_proxy(peer)) {
    auto list = std::string_view(req["X-Forwarded-For"]);
    const auto comma = list.rfind(',');
    auto last = comma == std::string_view::npos ? list : list.substr(comma + 1);
    while (!last.empty() && last.front() == ' ') last.remove_prefix(1);
    while (!last.empty() && last.back() == ' ') last.remove_suffix(1);
    boost::system::error_code ec;
    const auto a = boost::asio::ip::make_address(std::string(last), ec);
    if (!ec) return client_address::of(a);
  }
  return client_address::of(peer);
}

std::optional<reply> edge_limits::check(const request& req, route_cost cost,
                                        const client_address& who) {
  if (cost == route_cost::cheap) return std::nullopt;
  const bool account = cost == route_cost::account;
  auto wait = (account ? accounts_ : costly_).take(who);
  std::string message;
  if (wait) {
    const auto seconds = std::to_string(wait->count());
    message = account ? "this address has created " + std::to_string(settings_.accounts_per_hour) +
                            " accounts in the last hour; try again in " + seconds + " s"
                      : "this address has made " + std::to_string(settings_.costly_per_minute) +
                            " costly requests (uploads, challenges, replays, leagues, live, "
                            "previews) in the last minute; try again in " + seconds + " s";
  } else if (cost == route_cost::preview && req[beast_http::field::authorization].empty()) {
    // With a token the api limits the account instead (it knows who that is).
    wait = previews_.take(who);
    if (wait) {
      message = "this address has asked for " + std::to_string(settings_.previews_per_minute) +
                " previews without a token in the last minute; try again in " +
                std::to_string(wait->count()) + " s, or send an account's token";
    }
  }
  if (!wait) return std::nullopt;
  const auto seconds = std::to_string(wait->count());
  auto res = error_response(req, beast_http::status::too_many_requests, "rate_limited",
                            std::move(message), {{"retry_after", wait->count()}});
  res.set(beast_http::field::retry_after, seconds);
  return make_reply(req, std::move(res));
}

}  // namespace soda::server::http
