// The SodaSumo score and draw rule: how far the left model's right edge and the
// right model's left edge ended up from the first contact point (0 if the models
// never touched), summed, divided by 20 and truncated towards zero. Positive:
// the left model wins; negative: the right one; zero: a draw.
#pragma once

namespace soda::classic {

// Java's (int): towards zero, saturating, NaN to 0 (a plain C++ cast of the
// last two is undefined).
inline int truncate_score(double s) {
  if (!(s == s)) return 0;
  if (s >= 2147483647.0) return 2147483647;
  if (s <= -2147483648.0) return -2147483647 - 1;
  return static_cast<int>(s);
}

inline int bout_score(double left_bound_right, double right_bound_left, double contact_x) {
  return truncate_score((((left_bound_right - contact_x) + right_bound_left) - contact_x) / 20);
}

}  // namespace soda::classic
