#include "json_views.hpp"

#include <string>

namespace soda::server {
namespace {

// An enum as the API spells it (nlohmann would print its number).
template <class E>
std::string word(E e) {
  using soda::to_string;
  using storage::to_string;
  return std::string(to_string(e));
}

template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json account_json(const storage::account& a) {
  return {{"id", a.id}, {"name", a.name}, {"created", a.created}};
}

nlohmann::json model_json(const storage::model_record& m, std::optional<int> rank) {
  return {{"id", m.id},
          {"name", m.name},
          {"owner", {{"id", m.owner_id}, {"name", m.owner_name}}},
          {"masses", m.masses},
          {"springs", m.springs},
          {"muscles", m.muscles},
          {"hash", m.hash},
          {"created", m.created},
          {"retired", m.retired.has_value()},
          {"retired_at", or_null(m.retired)},
          {"rating", m.rating.rating},
          {"deviation", m.rating.deviation},
          {"uncertainty", m.rating.deviation},
          {"volatility", m.rating.volatility},
          {"matches", m.matches},
          {"facts", m.matches},
          {"wins", m.wins},
          {"draws", m.draws},
          {"losses", m.losses},
          {"placement_remaining", m.placement_remaining},
          {"rank", or_null(rank)},
          {"parent_id", or_null(m.parent_id)}};
}

nlohmann::json family_json(const storage::model_family& f) {
  auto link = [](const storage::model_link& l) { return nlohmann::json{{"id", l.id}, {"name", l.name}}; };
  nlohmann::json children = nlohmann::json::array();
  for (const auto& c : f.children) children.push_back(link(c));
  return {{"parent", f.parent ? link(*f.parent) : nlohmann::json(nullptr)},
          {"children", std::move(children)}};
}

nlohmann::json bout_json(const storage::bout_record& b) {
  nlohmann::json result = nullptr;
  if (b.result) {
    const auto& r = *b.result;
    nlohmann::json contact = nullptr;
    if (r.contact_frame) contact = {{"frame", *r.contact_frame}, {"x", r.contact_x.value_or(0)}};
    result = {{"score", r.score},
              {"winner", word(r.winner)},
              {"frames", r.frames},
              {"contact", contact},
              {"trajectory_hash", r.trajectory_hash},
              {"left",
               {{"flipped", r.left_inverted || r.left_mirrored},
                {"inverted", r.left_inverted},
                {"mirrored", r.left_mirrored}}},
              {"right",
               {{"flipped", r.right_inverted || r.right_mirrored},
                {"inverted", r.right_inverted},
                {"mirrored", r.right_mirrored}}},
              {"tunnelled", r.tunnelled}};
  }
  return {{"id", b.id},
          {"kind", word(b.spec.kind)},
          {"match", or_null(b.match_id)},
          {"leg", or_null(b.leg)},
          {"status", word(b.status)},
          {"live", b.spec.live},
          {"left", {{"id", b.spec.left_id}, {"name", b.left_name}}},
          {"right", {{"id", b.spec.right_id}, {"name", b.right_name}}},
          {"ruleset", word(b.spec.ruleset)},
          {"seconds", b.spec.seconds},
          {"directions", {{"left", word(b.spec.left_dir)}, {"right", word(b.spec.right_dir)}}},
          {"created", b.created},
          {"started", or_null(b.started)},
          {"finished", or_null(b.finished)},
          {"engine_version", or_null(b.engine_version)},
          {"result", result},
          {"error", or_null(b.error)}};
}

nlohmann::json match_json(const storage::match_record& m, storage::row_id perspective) {
  const bool is_a = m.a_id == perspective;
  const auto outcome = m.outcome ? (is_a ? *m.outcome : 1 - *m.outcome) : -1.0;
  return {{"id", m.id},
          {"kind", word(m.kind)},
          {"opponent", is_a ? m.b_id : m.a_id},
          {"result", outcome == 1 ? "win" : outcome == 0.5 ? "draw" : outcome == 0 ? "loss" : "none"},
          {"points", m.a_points ? nlohmann::json(is_a ? *m.a_points : -*m.a_points) : nullptr},
          {"rating_before", or_null(is_a ? m.a_rating_before : m.b_rating_before)},
          {"rating_after", or_null(is_a ? m.a_rating_after : m.b_rating_after)},
          {"deviation_after", or_null(is_a ? m.a_deviation_after : m.b_deviation_after)},
          {"finished", or_null(m.finished)}};
}

nlohmann::json ladder_entry_json(const storage::ladder_row& r, int rank) {
  return {{"rank", rank},
          {"model",
           {{"id", r.model_id}, {"name", r.name}, {"owner", {{"id", r.owner_id}, {"name", r.owner_name}}}}},
          {"rating", r.rating.rating},
          {"uncertainty", r.rating.deviation},
          {"facts", r.matches},
          {"wins", r.wins},
          {"draws", r.draws},
          {"losses", r.losses},
          {"provisional", r.provisional},
          {"stale_facts", r.stale_facts},
          {"deviation", r.rating.deviation},  // aliases kept for older clients
          {"matches", r.matches}};
}

}  // namespace soda::server
