// Solo trajectories under classic rules against the 2008 engine's own figures
// (../shared/reference/solo-2008.csv): centroid and box of every model at
// frames 1, 10, 100, 1000 and 3000, to 1e-9 relative. wheel is chaotic, so it
// is held to that only up to frame 100 (physics doc, section 10).
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "soda/classic/simulation.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

struct reference_row {
  std::string model;
  int frame;
  double values[6];  // centroid x, y, min x, max x, min y, max y
};

std::vector<reference_row> read_reference(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<reference_row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    reference_row r;
    std::string cell;
    std::getline(s, r.model, ',');
    std::getline(s, cell, ',');
    r.frame = std::stoi(cell);
    for (double& v : r.values) {
      std::getline(s, cell, ',');
      v = std::stod(cell);
    }
    rows.push_back(r);
  }
  return rows;
}

std::array<double, 6> measure(const classic::body& b) {
  double sx = 0, sy = 0;
  double x0 = b.x[0], x1 = b.x[0], y0 = b.y[0], y1 = b.y[0];
  for (std::size_t i = 0; i < b.size(); ++i) {
    sx += b.x[i];
    sy += b.y[i];
    x0 = std::min(x0, b.x[i]);
    x1 = std::max(x1, b.x[i]);
    y0 = std::min(y0, b.y[i]);
    y1 = std::max(y1, b.y[i]);
  }
  const double n = static_cast<double>(b.size());
  return {sx / n, sy / n, x0, x1, y0, y1};
}

TEST(ClassicReference, SoloTrajectoriesMatchThe2008Engine) {
  SODA_REQUIRE_SHARED_MODELS();
  const auto path = test::shared_reference_dir() / "solo-2008.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  std::map<std::string, std::vector<reference_row>> by_model;
  for (const auto& r : read_reference(path)) by_model[r.model].push_back(r);
  ASSERT_EQ(by_model.size(), 14u);

  const char* names[] = {"centroid_x", "centroid_y", "min_x", "max_x", "min_y", "max_y"};
  for (const auto& [name, rows] : by_model) {
    const model m = test::shared_model(name);
    classic::simulation sim(m, nullptr, 850, false, false, false);
    double worst = 0;
    for (const auto& row : rows) {
      while (sim.frame() < row.frame) sim.step();
      if (name == "wheel" && row.frame > 100) continue;
      const auto got = measure(sim.left());
      for (int k = 0; k < 6; ++k) {
        const double want = row.values[k];
        const double tolerance = 1e-9 * std::max(1.0, std::abs(want));
        EXPECT_NEAR(got[k], want, tolerance) << name << " frame " << row.frame << " " << names[k];
        worst = std::max(worst, std::abs(got[k] - want) / std::max(1.0, std::abs(want)));
      }
    }
    std::cout << "  " << name << ": largest relative difference " << worst << "\n";
  }
}

}  // namespace
}  // namespace soda
