#include "bouts/bout_runner.hpp"

#include <fmt/format.h>

namespace soda::server::bouts {

soda::bout_settings settings_for(const storage::bout_spec& spec, const cached_model& left,
                                 const cached_model& right) {
  soda::bout_settings s;
  s.rules = spec.ruleset;
  s.seconds = spec.seconds;
  s.left = spec.left_dir;
  s.right = spec.right_dir;
  s.left_natural = left.natural_direction;
  s.right_natural = right.natural_direction;
  return s;
}

std::string hash_hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

storage::stored_result to_stored(const soda::bout_result& r) {
  storage::stored_result s;
  s.score = r.score;
  s.winner = r.result;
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
