// Which IP addresses an import may connect to. A public address is fine; an
// address that reaches the server's own machine or network (loopback,
// RFC 1918, unique local, link-local, CGNAT, multicast, unspecified,
// reserved) is not, in any of its IPv6 spellings (IPv4-mapped ::ffff:a.b.c.d,
// IPv4-compatible ::a.b.c.d, NAT64 64:ff9b::/96, 6to4 2002::/16), which are
// checked as the IPv4 address they carry. Pure functions, no state.
#pragma once

#include <optional>
#include <string_view>

#include <boost/asio/ip/address.hpp>

namespace soda::server::import {

// The name of the range `a` lies in ("loopback", "private (RFC 1918)", ...)
// when an import must not connect to it; nullopt for a public address.
std::optional<std::string_view> forbidden_range(const boost::asio::ip::address& a);

}  // namespace soda::server::import
