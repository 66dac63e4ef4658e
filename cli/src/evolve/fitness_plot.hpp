// The SVG plot `sodasumo evolve` writes at the end: fitness over generations.
#pragma once

#include <string>
#include <vector>

namespace soda::evolve {

struct plot_row {
  int generation = 0;
  double best = 0, median = 0, champion_opponent_points = 0;
};

// A self-contained SVG (no scripts, no external fonts): best and median
// fitness, and the champion's points against the given opponents alone.
std::string fitness_svg(const std::vector<plot_row>& rows, const std::string& title);

}  // namespace soda::evolve
