// The first contact point: the captured x of the mass in the first hit of the
// bout (left masses are tested before right ones). Set once, never moved.
#pragma once

#include <optional>

#include "soda/bout.hpp"

namespace soda::classic {

class first_contact_tracker {
 public:
  void on_hit(int frame, double mass_x) {
    if (!contact_) contact_ = first_contact{frame, mass_x};
  }
  const std::optional<first_contact>& contact() const { return contact_; }
  double x_or_zero() const { return contact_ ? contact_->x : 0.0; }

 private:
  std::optional<first_contact> contact_;
};

}  // namespace soda::classic
