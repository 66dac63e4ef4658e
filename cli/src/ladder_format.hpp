// The ladder's transparency as text (issue 13, /api/ladder*, /api/models/{id}/facts):
// the standings with their uncertainty and progress, the head-to-head matrix,
// and one model's facts, best wins, worst losses and rating history. Pure
// functions of the server's JSON, so the tests check them against answers
// shaped like the contract; absent optional fields print as blanks or are left
// out, never throw. Every line stays within 80 columns for up to 20 matrix
// columns and names of up to 16 code points (longer names are cut with "…").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace soda::cli {

// GET /api/ladder: rank, rating ± uncertainty, facts, W-D-L, marks
// (* provisional, ~ stale facts), name, owner; then the page footer and the
// progress line when the page carries `progress`.
std::string format_ladder(const nlohmann::json& page);

// GET /api/ladder/progress (also the `progress` of a ladder page), one line:
// "ladder (arena, 60 s): 120 of 351 pairings played, 231 wanted, busy".
std::string format_ladder_progress(const nlohmann::json& progress);

// GET /api/ladder/matrix: a grid of W / D / L / . with the rows' names,
// columns numbered by ladder position, upsets marked.
std::string format_ladder_matrix(const nlohmann::json& matrix);

// GET /api/models/{id}/facts: the facts table (newest first), best wins,
// worst losses and the rating history as a sparkline with its range.
std::string format_model_facts(const nlohmann::json& facts);

// Cuts `text` to at most `width` code points, the last one "…" when cut.
std::string clip(const std::string& text, std::size_t width);

}  // namespace soda::cli
