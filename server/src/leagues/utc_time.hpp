// ISO 8601 UTC times as the API takes them and the database stores them
// ("2026-12-13T15:00:00.000Z": milliseconds, so they sort as text). Pure.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace soda::server::leagues {

using utc_ms = std::chrono::sys_time<std::chrono::milliseconds>;

// "YYYY-MM-DDTHH:MM:SS" with an optional fraction (digits past the
// millisecond are dropped), then "Z" or "+00:00". Anything else, or a date
// that does not exist, is nothing.
std::optional<utc_ms> parse_utc(std::string_view text);

// Always the stored form, with milliseconds and "Z".
std::string format_utc(utc_ms t);

}  // namespace soda::server::leagues
