#include "soda/bout.hpp"

#include <bit>
#include <cstdio>

#include "soda/classic/simulation.hpp"
#include "trajectory_hash.hpp"

static_assert(std::endian::native == std::endian::little,
              "the trajectory hash is defined over little-endian doubles");

namespace soda {

std::optional<direction> parse_direction(std::string_view name) {
  if (name == "as-saved") return direction::as_saved;
  if (name == "inverted") return direction::inverted;
  if (name == "auto") return direction::automatic;
  return std::nullopt;
}

std::string_view to_string(direction d) {
  switch (d) {
    case direction::as_saved:
      return "as-saved";
    case direction::inverted:
      return "inverted";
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

double centroid_x(const classic::body& b) {
  double sum = 0;
  for (const double x : b.x) sum += x;
  return b.size() ? sum / static_cast<double>(b.size()) : 0.0;
}

bool resolve_flip(direction d, const model& m, std::optional<int> natural, bool is_left) {
  switch (d) {
    case direction::as_saved:
      return false;
    case direction::inverted:
      return true;
    case direction::automatic: {
      const int walks = natural ? *natural : natural_direction(m);
      return is_left ? walks < 0 : walks > 0;
    }
  }
  return false;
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
  const bool flip_left = resolve_flip(settings.left, left, settings.left_natural, true);
  const bool flip_right = resolve_flip(settings.right, right, settings.right_natural, false);
  const int frames = frames_for(settings.seconds);

  classic::simulation sim(left, &right, settings.arena_width, flip_left, flip_right,
                          settings.use_broad_phase);
  if (sink) {
    bout_setup setup{&left, &right, settings, flip_left, flip_right, frames,
                     {sim.left().x, sim.left().y}, {sim.right().x, sim.right().y}};
    sink->begin(setup);
  }
  trajectory_hasher hash;
  while (sim.frame() < frames) {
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
  result.rules = settings.rules;
  result.frames = sim.frame();
  result.score = sim.score();
  result.result = result.score > 0 ? winner::left : result.score < 0 ? winner::right : winner::draw;
  result.contact = sim.contact();
  result.left = {left.name, flip_left};
  result.right = {right.name, flip_right};
  result.trajectory_hash = hash.digest();
  const auto& lb = sim.left().bounds;
  const auto& rb = sim.right().bounds;
  result.left_bounds = {lb.left, lb.right, lb.bottom, lb.top};
  result.right_bounds = {rb.left, rb.right, rb.bottom, rb.top};
  if (sink) sink->end(result);
  return result;
}

std::string describe(const bout_result& r) {
  char line[512];
  const char* l = r.left.name.empty() ? "left" : r.left.name.c_str();
  const char* rt = r.right.name.empty() ? "right" : r.right.name.c_str();
  std::string outcome;
  if (r.result == winner::draw)
    outcome = "draw";
  else
    std::snprintf(line, sizeof line, "%s wins by %d", r.result == winner::left ? l : rt,
                  r.score < 0 ? -r.score : r.score),
        outcome = line;
  std::string contact = "no contact";
  if (r.contact) {
    std::snprintf(line, sizeof line, "first contact at frame %d, x = %.2f", r.contact->frame,
                  r.contact->x);
    contact = line;
  }
  std::snprintf(line, sizeof line, "%s%s vs %s%s (%s, %d frames): %s; %s", l,
                r.left.flipped ? " (inverted)" : "", rt, r.right.flipped ? " (inverted)" : "",
                std::string(to_string(r.rules)).c_str(), r.frames, outcome.c_str(), contact.c_str());
  return line;
}

}  // namespace soda
