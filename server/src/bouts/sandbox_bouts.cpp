#include "bouts/sandbox_bouts.hpp"

#include "soda/replay.hpp"

namespace soda::server::bouts {
namespace {

double centroid_x(std::span<const double> x) {
  double sum = 0;
  for (const double v : x) sum += v;
  return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}

// Checks the cancel flag every frame, forwards to an optional recorder, and
// follows the left model's centroid (placed, then after each frame).
class sandbox_sink : public soda::frame_sink {
 public:
  sandbox_sink(const std::atomic<bool>& cancel, soda::frame_sink* inner)
      : cancel_(cancel), inner_(inner) {}
  void begin(const soda::bout_setup& s) override {
    start_x_ = last_x_ = centroid_x(s.left_start.x);
    if (inner_) inner_->begin(s);
  }
  void frame(const soda::frame_view& v) override {
    if (cancel_.load(std::memory_order_relaxed)) throw sandbox_cancelled{};
    last_x_ = centroid_x(v.left.x);
    if (inner_) inner_->frame(v);
  }
  void end(const soda::bout_result& r) override {
    if (inner_) inner_->end(r);
  }
  double left_distance() const { return last_x_ - start_x_; }

 private:
  const std::atomic<bool>& cancel_;
  soda::frame_sink* inner_;
  double start_x_ = 0, last_x_ = 0;
};

soda::bout_settings settings_of(soda::ruleset rules, int seconds, soda::direction left,
                                soda::direction right, int left_natural, int right_natural) {
  soda::bout_settings s;
  s.rules = rules;
  s.seconds = seconds;
  s.left = left;
  s.right = right;
  s.left_natural = left_natural;
  s.right_natural = right_natural;
  return s;
}

}  // namespace

const soda::model& nobody() {
  static const soda::model empty{};
  return empty;
}

sandbox_model with_natural_direction(std::shared_ptr<const soda::model> m) {
  const int natural = soda::natural_direction(*m);
  return {std::move(m), natural};
}

soda::bout_settings preview_bout_settings(const sandbox_model& subject, const sandbox_model* opponent,
                                          const preview_settings& s) {
  using soda::direction;
  const auto left = s.left.value_or(opponent ? direction::automatic : direction::as_saved);
  const auto right = s.right.value_or(opponent ? direction::automatic : direction::as_saved);
  return settings_of(s.rules, s.seconds, left, right, subject.natural_direction,
                     opponent ? opponent->natural_direction : 1);
}

double solo_distance(const soda::model& m, soda::ruleset rules, int seconds,
                     const std::atomic<bool>& cancel) {
  using soda::direction;
  sandbox_sink sink(cancel, nullptr);
  soda::run_bout(m, nobody(), settings_of(rules, seconds, direction::as_saved, direction::as_saved, 1, 1),
                 &sink);
  return sink.left_distance();
}

preview_output play_preview(const sandbox_model& subject, const sandbox_model* opponent,
                            const preview_settings& s, const std::atomic<bool>& cancel) {
  soda::replay_recorder recorder;
  sandbox_sink sink(cancel, &recorder);
  preview_output out;
  out.natural_direction = subject.natural_direction;
  out.result = soda::run_bout(*subject.model, opponent ? *opponent->model : nobody(),
                              preview_bout_settings(subject, opponent, s), &sink);
  // Alone and as saved, the preview is the solo run: no second run needed.
  const bool solo = !opponent && !out.result.left.inverted && !out.result.left.mirrored;
  out.distance = solo ? sink.left_distance() : solo_distance(*subject.model, s.rules, s.seconds, cancel);
  out.replay = recorder.bytes();
  return out;
}

std::vector<candidate_evaluation> evaluate(std::span<const sandbox_model> candidates,
                                           std::span<const evaluation_opponent> opponents,
                                           const evaluation_settings& s,
                                           const std::atomic<bool>& cancel) {
  using soda::direction;
  std::vector<candidate_evaluation> out;
  out.reserve(candidates.size());
  for (const auto& c : candidates) {
    candidate_evaluation e;
    for (const auto& o : opponents) {
      evaluation_match m;
      m.opponent = o.id;
      sandbox_sink first(cancel, nullptr), second(cancel, nullptr);
      m.legs[0] = soda::run_bout(*c.model, *o.model.model,
                                 settings_of(s.rules, s.seconds, direction::automatic, direction::automatic,
                                             c.natural_direction, o.model.natural_direction),
                                 &first);
      m.legs[1] = soda::run_bout(*o.model.model, *c.model,
                                 settings_of(s.rules, s.seconds, direction::automatic, direction::automatic,
                                             o.model.natural_direction, c.natural_direction),
                                 &second);
      m.points = m.legs[0].score - m.legs[1].score;
      e.points += m.points;
      e.matches.push_back(std::move(m));
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace soda::server::bouts
