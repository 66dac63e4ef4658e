// The kinds and statuses the tables store as text, as enums. Parsed once
// where a row is read (a value no enum names is a damaged row: sql::error) and
// printed where a row is written or shown, with the same strings the API has
// always used (docs/openapi.yaml). Rule sets, directions and winners are the
// engine's own types (soda/ruleset.hpp, soda/bout.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "soda/bout.hpp"
#include "soda/ruleset.hpp"

namespace soda::server::storage {

enum class bout_kind { challenge, placement, ladder, league };
enum class bout_status { queued, running, done, failed };
enum class match_status { pending, done, voided };  // stored "void"
enum class pairing_status { open, booked, done, failed };
enum class league_status { open, running, done, cancelled };
enum class recurrence { none, daily, weekly };

std::string_view to_string(bout_kind k);
std::string_view to_string(bout_status s);
std::string_view to_string(match_status s);
std::string_view to_string(pairing_status s);
std::string_view to_string(league_status s);
std::string_view to_string(recurrence r);

// Nothing for a string no enum value names (an edge's input).
std::optional<bout_kind> parse_bout_kind(std::string_view s);
std::optional<bout_status> parse_bout_status(std::string_view s);
std::optional<match_status> parse_match_status(std::string_view s);
std::optional<pairing_status> parse_pairing_status(std::string_view s);
std::optional<league_status> parse_league_status(std::string_view s);
std::optional<recurrence> parse_recurrence(std::string_view s);
std::optional<soda::winner> parse_winner(std::string_view s);

// A stored value as its enum; throws sql::error when the row holds something
// else (the schema's CHECKs keep that from happening).
template <class E>
E stored(std::optional<E> parsed, std::string_view column, std::string_view text);

}  // namespace soda::server::storage
