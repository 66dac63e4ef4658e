// A uniform grid over axis-aligned boxes, built by each pair_cache rebuild,
// for finding the boxes near a query. Answers are supersets: every box that
// overlaps the query region is listed (plus some that only share a cell).
// Order of the answer is unspecified; callers sort it.
//
// Cells are about the boxes' mean size and at least `min_cell` wide; a scene
// wider than max_cells cells per axis gets wider cells, so memory is bounded.
#pragma once

#include <cstdint>
#include <vector>

namespace soda {

struct aabb {
  double min_x, max_x, min_y, max_y;
};

class box_grid {
 public:
  // Indexes boxes[i] for every i with include[i] (all when `include` is empty).
  void build(const std::vector<aabb>& boxes, const std::vector<char>& include, double min_cell = 24.0);

  // Boxes sharing a cell with the region (appended to `out`, each once).
  void query(const aabb& region, std::vector<std::uint32_t>& out);
  // Boxes sharing a cell with rows min_y..max_y at or right of column(min_x).
  void query_right_of(double min_x, double min_y, double max_y, std::vector<std::uint32_t>& out);

  bool empty() const { return count_ == 0; }

 private:
  static constexpr int max_cells = 64;
  int column(double x) const;
  int row(double y) const;
  void collect(int c0, int c1, int r0, int r1, std::vector<std::uint32_t>& out);

  double x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;  // extent of the indexed boxes
  double cell_ = 1, inv_cell_ = 1;
  int cols_ = 0, rows_ = 0;
  std::size_t count_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell c holds items_[start_[c] .. start_[c+1])
  std::vector<std::uint32_t> items_;
  struct cell_range {
    int c0, c1, r0, r1;
  };
  std::vector<cell_range> ranges_;
  std::vector<std::uint32_t> fill_;
  std::vector<std::uint32_t> stamp_;  // per box: the query that last returned it
  std::uint32_t query_id_ = 0;        // never reset, so stamps stay valid across builds
};

}  // namespace soda
