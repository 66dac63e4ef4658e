// libFuzzer target: arbitrary bytes through soda::load_model.
//
// A refusal is fine (it must still say why). Whatever is accepted must satisfy
// the invariants the engine relies on (model.hpp, limits.hpp): ends are valid,
// distinct indices; ids are unique and sorted; counts and every number are
// within soda::default_limits, hence finite. Exporting and reloading must give
// an equal model, the same canonical hash and the same text again. Then the
// model wrestles itself for one second, with the broad phase and on all pairs,
// which must agree bit for bit (the broad phase claims to be exact); this is
// where inputs no human would build reach the engine's arithmetic under
// ASan/UBSan. Any violated invariant prints what failed and traps, so
// libFuzzer saves the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "soda/bout.hpp"
#include "soda/limits.hpp"
#include "soda/model.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"

namespace {

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "invariant violated: %s\n", what);
  __builtin_trap();
}

void require(bool ok, const char* what) {
  if (!ok) violated(what);
}

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool within_abs(double v, double limit) { return within(v, -limit, limit); }

template <class T>
bool ids_strictly_ascending(const std::vector<T>& items) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].id < 1) return false;
    if (i > 0 && items[i - 1].id >= items[i].id) return false;
  }
  return true;
}

template <class Link>
bool ends_valid(const std::vector<Link>& links, std::size_t n_masses) {
  for (const Link& s : links) {
    if (s.a < 0 || s.b < 0 || s.a == s.b) return false;
    if (static_cast<std::size_t>(s.a) >= n_masses || static_cast<std::size_t>(s.b) >= n_masses)
      return false;
  }
  return true;
}

void check_accepted(const soda::model& m, std::size_t input_size) {
  const soda::model_limits& l = soda::default_limits;
  require(input_size <= l.max_file_bytes, "accepted a file over max_file_bytes");
  require(!m.masses.empty(), "accepted a model without masses");
  require(m.masses.size() <= l.max_masses, "more masses than max_masses");
  require(m.springs.size() + m.muscles.size() <= l.max_links, "more links than max_links");
  require(m.nodes.size() <= l.max_nodes, "more nodes than max_nodes");
  require(ids_strictly_ascending(m.masses), "mass ids not unique, positive and sorted");
  require(ids_strictly_ascending(m.springs), "spring ids not unique, positive and sorted");
  require(ids_strictly_ascending(m.muscles), "muscle ids not unique, positive and sorted");
  require(ids_strictly_ascending(m.nodes), "node ids not unique, positive and sorted");
  require(ends_valid(m.springs, m.masses.size()), "spring end out of range or both ends equal");
  require(ends_valid(m.muscles, m.masses.size()), "muscle end out of range or both ends equal");

  require(within(m.friction, 0, 1), "friction");
  require(within_abs(m.gravity, l.max_abs_gravity), "gravity");
  require(within(m.springyness, 0, l.max_springyness), "springyness");
  require(std::isfinite(m.surface_friction) && std::isfinite(m.surface_reflection),
          "surface friction or reflection not finite");
  require(within_abs(m.wave_.amplitude, l.max_abs_amplitude), "wave amplitude");
  require(within_abs(m.wave_.phase, l.max_abs_phase), "wave phase");
  require(within_abs(m.wave_.speed, l.max_abs_wave_speed), "wave speed");
  for (const soda::mass& p : m.masses) {
    require(within_abs(p.x, l.max_abs_coordinate) && within_abs(p.y, l.max_abs_coordinate),
            "mass position");
    require(within_abs(p.vx, l.max_abs_velocity) && within_abs(p.vy, l.max_abs_velocity),
            "mass velocity");
  }
  for (const soda::fixed_node& p : m.nodes)
    require(within_abs(p.x, l.max_abs_coordinate) && within_abs(p.y, l.max_abs_coordinate),
            "node position");
  for (const soda::spring& s : m.springs)
    require(within(s.rest_length, 0, l.max_rest_length), "spring rest length");
  for (const soda::muscle& s : m.muscles) {
    require(within(s.rest_length, 0, l.max_rest_length), "muscle rest length");
    require(within_abs(s.amplitude, l.max_abs_amplitude), "muscle amplitude");
    require(within_abs(s.phase, l.max_abs_phase), "muscle phase");
  }
}

void check_round_trip(const soda::model& m) {
  const std::string text = soda::export_model(m);
  const auto again = soda::load_model(text);
  if (!again) {
    std::fprintf(stderr, "reload refused: %s\n", again.error().to_string().c_str());
    violated("load_model refused export_model's output");
  }
  require(*again == m, "load_model(export_model(m)) != m");
  const std::string hash = soda::canonical_hash(m);
  require(hash.size() == 32 && hash.find_first_not_of("0123456789abcdef") == std::string::npos,
          "canonical_hash is not 32 lowercase hex digits");
  require(soda::canonical_hash(*again) == hash, "canonical_hash changed across the round trip");
  require(soda::export_model(*again) == text, "export_model is not a fixed point");
}

void check_bout(const soda::model& m) {
  soda::bout_settings settings;
  settings.seconds = 1;
  // Fixed directions: `automatic` would add a 3000-frame solo run per side,
  // ten times the bout. Inverting one side still covers the reversed clock.
  settings.left = soda::direction::as_saved;
  settings.right = soda::direction::inverted;
  settings.use_broad_phase = true;
  const soda::bout_result broad = soda::run_bout(m, m, settings);
  settings.use_broad_phase = false;
  const soda::bout_result all_pairs = soda::run_bout(m, m, settings);
  require(broad.frames == soda::frames_for(1), "bout ran the wrong number of frames");
  require(broad.trajectory_hash == all_pairs.trajectory_hash,
          "broad phase and all pairs give different trajectories");
  require(broad.score == all_pairs.score, "broad phase and all pairs give different scores");
  require(!soda::describe(broad).empty(), "empty bout summary");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  const auto loaded = soda::load_model(xml);
  if (!loaded) {
    require(!loaded.error().message.empty(), "refusal without a message");
    return 0;
  }
  check_accepted(*loaded, size);
  check_round_trip(*loaded);
  check_bout(*loaded);
  return 0;
}
