#include "soda/bout.hpp"

#include <bit>
#include <cstdio>

#include "soda/arena/simulation.hpp"
#include "soda/classic/simulation.hpp"
#include "trajectory_hash.hpp"

static_assert(std::endian::native == std::endian::little,
              "the trajectory hash is defined over little-endian doubles");

namespace soda {

std::optional<direction> parse_direction(std::string_view name) {
  if (name == "as-saved") return direction::as_saved;
  if (name == "inverted") return direction::inverted;
  if (name == "mirrored") return direction::mirrored;
  if (name == "auto") return direction::automatic;
  return std::nullopt;
}

std::string_view to_string(direction d) {
  switch (d) {
    case direction::as_saved:
      return "as-saved";
    case direction::inverted:
      return "inverted";
    case direction::mirrored:
      return "mirrored";
    case direction::automatic:
      return "auto";
  }
  return "?";
}

std::string_view to_string(winner w) {
  switch (w) {
    case winner::left:
      return "left";
    case winner::right:
      return "right";
    case winner::draw:
      return "draw";
  }
  return "?";
}

int frames_for(int seconds) { return seconds * frames_per_second + 1; }

namespace {

constexpr double natural_direction_width = 850;
constexpr int natural_direction_frames = 3000;

bounds bounds_of(const classic::body& b) {
  // classic: the 2008 box of the last move; arena: the final positions.
  return {b.bounds.left, b.bounds.right, b.bounds.bottom, b.bounds.top};
}

double centroid_x(const classic::body& b) {
  double sum = 0;
  for (const double x : b.x) sum += x;
  return b.size() ? sum / static_cast<double>(b.size()) : 0.0;
}

// How a side is turned: `auto` faces the opponent, by running the muscles
// backwards (classic, as the dissertation did) or by mirroring (arena).
side_result resolve_side(direction d, const model& m, std::optional<int> natural, bool is_left,
                         ruleset rules) {
  side_result r;
  r.name = m.name;
  switch (d) {
    case direction::as_saved:
      break;
    case direction::inverted:
      r.inverted = true;
      break;
    case direction::mirrored:
      r.mirrored = true;
      break;
    case direction::automatic: {
      const int walks = natural ? *natural : natural_direction(m);
      const bool away = is_left ? walks < 0 : walks > 0;
      (rules == ruleset::arena ? r.mirrored : r.inverted) = away;
      break;
    }
  }
  r.flipped = r.inverted || r.mirrored;
  return r;
}

template <class Simulation>
bout_result play(Simulation& sim, bout_setup& setup, frame_sink* sink) {
  setup.left_start = {sim.left().x, sim.left().y};
  setup.right_start = {sim.right().x, sim.right().y};
  if (sink) sink->begin(setup);
  trajectory_hasher hash;
  while (sim.frame() < setup.frames) {
    sim.step();
    const auto& l = sim.left();
    const auto& r = sim.right();
    hash.add(l.x);
    hash.add(l.y);
    hash.add(r.x);
    hash.add(r.y);
    if (sink) sink->frame({sim.frame(), {l.x, l.y}, {r.x, r.y}});
  }
  bout_result result;
  result.rules = setup.settings.rules;
  result.frames = sim.frame();
  result.score = sim.score();
  result.result = result.score > 0 ? winner::left : result.score < 0 ? winner::right : winner::draw;
  result.contact = sim.contact();
  result.left = setup.left_side;
  result.right = setup.right_side;
  result.trajectory_hash = hash.digest();
  result.left_bounds = bounds_of(sim.left());
  result.right_bounds = bounds_of(sim.right());
  result.tunnelled = sim.tunnelled();
  if (sink) sink->end(result);
  return result;
}

}  // namespace

int natural_direction(const model& m) {
  classic::simulation solo(m, nullptr, natural_direction_width, false, false, false);
  solo.step();
  const double start = centroid_x(solo.left());
  while (solo.frame() < natural_direction_frames) solo.step();
  return centroid_x(solo.left()) - start >= 0 ? 1 : -1;
}

bout_result run_bout(const model& left, const model& right, const bout_settings& settings,
                     frame_sink* sink) {
  bout_setup setup;
  setup.left = &left;
  setup.right = &right;
  setup.settings = settings;
  setup.left_side = resolve_side(settings.left, left, settings.left_natural, true, settings.rules);
  setup.right_side = resolve_side(settings.right, right, settings.right_natural, false, settings.rules);
  setup.frames = frames_for(settings.seconds);

  if (settings.rules == ruleset::arena) {
    setup.centre_x = 0;
    arena::simulation sim(left, &right, {setup.left_side.mirrored, setup.left_side.inverted},
                          {setup.right_side.mirrored, setup.right_side.inverted});
    return play(sim, setup, sink);
  }
  setup.centre_x = settings.arena_width / 2;
  const model l = setup.left_side.mirrored ? arena::mirror(left) : left;
  const model r = setup.right_side.mirrored ? arena::mirror(right) : right;
  classic::simulation sim(l, &r, settings.arena_width, setup.left_side.inverted,
                          setup.right_side.inverted, settings.use_broad_phase);
  return play(sim, setup, sink);
}

std::string describe(const bout_result& r) {
  auto side = [](const side_result& sr, const char* fallback) {
    std::string n = sr.name.empty() ? fallback : sr.name;
    if (sr.inverted) n += " (inverted)";
    if (sr.mirrored) n += " (mirrored)";
    return n;
  };
  const std::string l = side(r.left, "left"), rt = side(r.right, "right");
  std::string out = l + " vs " + rt + " (" + std::string(to_string(r.rules)) + ", " +
                    std::to_string(r.frames) + " frames): ";
  if (r.result == winner::draw)
    out += "draw";
  else
    out += (r.result == winner::left ? r.left.name : r.right.name) + " wins by " +
           std::to_string(r.score < 0 ? -r.score : r.score);
  if (r.contact) {
    char at[96];
    std::snprintf(at, sizeof at, "; first contact at frame %d, x = %.2f", r.contact->frame, r.contact->x);
    out += at;
  } else {
    out += "; no contact";
  }
  if (r.tunnelled) out += "; " + std::to_string(r.tunnelled) + " tunnelled";
  return out;
}

}  // namespace soda
