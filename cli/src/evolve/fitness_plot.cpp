#include "evolve/fitness_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace soda::evolve {

namespace {

constexpr double width = 720, height = 400, left = 64, right = 150, top = 40, bottom = 48;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// A round step for about five grid lines over `span`.
double step_for(double span) {
  const double raw = span / 5;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

}  // namespace

std::string fitness_svg(const std::vector<plot_row>& rows, const std::string& title) {
  double lo = 0, hi = 1;
  int last = 1;
  for (const auto& r : rows) {
    lo = std::min({lo, r.best, r.median, r.champion_opponent_points});
    hi = std::max({hi, r.best, r.median, r.champion_opponent_points});
    last = std::max(last, r.generation);
  }
  const double step = step_for(hi - lo);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  const double pw = width - left - right, ph = height - top - bottom;
  auto x = [&](double g) { return left + pw * g / last; };
  auto y = [&](double v) { return top + ph * (hi - v) / (hi - lo); };

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
                  "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(left) + "\" y=\"24\" font-size=\"15\">" + escape(title) + "</text>\n";
  for (double v = lo; v <= hi + step / 2; v += step) {
    s += "<line x1=\"" + num(left) + "\" x2=\"" + num(left + pw) + "\" y1=\"" + num(y(v)) + "\" y2=\"" + num(y(v)) +
         "\" stroke=\"" + (std::abs(v) < step / 2 ? "#888" : "#ddd") + "\"/>\n";
    s += "<text x=\"" + num(left - 6) + "\" y=\"" + num(y(v) + 4) + "\" text-anchor=\"end\">" + num(v) + "</text>\n";
  }
  const int gstep = std::max(1, static_cast<int>(step_for(last)));
  for (int g = 0; g <= last; g += gstep)
    s += "<text x=\"" + num(x(g)) + "\" y=\"" + num(top + ph + 16) + "\" text-anchor=\"middle\">" + std::to_string(g) +
         "</text>\n";
  s += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(height - 10) +
       "\" text-anchor=\"middle\">generation</text>\n";
  s += "<text transform=\"translate(16," + num(top + ph / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">match points</text>\n";

  struct series {
    const char* label;
    const char* colour;
    double plot_row::*field;
  };
  const series all[] = {{"best", "#c0392b", &plot_row::best},
                        {"median", "#2980b9", &plot_row::median},
                        {"champion vs opponents", "#27ae60", &plot_row::champion_opponent_points}};
  double legend_y = top + 10;
  for (const auto& se : all) {
    std::string points;
    for (const auto& r : rows) points += num(x(r.generation)) + "," + num(y(r.*se.field)) + " ";
    s += "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" + std::string(se.colour) + "\" points=\"" + points +
         "\"/>\n";
    s += "<line x1=\"" + num(width - right + 10) + "\" x2=\"" + num(width - right + 30) + "\" y1=\"" + num(legend_y) +
         "\" y2=\"" + num(legend_y) + "\" stroke-width=\"2\" stroke=\"" + se.colour + "\"/>\n";
    s += "<text x=\"" + num(width - right + 34) + "\" y=\"" + num(legend_y + 4) + "\">" + se.label + "</text>\n";
    legend_y += 18;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace soda::evolve
