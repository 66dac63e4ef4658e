// The variation operators (variation.hpp). Each edit works on a copy of the
// parent and is checked by exporting and reloading it; a refused draw is
// retried with the rng's next numbers, so the outcome depends only on the
// parent, the operator and the rng's state.
#include "soda/variation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "soda/model_xml.hpp"

namespace soda {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

constexpr std::array<std::string_view, variation_count> names = {
    "muscle_amplitude", "muscle_phase", "rest_length", "world_wave",   "add_mass",  "remove_mass",
    "add_spring",       "remove_spring", "add_muscle", "remove_muscle", "crossover",
};

// Muscle and wave amplitudes stay where the real models have them: a muscle
// whose length swings by more than its rest length folds through itself.
constexpr double max_muscle_amplitude = 1;
constexpr double max_wave_amplitude = 1;
constexpr double min_rest_length = 1;
constexpr std::size_t min_masses = 2;
constexpr std::size_t links_per_new_mass = 2;
constexpr std::size_t links_across_cut = 3;

double distance(const mass& a, const mass& b) { return std::hypot(a.x - b.x, a.y - b.y); }

int next_id(const auto& items) { return items.empty() ? 1 : items.back().id + 1; }

bool linked(const model& m, int a, int b) {
  auto joins = [&](const auto& l) { return (l.a == a && l.b == b) || (l.a == b && l.b == a); };
  return std::any_of(m.springs.begin(), m.springs.end(), joins) ||
         std::any_of(m.muscles.begin(), m.muscles.end(), joins);
}

// A typical link length, to scale new masses' offsets: the median rest length.
double typical_length(const model& m) {
  std::vector<double> r;
  for (const auto& s : m.springs) r.push_back(s.rest_length);
  for (const auto& u : m.muscles) r.push_back(u.rest_length);
  if (r.empty()) return 20;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return std::max(r[r.size() / 2], min_rest_length);
}

// Two distinct masses with no link between them, or nullopt after a few tries.
std::optional<std::pair<int, int>> unlinked_pair(const model& m, rng& r) {
  if (m.masses.size() < 2) return std::nullopt;
  for (int i = 0; i < 32; ++i) {
    const int a = static_cast<int>(r.below(m.masses.size()));
    const int b = static_cast<int>(r.below(m.masses.size()));
    if (a != b && !linked(m, a, b) && distance(m.masses[a], m.masses[b]) >= min_rest_length) return std::pair{a, b};
  }
  return std::nullopt;
}

void remove_mass_at(model& m, int index) {
  m.masses.erase(m.masses.begin() + index);
  auto fix = [index](auto& links) {
    std::erase_if(links, [index](const auto& l) { return l.a == index || l.b == index; });
    for (auto& l : links) {
      if (l.a > index) --l.a;
      if (l.b > index) --l.b;
    }
  };
  fix(m.springs);
  fix(m.muscles);
}

// The edit itself, on `m`; an error sentence when it does not apply.
std::optional<std::string> edit(model& m, variation op, rng& r, const variation_settings& s) {
  const double sigma = s.parameter_sigma;
  switch (op) {
    case variation::muscle_amplitude: {
      if (m.muscles.empty()) return "the model has no muscles";
      auto& u = m.muscles[r.below(m.muscles.size())];
      u.amplitude = std::clamp(u.amplitude + sigma * r.normal(), -max_muscle_amplitude, max_muscle_amplitude);
      return std::nullopt;
    }
    case variation::muscle_phase: {
      if (m.muscles.empty()) return "the model has no muscles";
      auto& u = m.muscles[r.below(m.muscles.size())];
      u.phase += sigma * r.normal();
      return std::nullopt;
    }
    case variation::rest_length: {
      const std::size_t links = m.springs.size() + m.muscles.size();
      if (links == 0) return "the model has no springs or muscles";
      const std::size_t i = r.below(links);
      double& rest = i < m.springs.size() ? m.springs[i].rest_length : m.muscles[i - m.springs.size()].rest_length;
      rest *= 1 + sigma * r.normal();
      if (rest < min_rest_length) return "the rest length fell below " + std::to_string(min_rest_length);
      return std::nullopt;
    }
    case variation::world_wave: {
      switch (r.below(3)) {
        case 0:
          m.wave_.amplitude = std::clamp(m.wave_.amplitude + sigma * r.normal(), 0.0, max_wave_amplitude);
          break;
        case 1:
          m.wave_.phase += sigma * r.normal();
          break;
        default:
          m.wave_.speed *= 1 + sigma * r.normal();
          break;
      }
      return std::nullopt;
    }
    case variation::add_mass: {
      if (m.masses.empty()) return "the model has no masses";
      const mass& near = m.masses[r.below(m.masses.size())];
      const double reach = typical_length(m);
      mass added{next_id(m.masses), near.x + reach * r.uniform(-1, 1), std::max(0.0, near.y + reach * r.uniform(-1, 1)),
                 0, 0};
      // Tie it to its nearest masses, so it is part of the body.
      std::vector<std::pair<double, int>> by_distance;
      for (std::size_t i = 0; i < m.masses.size(); ++i)
        by_distance.emplace_back(distance(added, m.masses[i]), static_cast<int>(i));
      std::sort(by_distance.begin(), by_distance.end());
      const int index = static_cast<int>(m.masses.size());
      m.masses.push_back(added);
      for (std::size_t k = 0; k < std::min(links_per_new_mass, by_distance.size()); ++k) {
        if (by_distance[k].first < min_rest_length) return "the new mass lies on an existing one";
        m.springs.push_back({next_id(m.springs), by_distance[k].second, index, by_distance[k].first});
      }
      return std::nullopt;
    }
    case variation::remove_mass: {
      if (m.masses.size() <= min_masses) return "the model has " + std::to_string(min_masses) + " masses or fewer";
      remove_mass_at(m, static_cast<int>(r.below(m.masses.size())));
      return std::nullopt;
    }
    case variation::add_spring:
    case variation::add_muscle: {
      const auto ends = unlinked_pair(m, r);
      if (!ends) return "no two unlinked masses were found";
      const double rest = distance(m.masses[ends->first], m.masses[ends->second]);
      if (op == variation::add_spring)
        m.springs.push_back({next_id(m.springs), ends->first, ends->second, rest});
      else
        m.muscles.push_back({next_id(m.muscles), ends->first, ends->second, rest, r.uniform(0.2, max_muscle_amplitude),
                             r.uniform()});
      return std::nullopt;
    }
    case variation::remove_spring: {
      if (m.springs.empty()) return "the model has no springs";
      m.springs.erase(m.springs.begin() + static_cast<std::ptrdiff_t>(r.below(m.springs.size())));
      return std::nullopt;
    }
    case variation::remove_muscle: {
      if (m.muscles.empty()) return "the model has no muscles";
      m.muscles.erase(m.muscles.begin() + static_cast<std::ptrdiff_t>(r.below(m.muscles.size())));
      return std::nullopt;
    }
    case variation::crossover:
      return "crossover needs two parents";
  }
  return "unknown operator";
}

// The indices of `m`'s masses on one side of a cut between two of its
// distinct x positions (the whole model when it has one x).
std::vector<int> cut_side(const model& m, rng& r, bool left) {
  std::vector<double> xs;
  for (const auto& p : m.masses) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<int> kept;
  if (xs.size() < 2) {
    for (std::size_t i = 0; i < m.masses.size(); ++i) kept.push_back(static_cast<int>(i));
    return kept;
  }
  const std::size_t k = 1 + r.below(xs.size() - 1);
  const double cut = (xs[k - 1] + xs[k]) / 2;
  for (std::size_t i = 0; i < m.masses.size(); ++i)
    if ((m.masses[i].x < cut) == left) kept.push_back(static_cast<int>(i));
  return kept;
}

// Appends the masses `kept` of `from` (shifted by dx) and the links among
// them to `to`, with fresh ids after `to`'s.
void append_part(model& to, const model& from, const std::vector<int>& kept, double dx) {
  std::vector<int> index(from.masses.size(), -1);
  int id = next_id(to.masses);
  for (const int i : kept) {
    index[i] = static_cast<int>(to.masses.size());
    mass p = from.masses[i];
    p.id = id++;
    p.x += dx;
    to.masses.push_back(p);
  }
  auto copy = [&index](auto& dst, const auto& src) {
    int next = dst.empty() ? 1 : dst.back().id + 1;
    for (auto l : src) {
      if (index[l.a] < 0 || index[l.b] < 0) continue;
      l.id = next++;
      l.a = index[l.a];
      l.b = index[l.b];
      dst.push_back(l);
    }
  };
  copy(to.springs, from.springs);
  copy(to.muscles, from.muscles);
}

std::optional<std::string> cross(model& child, const model& a, const model& b, rng& r) {
  const std::vector<int> left = cut_side(a, r, true);
  const std::vector<int> right = cut_side(b, r, false);
  double a_edge = -std::numeric_limits<double>::infinity(), b_edge = std::numeric_limits<double>::infinity();
  for (const int i : left) a_edge = std::max(a_edge, a.masses[i].x);
  for (const int i : right) b_edge = std::min(b_edge, b.masses[i].x);
  const double gap = (typical_length(a) + typical_length(b)) / 2;

  const model& world = r.chance(0.5) ? a : b;
  child = model{};
  child.name = a.name;
  child.friction = world.friction;
  child.gravity = world.gravity;
  child.springyness = world.springyness;
  child.wave_ = world.wave_;
  child.auto_reverse = a.auto_reverse;
  child.gravity_direction = a.gravity_direction;
  child.width = a.width;
  child.height = a.height;
  child.surface_friction = a.surface_friction;
  child.surface_reflection = a.surface_reflection;
  append_part(child, a, left, 0);
  const int split = static_cast<int>(child.masses.size());
  append_part(child, b, right, a_edge + gap - b_edge);

  // Tie the halves by springs between their closest masses across the cut.
  std::vector<std::pair<double, std::pair<int, int>>> across;
  for (int i = 0; i < split; ++i)
    for (int j = split; j < static_cast<int>(child.masses.size()); ++j)
      across.push_back({distance(child.masses[i], child.masses[j]), {i, j}});
  std::sort(across.begin(), across.end());
  for (std::size_t k = 0; k < std::min(links_across_cut, across.size()); ++k) {
    if (across[k].first < min_rest_length) return "two masses meet at the cut";
    child.springs.push_back({next_id(child.springs), across[k].second.first, across[k].second.second, across[k].first});
  }
  return std::nullopt;
}

template <class Edit>
variation_outcome attempt(const model& parent, variation op, const variation_settings& s, Edit&& make) {
  variation_outcome out;
  out.op = op;
  for (out.attempts = 1; out.attempts <= s.max_attempts; ++out.attempts) {
    model child = parent;
    std::optional<std::string> why = make(child);
    if (!why) why = normalize_child(child, s.limits);
    if (!why) {
      out.child = std::move(child);
      out.failure.clear();
      return out;
    }
    out.failure = *why;
  }
  out.attempts = s.max_attempts;
  out.child = parent;
  out.failure = std::string(to_string(op)) + " found no valid child in " + std::to_string(s.max_attempts) +
                " attempts; the last: " + out.failure;
  return out;
}

bool applicable(const model& m, variation op) {
  switch (op) {
    case variation::muscle_amplitude:
    case variation::muscle_phase:
    case variation::remove_muscle:
      return !m.muscles.empty();
    case variation::rest_length:
      return !m.springs.empty() || !m.muscles.empty();
    case variation::remove_spring:
      return !m.springs.empty();
    case variation::remove_mass:
      return m.masses.size() > min_masses;
    case variation::add_spring:
    case variation::add_muscle:
      return m.masses.size() >= 2;
    case variation::crossover:
      return false;
    default:
      return true;
  }
}

}  // namespace

rng::rng(std::uint64_t seed) {
  for (auto& w : s_) w = splitmix64(seed);
}

std::uint64_t rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::size_t rng::below(std::size_t n) {
  // Rejection of the top partial range keeps every value equally likely.
  const std::uint64_t bound = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  std::uint64_t v;
  do v = next();
  while (v >= limit);
  return static_cast<std::size_t>(v % bound);
}

double rng::normal() {
  double sum = 0;
  for (int i = 0; i < 12; ++i) sum += uniform();
  return sum - 6;
}

rng rng::split(std::uint64_t salt) { return rng(next() ^ (salt * 0x9e3779b97f4a7c15ULL)); }

std::string_view to_string(variation v) { return names[static_cast<std::size_t>(v)]; }

std::optional<variation> parse_variation(std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<variation>(i);
  return std::nullopt;
}

std::optional<std::string> normalize_child(model& m, const model_limits& limits) {
  auto loaded = load_model(export_model(m), limits);
  if (!loaded) return loaded.error().to_string();
  loaded->name = m.name;
  m = std::move(*loaded);
  return std::nullopt;
}

variation_outcome mutate(const model& parent, variation op, rng& r, const variation_settings& s) {
  if (op == variation::crossover) {
    variation_outcome out;
    out.op = op;
    out.child = parent;
    out.failure = "crossover needs two parents";
    return out;
  }
  return attempt(parent, op, s, [&](model& child) { return edit(child, op, r, s); });
}

variation_outcome mutate(const model& parent, rng& r, const variation_settings& s) {
  double total = 0;
  for (std::size_t i = 0; i < variation_count; ++i)
    if (applicable(parent, static_cast<variation>(i))) total += s.weights[i];
  if (total <= 0) return mutate(parent, variation::world_wave, r, s);
  double pick = r.uniform() * total;
  variation op = variation::world_wave;
  for (std::size_t i = 0; i < variation_count; ++i) {
    const auto v = static_cast<variation>(i);
    if (!applicable(parent, v) || s.weights[i] <= 0) continue;
    op = v;
    if ((pick -= s.weights[i]) < 0) break;
  }
  return mutate(parent, op, r, s);
}

variation_outcome crossover(const model& a, const model& b, rng& r, const variation_settings& s) {
  return attempt(a, variation::crossover, s, [&](model& child) { return cross(child, a, b, r); });
}

}  // namespace soda
