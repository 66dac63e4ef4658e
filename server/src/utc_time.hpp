// ISO 8601 UTC times as the API takes them and the database stores them
// ("2026-12-13T15:00:00.000Z": milliseconds, so they sort as text). Pure but
// for utc_now(): every timestamp a table module writes comes from it, passed
// in as a parameter, so no SQL depends on an engine's clock functions.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace soda::server {

using utc_ms = std::chrono::sys_time<std::chrono::milliseconds>;

// "YYYY-MM-DDTHH:MM:SS" with an optional fraction (digits past the
// millisecond are dropped), then "Z" or "+00:00". Anything else, or a date
// that does not exist, is nothing.
std::optional<utc_ms> parse_utc(std::string_view text);

// Always the stored form, with milliseconds and "Z".
std::string format_utc(utc_ms t);

utc_ms utc_now();
// format_utc(utc_now()): what the schema's defaults write, from this clock.
std::string utc_now_text();

}  // namespace soda::server
