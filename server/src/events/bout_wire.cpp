#include "events/bout_wire.hpp"

#include <string>

#include "storage/kinds.hpp"

namespace soda::server::events {
namespace {

using nlohmann::json;

json optional_json(const auto& v) { return v ? json(*v) : json(nullptr); }

// Reads one field; false (and the record is refused) when it is missing or
// of another type. A null reads as nothing for an optional.
struct reader {
  const json& j;
  bool ok = true;

  template <class T>
  T get(const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !matches<T>(*it)) {
      ok = false;
      return T{};
    }
    return it->template get<T>();
  }
  template <class T>
  std::optional<T> get_optional(const char* key) {
    const auto it = j.find(key);
    if (it == j.end()) {
      ok = false;
      return std::nullopt;
    }
    if (it->is_null()) return std::nullopt;
    if (!matches<T>(*it)) {
      ok = false;
      return std::nullopt;
    }
    return it->template get<T>();
  }
  template <class E>
  E get_enum(const char* key, std::optional<E> (*parse)(std::string_view)) {
    const auto text = get<std::string>(key);
    const auto parsed = parse(text);
    if (!parsed) ok = false;
    return parsed.value_or(E{});
  }

  template <class T>
  static bool matches(const json& v) {
    if constexpr (std::is_same_v<T, bool>) {
      return v.is_boolean();
    } else if constexpr (std::is_integral_v<T>) {
      return v.is_number_integer();
    } else if constexpr (std::is_floating_point_v<T>) {
      return v.is_number();
    } else {
      return v.is_string();
    }
  }
};

}  // namespace

json bout_to_wire(const storage::bout_record& b) {
  json spec{{"kind", storage::to_string(b.spec.kind)},
            {"left_id", b.spec.left_id},
            {"right_id", b.spec.right_id},
            {"ruleset", soda::to_string(b.spec.ruleset)},
            {"seconds", b.spec.seconds},
            {"left_dir", soda::to_string(b.spec.left_dir)},
            {"right_dir", soda::to_string(b.spec.right_dir)},
            {"requested_by", optional_json(b.spec.requested_by)},
            {"live", b.spec.live}};
  json result = nullptr;
  if (b.result) {
    const auto& r = *b.result;
    result = {{"score", r.score},
              {"winner", soda::to_string(r.winner)},
              {"frames", r.frames},
              {"contact_frame", optional_json(r.contact_frame)},
              {"contact_x", optional_json(r.contact_x)},
              {"trajectory_hash", r.trajectory_hash},
              {"left_inverted", r.left_inverted},
              {"left_mirrored", r.left_mirrored},
              {"right_inverted", r.right_inverted},
              {"right_mirrored", r.right_mirrored},
              {"tunnelled", r.tunnelled}};
  }
  return {{"id", b.id},
          {"spec", std::move(spec)},
          {"match_id", optional_json(b.match_id)},
          {"leg", optional_json(b.leg)},
          {"priority", b.priority},
          {"left_name", b.left_name},
          {"right_name", b.right_name},
          {"status", storage::to_string(b.status)},
          {"attempts", b.attempts},
          {"created", b.created},
          {"started", optional_json(b.started)},
          {"finished", optional_json(b.finished)},
          {"engine_version", optional_json(b.engine_version)},
          {"result", std::move(result)},
          {"error", optional_json(b.error)},
          {"broadcast_start", optional_json(b.broadcast_start)}};
}

std::optional<storage::bout_record> bout_from_wire(const json& j) {
  if (!j.is_object() || !j.contains("spec") || !j["spec"].is_object() || !j.contains("result")) return std::nullopt;
  storage::bout_record b;
  reader top{j};
  reader spec{j["spec"]};
  b.id = top.get<storage::row_id>("id");
  b.spec.kind = spec.get_enum("kind", &storage::parse_bout_kind);
  b.spec.left_id = spec.get<storage::row_id>("left_id");
  b.spec.right_id = spec.get<storage::row_id>("right_id");
  b.spec.ruleset = spec.get_enum("ruleset", &soda::parse_ruleset);
  b.spec.seconds = spec.get<int>("seconds");
  b.spec.left_dir = spec.get_enum("left_dir", &soda::parse_direction);
  b.spec.right_dir = spec.get_enum("right_dir", &soda::parse_direction);
  b.spec.requested_by = spec.get_optional<storage::row_id>("requested_by");
  b.spec.live = spec.get<bool>("live");
  b.match_id = top.get_optional<storage::row_id>("match_id");
  b.leg = top.get_optional<int>("leg");
  b.priority = top.get<int>("priority");
  b.left_name = top.get<std::string>("left_name");
  b.right_name = top.get<std::string>("right_name");
  b.status = top.get_enum("status", &storage::parse_bout_status);
  b.attempts = top.get<int>("attempts");
  b.created = top.get<std::string>("created");
  b.started = top.get_optional<std::string>("started");
  b.finished = top.get_optional<std::string>("finished");
  b.engine_version = top.get_optional<std::string>("engine_version");
  b.error = top.get_optional<std::string>("error");
  b.broadcast_start = top.get_optional<std::string>("broadcast_start");
  bool result_ok = true;
  if (const auto& r = j["result"]; r.is_object()) {
    reader in{r};
    storage::stored_result s;
    s.score = in.get<int>("score");
    s.winner = in.get_enum("winner", &storage::parse_winner);
    s.frames = in.get<int>("frames");
    s.contact_frame = in.get_optional<int>("contact_frame");
    s.contact_x = in.get_optional<double>("contact_x");
    s.trajectory_hash = in.get<std::string>("trajectory_hash");
    s.left_inverted = in.get<bool>("left_inverted");
    s.left_mirrored = in.get<bool>("left_mirrored");
    s.right_inverted = in.get<bool>("right_inverted");
    s.right_mirrored = in.get<bool>("right_mirrored");
    s.tunnelled = in.get<int>("tunnelled");
    result_ok = in.ok;
    b.result = s;
  } else if (!r.is_null()) {
    result_ok = false;
  }
  if (!top.ok || !spec.ok || !result_ok || b.id <= 0) return std::nullopt;
  return b;
}

}  // namespace soda::server::events
