// The ladder's answers as text (see ladder_format.hpp). Ratings keep one
// decimal where they are the subject (the standings, a model's rating) and are
// rounded where they only place an opponent; expected scores and surprises
// keep two, the precision the fit means them at.
#include "ladder_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "client_commands.hpp"

namespace soda::cli {
namespace {

using nlohmann::json;

double number(const json& j, const char* key, double fallback = 0.0) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

std::int64_t count(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<std::int64_t>() : 0;
}

// The contract's names first, then the older aliases (`deviation`, `matches`).
double uncertainty_of(const json& j) { return number(j, "uncertainty", number(j, "deviation")); }

std::int64_t facts_of(const json& j) {
  return j.contains("facts") && j["facts"].is_number() ? count(j, "facts") : count(j, "matches");
}

std::string printf_string(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string signed_2(double v) { return printf_string("%+.2f", std::abs(v) < 0.005 ? 0.0 : v); }

std::string name_of(const json& j) {
  if (!j.is_object()) return "";
  const std::string n = text_of(j, "name");
  return n.empty() ? "model " + text_of(j, "id") : n;
}

std::string owner_of(const json& model) {
  const auto it = model.find("owner");
  return it != model.end() && it->is_object() ? text_of(*it, "name") : "";
}

const json& array_at(const json& j, const char* key) {
  static const json empty = json::array();
  const auto it = j.find(key);
  return it != j.end() && it->is_array() ? *it : empty;
}

// "40 points", "1 point".
std::string points_text(const json& fact) {
  const auto p = count(fact, "points");
  return std::to_string(p) + (p == 1 ? " point" : " points");
}

// A leg's score from the model's side, "+25", "-15", "0"; "" if it did not play that side.
std::string leg_score(const json& fact, const char* side) {
  for (const auto& leg : array_at(fact, "legs")) {
    if (text_of(leg, "side") != side) continue;
    const auto s = count(leg, "score");
    return s > 0 ? "+" + std::to_string(s) : std::to_string(s);
  }
  return "";
}

// The outcome from the row's side: "W", "D", "L" (1, 0.5, 0).
char outcome_letter(double outcome) { return outcome > 0.75 ? 'W' : outcome < 0.25 ? 'L' : 'D'; }

// An upset: the result went the other way than the fit expected. Past 0.5 by
// more than the expected score's shown precision, so that a loss between two
// equally rated models (expected 0.5 give or take rounding) is no upset.
bool upset(const json& cell) {
  const auto e = cell.find("expected");
  if (e == cell.end() || !e->is_number()) return false;
  return std::abs(number(cell, "outcome") - e->get<double>()) > 0.505;
}

std::string pad_left(const std::string& s, std::size_t width) {
  const auto w = display_width(s);
  return w >= width ? s : std::string(width - w, ' ') + s;
}

std::string pad_right(const std::string& s, std::size_t width) {
  const auto w = display_width(s);
  return w >= width ? s : s + std::string(width - w, ' ');
}

// Eight levels, lowest to highest.
constexpr const char* spark_levels[] = {"▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
constexpr std::size_t max_spark = 60;

// The ratings as a sparkline of at most max_spark characters: with more
// points, each character is the last rating of its share of them (the rating
// a reader would have seen at that time, not an average nobody had).
std::string sparkline(const std::vector<double>& ratings) {
  if (ratings.empty()) return "";
  const std::size_t n = std::min(ratings.size(), max_spark);
  std::vector<double> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = ratings[(i + 1) * ratings.size() / n - 1];
  const auto [lo, hi] = std::minmax_element(points.begin(), points.end());
  std::string out;
  for (const double r : points) {
    const double t = *hi - *lo < 1e-9 ? 0.5 : (r - *lo) / (*hi - *lo);
    out += spark_levels[std::clamp(static_cast<int>(t * 7.0 + 0.5), 0, 7)];
  }
  return out;
}

std::string fact_line(const json& f, const char* preposition) {
  const json& opp = f.contains("opponent") ? f["opponent"] : json::object();
  std::string line = "  " + std::string(preposition) + " " + clip(name_of(opp), 24);
  if (opp.contains("rating") && opp["rating"].is_number())
    line += " (" + printf_string("%.0f", opp["rating"].get<double>()) + ")";
  line += ": " + points_text(f);
  if (f.contains("expected") && f["expected"].is_number())
    line += ", expected " + printf_string("%.2f", f["expected"].get<double>());
  return line + ", match " + text_of(f, "match") + "\n";
}

}  // namespace

std::string clip(const std::string& text, std::size_t width) {
  if (display_width(text) <= width || width == 0) return text;
  std::string out;
  std::size_t points = 0;
  for (const char c : text) {
    const bool lead = (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    if (lead && ++points == width) break;
    out += c;
  }
  return out + "…";
}

std::string format_ladder_progress(const json& p) {
  std::string out = "ladder";
  const std::string ruleset = text_of(p, "ruleset");
  if (!ruleset.empty())
    out += " (" + ruleset + (p.contains("seconds") ? ", " + text_of(p, "seconds") + " s" : "") + ")";
  out += ": ";
  const auto possible = count(p, "pairings_possible");
  const auto played = count(p, "pairings_played");
  const auto wanted = count(p, "pairings_wanted");
  const auto failed = count(p, "pairings_failed");
  if (possible == 0) {
    const auto n = count(p, "active_models");
    out += "no pairings yet (" + std::to_string(n) + (n == 1 ? " active model)" : " active models)");
  } else {
    out += played >= possible ? "all " + std::to_string(possible) + " pairings played"
                              : std::to_string(played) + " of " + std::to_string(possible) + " pairings played";
    out += wanted > 0 ? ", " + std::to_string(wanted) + " wanted" : ", none wanted";
    if (failed > 0) out += ", " + std::to_string(failed) + " failed";
  }
  const std::string state = text_of(p, "state");
  if (!state.empty()) out += ", " + state;
  return out + "\n";
}

std::string format_ladder(const json& page) {
  const auto& entries = page.at("ladder");
  std::string out;
  if (entries.empty()) {
    out = "the ladder is empty\n";
  } else {
    std::vector<std::vector<std::string>> rows;
    bool any_provisional = false, any_stale = false;
    for (const auto& e : entries) {
      const bool provisional = e.value("provisional", false);
      const bool stale = count(e, "stale_facts") > 0;
      any_provisional = any_provisional || provisional;
      any_stale = any_stale || stale;
      const json& m = e.at("model");
      char rating[96];
      std::snprintf(rating, sizeof rating, "%6.1f ± %5.1f", number(e, "rating"), uncertainty_of(e));
      rows.push_back({text_of(e, "rank"), std::string(rating) + (provisional ? "*" : "") + (stale ? "~" : ""),
                      std::to_string(facts_of(e)),
                      text_of(e, "wins") + "-" + text_of(e, "draws") + "-" + text_of(e, "losses"), clip(name_of(m), 24),
                      clip(owner_of(m), 16)});
    }
    out = format_table(
        {{"RANK", true}, {"RATING", false}, {"FACTS", true}, {"W-D-L", true}, {"NAME", false}, {"OWNER", false}}, rows);
    if (any_provisional) out += "* provisional: too few facts yet for the rating to settle\n";
    if (any_stale) out += "~ some of its facts are from an older engine version and wait to be replayed\n";
    out += page_footer(page, entries.size());
  }
  if (const auto it = page.find("progress"); it != page.end() && it->is_object()) out += format_ladder_progress(*it);
  return out;
}

std::string format_ladder_matrix(const json& m) {
  const auto& models = array_at(m, "models");
  const auto& cells = array_at(m, "cells");
  const std::size_t n = models.size();
  if (n == 0) return "no models on the ladder\n";
  // Up to 20 columns get a number each and room for the upset mark; more
  // get one character each, numbered by two header lines (tens, units).
  const bool wide = n <= 20;
  const std::size_t name_width = wide ? 15 : 12;
  const std::size_t rank_width = std::to_string(n).size();
  std::size_t longest = 0;
  for (const auto& model : models) longest = std::max(longest, display_width(clip(name_of(model), name_width)));
  const std::string gap = wide ? "  " : " ";
  const std::string lead(rank_width + gap.size() + longest + (wide ? 1 : 0), ' ');

  std::string out = "head to head of the top " + std::to_string(n) + ", each row against each column:\n";
  out += wide ? "W win, D draw, L loss, . not played; ! an upset (against the fit's expectation)\n"
              : "W win, D draw, L loss, . not played; lower case (w, d, l): an upset\n";
  if (wide) {
    std::string header = lead;
    for (std::size_t j = 0; j < n; ++j) header += pad_left(std::to_string(j + 1), 2) + " ";
    while (!header.empty() && header.back() == ' ') header.pop_back();
    out += header + "\n";
  } else {
    std::string tens = lead + " ", units = lead + " ";  // the row's space after the name
    for (std::size_t j = 0; j < n; ++j) {
      const auto r = j + 1;
      tens += r >= 10 ? static_cast<char>('0' + (r / 10) % 10) : ' ';
      units += static_cast<char>('0' + r % 10);
    }
    while (!tens.empty() && tens.back() == ' ') tens.pop_back();
    out += tens + "\n" + units + "\n";
  }
  std::size_t played = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::string row =
        pad_left(std::to_string(i + 1), rank_width) + gap + pad_right(clip(name_of(models[i]), name_width), longest);
    row += " ";
    const json& line = i < cells.size() && cells[i].is_array() ? cells[i] : json::array();
    for (std::size_t j = 0; j < n; ++j) {
      const json& c = j < line.size() ? line[j] : json();
      std::string cell;
      if (i == j) {
        cell = "-";
      } else if (!c.is_object()) {
        cell = ".";
      } else {
        ++played;
        const char letter = outcome_letter(number(c, "outcome"));
        const bool surprise = upset(c);
        if (wide)
          cell = std::string(1, letter) + (surprise ? "!" : "");
        else
          cell = std::string(1, surprise ? static_cast<char>(letter - 'A' + 'a') : letter);
      }
      // Wide: each column is three characters, the letter under the units
      // digit of its number and the upset mark after it.
      row += wide ? " " + pad_right(cell, 2) : cell;
    }
    while (!row.empty() && row.back() == ' ') row.pop_back();
    out += row + "\n";
  }
  const auto pairs = n * (n - 1) / 2;
  out += std::to_string(played / 2) + " of " + std::to_string(pairs) + " pairings among them played\n";
  return out;
}

std::string format_model_facts(const json& f) {
  const auto& facts = array_at(f, "facts");
  if (facts.empty()) return "no ladder facts yet\n";
  std::vector<std::vector<std::string>> rows;
  bool any_stale = false;
  for (const auto& x : facts) {
    const bool stale = x.value("stale", false);
    any_stale = any_stale || stale;
    const json& opp = x.contains("opponent") ? x["opponent"] : json::object();
    const bool has_rating = opp.is_object() && opp.contains("rating") && opp["rating"].is_number();
    const bool has_expected = x.contains("expected") && x["expected"].is_number();
    const bool has_surprise = x.contains("surprise") && x["surprise"].is_number();
    rows.push_back({text_of(x, "match"), clip(name_of(opp), 16),
                    has_rating ? printf_string("%.0f", opp["rating"].get<double>()) : "", leg_score(x, "left"),
                    leg_score(x, "right"), text_of(x, "points"), text_of(x, "outcome") + (stale ? "~" : ""),
                    has_expected ? printf_string("%.2f", x["expected"].get<double>()) : "",
                    has_surprise ? signed_2(x["surprise"].get<double>()) : ""});
  }
  std::string out = "ladder facts (" + std::to_string(facts.size()) +
                    ", newest first; LEFT, RIGHT: its score playing on that side):\n";
  out += format_table({{"MATCH", true},
                       {"OPPONENT", false},
                       {"RATING", true},
                       {"LEFT", true},
                       {"RIGHT", true},
                       {"PTS", true},
                       {"RESULT", false},
                       {"EXPECTED", true},
                       {"SURPRISE", true}},
                      rows);
  if (any_stale) out += "~ from an older engine version: it will be replayed\n";

  if (const auto& wins = array_at(f, "best_wins"); !wins.empty()) {
    out += "best wins (over the highest-rated):\n";
    for (const auto& x : wins) out += fact_line(x, "beat");
  }
  if (const auto& losses = array_at(f, "worst_losses"); !losses.empty()) {
    out += "worst losses (to the lowest-rated):\n";
    for (const auto& x : losses) out += fact_line(x, "lost to");
  }

  const auto& history = array_at(f, "history");
  if (!history.empty()) {
    std::vector<double> ratings;
    for (const auto& h : history) ratings.push_back(number(h, "rating"));
    const auto lo = std::min_element(ratings.begin(), ratings.end()) - ratings.begin();
    const auto hi = std::max_element(ratings.begin(), ratings.end()) - ratings.begin();
    const json& first = history.front();
    const json& last = history.back();
    out += "rating history (after each of its " + std::to_string(history.size()) + " facts, oldest first):\n";
    out += "  " + sparkline(ratings) + "\n";
    out += "  from " + printf_string("%.1f", number(first, "rating")) + " ± " +
           printf_string("%.1f", number(first, "uncertainty")) + " to " +
           printf_string("%.1f", number(last, "rating")) + " ± " + printf_string("%.1f", number(last, "uncertainty")) +
           "\n";
    out += "  lowest " + printf_string("%.1f", ratings[lo]) + " (after match " + text_of(history[lo], "match") +
           "), highest " + printf_string("%.1f", ratings[hi]) + " (after match " + text_of(history[hi], "match") +
           ")\n";
  }
  return out;
}

}  // namespace soda::cli
