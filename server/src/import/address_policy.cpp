#include "import/address_policy.hpp"

#include <array>
#include <cstdint>

namespace soda::server::import {
namespace {

using boost::asio::ip::address_v4;
using boost::asio::ip::address_v6;

struct v4_range {
  std::uint32_t base;
  int prefix;
  std::string_view name;
};

constexpr std::uint32_t v4(unsigned a, unsigned b, unsigned c, unsigned d) {
  return (a << 24) | (b << 16) | (c << 8) | d;
}

// IANA's special-purpose registry, less the ranges that are routable on the
// Internet (documentation ranges are left out on purpose: nothing answers there).
constexpr std::array<v4_range, 10> v4_forbidden{{
    {v4(0, 0, 0, 0), 8, "unspecified (0.0.0.0/8)"},
    {v4(10, 0, 0, 0), 8, "private (RFC 1918)"},
    {v4(100, 64, 0, 0), 10, "shared (CGNAT, 100.64.0.0/10)"},
    {v4(127, 0, 0, 0), 8, "loopback"},
    {v4(169, 254, 0, 0), 16, "link-local"},
    {v4(172, 16, 0, 0), 12, "private (RFC 1918)"},
    {v4(192, 0, 0, 0), 24, "IETF protocol assignments (192.0.0.0/24)"},
    {v4(192, 168, 0, 0), 16, "private (RFC 1918)"},
    {v4(224, 0, 0, 0), 4, "multicast"},
    {v4(240, 0, 0, 0), 4, "reserved (240.0.0.0/4, broadcast)"},
}};

std::optional<std::string_view> forbidden_v4(const address_v4& a) {
  const std::uint32_t bits = a.to_uint();
  for (const auto& r : v4_forbidden) {
    const std::uint32_t mask = r.prefix == 0 ? 0 : ~std::uint32_t{0} << (32 - r.prefix);
    if ((bits & mask) == r.base) return r.name;
  }
  return std::nullopt;
}

address_v4 v4_at(const address_v6::bytes_type& b, std::size_t offset) {
  return address_v4(address_v4::bytes_type{b[offset], b[offset + 1], b[offset + 2], b[offset + 3]});
}

bool zero(const address_v6::bytes_type& b, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to; ++i) {
    if (b[i] != 0) return false;
  }
  return true;
}

std::optional<std::string_view> forbidden_v6(const address_v6& a) {
  const auto b = a.to_bytes();
  if (a.is_unspecified()) return "unspecified (::)";
  if (a.is_loopback()) return "loopback";
  // ::ffff:a.b.c.d and the deprecated ::a.b.c.d reach the IPv4 address.
  if (a.is_v4_mapped() || zero(b, 0, 12)) return forbidden_v4(v4_at(b, 12));
  // NAT64's well-known prefix 64:ff9b::/96 translates to the IPv4 address.
  if (b[0] == 0x00 && b[1] == 0x64 && b[2] == 0xff && b[3] == 0x9b && zero(b, 4, 12)) {
    return forbidden_v4(v4_at(b, 12));
  }
  // 6to4 2002:AABB:CCDD::/48 tunnels to AA.BB.CC.DD.
  if (b[0] == 0x20 && b[1] == 0x02) return forbidden_v4(v4_at(b, 2));
  if (b[0] == 0xff) return "multicast";
  if ((b[0] & 0xfe) == 0xfc) return "unique local (fc00::/7)";
  if (b[0] == 0xfe && (b[1] & 0xc0) == 0x80) return "link-local";
  if (b[0] == 0xfe && (b[1] & 0xc0) == 0xc0) return "site-local (fec0::/10)";
  return std::nullopt;
}

}  // namespace

std::optional<std::string_view> forbidden_range(const boost::asio::ip::address& a) {
  return a.is_v4() ? forbidden_v4(a.to_v4()) : forbidden_v6(a.to_v6());
}

}  // namespace soda::server::import
