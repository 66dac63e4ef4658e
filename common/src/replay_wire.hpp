// Byte-level pieces of the replay format (docs/replay-format.md) that the
// encoder and the decoder share, so the two agree by construction: fixed-width
// integers and doubles in little-endian order, unsigned LEB128 varints, zigzag,
// and the constants of the file layout.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "soda/replay.hpp"

namespace soda::replay_wire {

// magic (4), version (u16), header body length (u32)
inline constexpr std::size_t header_prefix_size = 10;
// index offset (u32), checksum (u64), end marker (4)
inline constexpr std::size_t footer_size = 16;
inline constexpr std::array<std::uint8_t, 4> end_marker = {'S', 'S', 'R', 'E'};
inline constexpr std::uint64_t checksum_seed = 0;

// Format limits beyond those of the values' types (docs/replay-format.md).
inline constexpr std::uint64_t max_name_bytes = 65535;
inline constexpr std::uint64_t max_masses = 65535;
inline constexpr std::uint64_t max_links = 1u << 20;
inline constexpr std::uint64_t max_frames = 1u << 24;
inline constexpr std::uint64_t max_keyframe_interval = 1u << 16;
inline constexpr int max_quantum_shift = 16;

inline void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v) { out.push_back(v); }

template <typename T>
void put_le(std::vector<std::uint8_t>& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

inline void put_f64(std::vector<std::uint8_t>& out, double v) {
  put_le(out, std::bit_cast<std::uint64_t>(v));
}

inline void put_varint(std::vector<std::uint8_t>& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

inline std::uint64_t zigzag(std::int64_t n) {
  return (static_cast<std::uint64_t>(n) << 1) ^ static_cast<std::uint64_t>(n >> 63);
}

inline std::int64_t unzigzag(std::uint64_t z) {
  return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
}

inline void put_zigzag(std::vector<std::uint8_t>& out, std::int64_t n) { put_varint(out, zigzag(n)); }

inline void put_string(std::vector<std::uint8_t>& out, std::string_view s) {
  put_varint(out, s.size());
  out.insert(out.end(), s.begin(), s.end());
}

inline std::uint8_t direction_code(direction d) {
  switch (d) {
    case direction::as_saved:
      return 0;
    case direction::inverted:
      return 1;
    case direction::automatic:
      return 2;
    case direction::mirrored:  // added after the first three: codes never change
      return 3;
  }
  return 2;
}

inline constexpr std::uint8_t side_inverted = 1, side_mirrored = 2;  // the side flags byte

inline std::uint8_t winner_code(winner w) {
  switch (w) {
    case winner::left:
      return 0;
    case winner::right:
      return 1;
    case winner::draw:
      return 2;
  }
  return 2;
}

}  // namespace soda::replay_wire
