// A client's address as the abuse limits count it: IPv4 as is, IPv6 by its
// /64 prefix (one host is usually given a whole /64, so counting single IPv6
// addresses would let one client be millions of clients).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include <boost/asio/ip/address.hpp>

namespace soda::server::http {

struct client_address {
  std::array<std::uint8_t, 16> bytes{};

  static client_address of(const boost::asio::ip::address& a) {
    client_address k;
    if (a.is_v4() || (a.is_v6() && a.to_v6().is_v4_mapped())) {
      const auto v4 = a.is_v4() ? a.to_v4()
                                : boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, a.to_v6());
      const auto b = v4.to_bytes();
      k.bytes[10] = k.bytes[11] = 0xff;
      std::memcpy(k.bytes.data() + 12, b.data(), 4);
    } else {
      const auto b = a.to_v6().to_bytes();
      std::memcpy(k.bytes.data(), b.data(), 8);  // the /64
      k.bytes[8] = 1;  // never equal to a mapped IPv4 key
    }
    return k;
  }
  bool operator==(const client_address&) const = default;
};

struct client_address_hash {
  std::size_t operator()(const client_address& k) const noexcept {
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, k.bytes.data(), 8);
    std::memcpy(&b, k.bytes.data() + 8, 8);
    return std::hash<std::uint64_t>()(a * 0x9e3779b97f4a7c15ull ^ b);
  }
};

}  // namespace soda::server::http
