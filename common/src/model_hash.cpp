// Canonical form behind canonical_hash (docs/models.md):
// - physics parameters, y, velocities, rest lengths, amplitudes and phases as
//   their exact IEEE bits;
// - x relative to the leftmost mass, rounded to 1/65536 px, so a shift in x
//   (which changes the last bits of every x) does not change the hash;
// - masses as a sorted list of those tuples, links as a sorted list of
//   (kind, both end tuples in order, parameters): ids and file order drop out.
// Names, comments, nodes and display fields are not part of the creature.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <xxhash.h>

#include "soda/model_hash.hpp"

namespace soda {

namespace {

using mass_key = std::array<std::uint64_t, 4>;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v); }

}  // namespace

std::string canonical_hash(const model& m) {
  const double min_x = model_bounds(m).min_x;
  std::vector<mass_key> masses;
  masses.reserve(m.masses.size());
  for (const mass& p : m.masses) {
    const auto qx = static_cast<std::int64_t>(std::llround((p.x - min_x) * 65536.0));
    masses.push_back({static_cast<std::uint64_t>(qx), bits(p.y), bits(p.vx), bits(p.vy)});
  }

  using link_key = std::array<std::uint64_t, 12>;
  std::vector<link_key> links;
  auto add = [&](std::uint64_t kind, int a, int b, double rest, double amp, double phase) {
    mass_key ka = masses[a], kb = masses[b];
    if (kb < ka) std::swap(ka, kb);
    links.push_back({kind, ka[0], ka[1], ka[2], ka[3], kb[0], kb[1], kb[2], kb[3], bits(rest),
                     bits(amp), bits(phase)});
  };
  for (const spring& s : m.springs) add(1, s.a, s.b, s.rest_length, 0, 0);
  for (const muscle& s : m.muscles) add(2, s.a, s.b, s.rest_length, s.amplitude, s.phase);

  std::sort(masses.begin(), masses.end());
  std::sort(links.begin(), links.end());

  std::vector<std::uint64_t> data = {
      0x736f64616d6f6431ULL,  // format tag "sodamod1"
      bits(m.friction),       bits(m.gravity),     bits(m.springyness),
      bits(m.wave_.amplitude), bits(m.wave_.phase), bits(m.wave_.speed),
      masses.size(),          links.size()};
  for (const auto& k : masses) data.insert(data.end(), k.begin(), k.end());
  for (const auto& k : links) data.insert(data.end(), k.begin(), k.end());

  const XXH128_hash_t h = XXH3_128bits(data.data(), data.size() * sizeof(std::uint64_t));
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return out;
}

}  // namespace soda
