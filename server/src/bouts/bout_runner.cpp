#include "bouts/bout_runner.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace soda::server::bouts {

soda::bout_settings settings_for(const storage::bout_spec& spec, const cached_model& left,
                                 const cached_model& right) {
  soda::bout_settings s;
  const auto rules = parse_ruleset(spec.ruleset);
  const auto l = parse_direction(spec.left_dir);
  const auto r = parse_direction(spec.right_dir);
  if (!rules || !l || !r) throw std::invalid_argument("the bout's settings are not understood");
  s.rules = *rules;
  s.seconds = spec.seconds;
  s.left = *l;
  s.right = *r;
  s.left_natural = left.natural_direction;
  s.right_natural = right.natural_direction;
  return s;
}

std::string hash_hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

storage::stored_result to_stored(const soda::bout_result& r) {
  storage::stored_result s;
  s.score = r.score;
  s.winner = std::string(to_string(r.result));
  s.frames = r.frames;
  if (r.contact) {
    s.contact_frame = r.contact->frame;
    s.contact_x = r.contact->x;
  }
  s.trajectory_hash = hash_hex(r.trajectory_hash);
  s.left_inverted = r.left.inverted;
  s.left_mirrored = r.left.mirrored;
  s.right_inverted = r.right.inverted;
  s.right_mirrored = r.right.mirrored;
  s.tunnelled = r.tunnelled;
  return s;
}

soda::bout_result play(const storage::bout_spec& spec, const cached_model& left,
                       const cached_model& right, soda::frame_sink* sink) {
  return run_bout(left.model, right.model, settings_for(spec, left, right), sink);
}

}  // namespace soda::server::bouts
