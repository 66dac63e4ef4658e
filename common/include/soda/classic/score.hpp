// The SodaSumo score and draw rule: how far the left model's right edge and the
// right model's left edge ended up from the first contact point (0 if the models
// never touched), summed, divided by 20 and truncated towards zero. Positive:
// the left model wins; negative: the right one; zero: a draw.
#pragma once

namespace soda::classic {

inline int bout_score(double left_bound_right, double right_bound_left, double contact_x) {
  const double s = (((left_bound_right - contact_x) + right_bound_left) - contact_x) / 20;
  // Java's (int) saturates and maps NaN to 0; a C++ cast of those is undefined.
  if (!(s == s)) return 0;
  if (s >= 2147483647.0) return 2147483647;
  if (s <= -2147483648.0) return -2147483647 - 1;
  return static_cast<int>(s);
}

}  // namespace soda::classic
