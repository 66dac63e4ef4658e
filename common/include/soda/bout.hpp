// A whole bout: two models placed in the arena, played for a time limit under a
// rule set, scored. Deterministic: the same models and settings give the same
// trajectory, bit for bit, on every run, build type and thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "soda/frame_sink.hpp"
#include "soda/model.hpp"
#include "soda/ruleset.hpp"

namespace soda {

enum class direction {
  as_saved,   // muscles run as the file has them
  inverted,   // "Invert Direction": the muscle clock runs backwards
  mirrored,   // the model reflected x -> -x before placement
  automatic,  // face the opponent: turn a model that walks away from it
              // (classic: inverted, as the dissertation did; arena: mirrored)
};

std::optional<direction> parse_direction(std::string_view name);
std::string_view to_string(direction d);

inline constexpr int frames_per_second = 50;
inline constexpr int max_bout_seconds = 600;

struct bout_settings {
  ruleset rules = ruleset::classic;
  int seconds = 60;  // the bout runs seconds * 50 + 1 frames
  direction left = direction::automatic;
  direction right = direction::automatic;
  double arena_width = 850;
  // Natural walking directions (+1 right, -1 left) when the caller already knows
  // them; otherwise `automatic` computes them with a solo run.
  std::optional<int> left_natural, right_natural;
  bool use_broad_phase = true;  // off only to check the broad phase against all pairs
};

enum class winner { left, right, draw };
std::string_view to_string(winner w);

struct first_contact {
  int frame = 0;  // the frame (1-based) of the first hit
  double x = 0;   // its x coordinate
  bool operator==(const first_contact&) const = default;
};

struct side_result {
  std::string name;
  bool flipped = false;   // inverted or mirrored
  bool inverted = false;  // muscle clock backwards
  bool mirrored = false;  // reflected x -> -x
};

struct bout_result {
  ruleset rules = ruleset::classic;
  int frames = 0;
  int score = 0;  // > 0: left wins by that much; < 0: right wins; 0: draw
  winner result = winner::draw;
  std::optional<first_contact> contact;
  side_result left, right;
  std::uint64_t trajectory_hash = 0;  // XXH3-64 of every frame's positions
  bounds left_bounds{}, right_bounds{};  // classic: from the last frame's move; arena: final
  // Mass-through-link crossings that ended a frame uncorrected, summed over
  // the bout (both models' masses).
  int tunnelled = 0;
};

// What a frame sink learns before the first frame: the models as placed.
struct bout_setup {
  const model* left = nullptr;   // as loaded (before placement and mirroring)
  const model* right = nullptr;
  bout_settings settings;
  side_result left_side, right_side;  // names and how each side was turned
  int frames = 0;
  // Where the arena's centre lies in the positions' coordinates: classic keeps
  // the 2008 frame (centre at width/2), arena is centred (0).
  double centre_x = 0;
  body_view left_start, right_start;  // placed positions before frame 1
};

int frames_for(int seconds);

// +1 if the model, alone under classic rules and placed as the left model,
// ends frame 3000 with its centroid right of where it was after frame 1
// (or exactly there); -1 otherwise.
int natural_direction(const model& m);

bout_result run_bout(const model& left, const model& right, const bout_settings& settings,
                     frame_sink* sink = nullptr);

// Renders the result as the one-line summary the CLI prints.
std::string describe(const bout_result& r);

}  // namespace soda
