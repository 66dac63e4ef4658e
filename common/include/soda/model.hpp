// A SodaConstructor creature as loaded from its XML: masses, springs, muscles,
// the model-wide physics parameters, and everything else the file carries so
// that export round-trips exactly.
//
// Invariants (established by load_model, relied on by the engine):
// - masses are sorted by ascending id; springs and muscles likewise;
// - spring and muscle ends are indices into `masses`, never equal to each other;
// - every number is finite and within the documented limits (limits.hpp).
// Units are SodaConstructor pixels and frames; y points up, the ground is y = 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace soda {

struct mass {
  int id = 0;  // the n of "Mass#n"
  double x = 0, y = 0;
  double vx = 0, vy = 0;  // initial velocity (the 2008 engine uses it)
  bool operator==(const mass&) const = default;
};

struct spring {
  int id = 0;
  int a = 0, b = 0;  // indices into model::masses
  double rest_length = 0;
  bool operator==(const spring&) const = default;
};

struct muscle {
  int id = 0;
  int a = 0, b = 0;
  double rest_length = 0;
  double amplitude = 0;  // per-muscle amplitude
  double phase = 0;      // per-muscle phase, in cycles
  bool operator==(const muscle&) const = default;
};

// A fixed point. SodaSumo ignores nodes, but they are kept for export.
struct fixed_node {
  int id = 0;
  double x = 0, y = 0;
  bool operator==(const fixed_node&) const = default;
};

struct wave {
  double amplitude = 0;
  double phase = 0;  // cycles
  double speed = 0;  // cycles per frame
  std::string direction = "forward";  // kept, unused by physics
  bool operator==(const wave&) const = default;
};

struct model {
  std::string name;
  std::string comment;
  double friction = 0;
  double gravity = 0;
  double springyness = 0;  // the spring constant k, one for the whole model
  wave wave_;
  std::vector<mass> masses;
  std::vector<spring> springs;
  std::vector<muscle> muscles;
  std::vector<fixed_node> nodes;

  // Carried for round-tripping; the physics ignores them.
  bool auto_reverse = true;
  int gravity_direction = 1;
  int width = 0, height = 0;
  double surface_friction = 0.1;
  double surface_reflection = -0.75;

  bool operator==(const model&) const = default;
};

struct bounds {
  double min_x, max_x, min_y, max_y;
};

// Box of the masses' positions; all zero for a model without masses.
bounds model_bounds(const model& m);

}  // namespace soda
