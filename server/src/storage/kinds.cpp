#include "storage/kinds.hpp"

#include <array>
#include <utility>

#include <fmt/format.h>

#include "storage/sql/connection.hpp"

namespace soda::server::storage {
namespace {

template <class E, std::size_t N>
using names = std::array<std::pair<E, std::string_view>, N>;

constexpr names<bout_kind, 4> bout_kinds{{{bout_kind::challenge, "challenge"},
                                          {bout_kind::placement, "placement"},
                                          {bout_kind::ladder, "ladder"},
                                          {bout_kind::league, "league"}}};
constexpr names<bout_status, 4> bout_statuses{{{bout_status::queued, "queued"},
                                               {bout_status::running, "running"},
                                               {bout_status::done, "done"},
                                               {bout_status::failed, "failed"}}};
constexpr names<match_status, 3> match_statuses{
    {{match_status::pending, "pending"}, {match_status::done, "done"}, {match_status::voided, "void"}}};
constexpr names<pairing_status, 4> pairing_statuses{{{pairing_status::open, "open"},
                                                     {pairing_status::booked, "booked"},
                                                     {pairing_status::done, "done"},
                                                     {pairing_status::failed, "failed"}}};
constexpr names<league_status, 4> league_statuses{{{league_status::open, "open"},
                                                   {league_status::running, "running"},
                                                   {league_status::done, "done"},
                                                   {league_status::cancelled, "cancelled"}}};
constexpr names<recurrence, 3> recurrences{
    {{recurrence::none, "none"}, {recurrence::daily, "daily"}, {recurrence::weekly, "weekly"}}};

template <class E, std::size_t N>
std::string_view name_of(const names<E, N>& table, E e) {
  for (const auto& [value, name] : table) {
    if (value == e) return name;
  }
  return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const names<E, N>& table, std::string_view s) {
  for (const auto& [value, name] : table) {
    if (name == s) return value;
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(bout_kind k) { return name_of(bout_kinds, k); }
std::string_view to_string(bout_status s) { return name_of(bout_statuses, s); }
std::string_view to_string(match_status s) { return name_of(match_statuses, s); }
std::string_view to_string(pairing_status s) { return name_of(pairing_statuses, s); }
std::string_view to_string(league_status s) { return name_of(league_statuses, s); }
std::string_view to_string(recurrence r) { return name_of(recurrences, r); }

std::optional<bout_kind> parse_bout_kind(std::string_view s) { return value_of(bout_kinds, s); }
std::optional<bout_status> parse_bout_status(std::string_view s) { return value_of(bout_statuses, s); }
std::optional<match_status> parse_match_status(std::string_view s) { return value_of(match_statuses, s); }
std::optional<pairing_status> parse_pairing_status(std::string_view s) {
  return value_of(pairing_statuses, s);
}
std::optional<league_status> parse_league_status(std::string_view s) {
  return value_of(league_statuses, s);
}
std::optional<recurrence> parse_recurrence(std::string_view s) { return value_of(recurrences, s); }
std::optional<soda::winner> parse_winner(std::string_view s) {
  if (s == "left") return soda::winner::left;
  if (s == "right") return soda::winner::right;
  if (s == "draw") return soda::winner::draw;
  return std::nullopt;
}

template <class E>
E stored(std::optional<E> parsed, std::string_view column, std::string_view text) {
  if (!parsed) {
    throw sql::error(sql::error_kind::other, fmt::format("the stored {} '{}' is not understood", column, text));
  }
  return *parsed;
}

template bout_kind stored(std::optional<bout_kind>, std::string_view, std::string_view);
template bout_status stored(std::optional<bout_status>, std::string_view, std::string_view);
template match_status stored(std::optional<match_status>, std::string_view, std::string_view);
template pairing_status stored(std::optional<pairing_status>, std::string_view, std::string_view);
template league_status stored(std::optional<league_status>, std::string_view, std::string_view);
template recurrence stored(std::optional<recurrence>, std::string_view, std::string_view);
template soda::ruleset stored(std::optional<soda::ruleset>, std::string_view, std::string_view);
template soda::direction stored(std::optional<soda::direction>, std::string_view, std::string_view);
template soda::winner stored(std::optional<soda::winner>, std::string_view, std::string_view);

}  // namespace soda::server::storage
