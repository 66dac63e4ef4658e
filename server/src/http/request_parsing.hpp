// Reading what a client sent: ids, paging and other query parameters, JSON
// bodies and their integer fields, with the exact complaint for a 400 when they
// are wrong. Values, no state. Everything that comes out of here is
// well-formed UTF-8: text that is not is refused, and the complaint quotes it
// escaped ("\xff"), never raw, so no reply can carry the bad bytes back.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "storage/records.hpp"

namespace soda::server::http {

struct bad_parameter {
  std::string where;    // "limit", "id", ...
  std::string message;  // a plain sentence
};

// A refusal when `text` is not well-formed UTF-8: "<what> is not valid UTF-8
// (byte 0xff at offset 3)", located at `where`.
std::optional<bad_parameter> utf8_problem(std::string_view text, std::string where,
                                          std::string_view what);

// Decoded query parameters; the last of repeated names wins. A key or value
// that decodes to anything but UTF-8 (%ff) is refused, located at its key.
tl::expected<std::map<std::string, std::string>, bad_parameter> parse_query(std::string_view query);

// A positive decimal id.
std::optional<storage::row_id> parse_id(std::string_view text);

struct paging {
  int offset = 0;
  int limit = 50;
};
inline constexpr int max_page = 200;
// OFFSET costs SQLite a scan of the rows it skips, and offset + limit must fit
// an int: 10^6 is far past any list here and keeps both small.
inline constexpr int max_offset = 1'000'000;
tl::expected<paging, bad_parameter> parse_paging(const std::map<std::string, std::string>& q);

// A request body that must be a JSON object. Refused (where "body") when it is
// not UTF-8, not JSON, or not an object; `example` completes "such as ...".
tl::expected<nlohmann::json, bad_parameter> parse_json_object(std::string_view body,
                                                              std::string_view example);

// An integer field of a JSON object, within [lo, hi]: nullopt when absent.
// A float (3.0, 1e3), a string, or a number beyond the range is refused,
// never rounded or wrapped: "<key> must be a whole number from lo to hi".
tl::expected<std::optional<std::int64_t>, bad_parameter> int_field(const nlohmann::json& object,
                                                                   const std::string& key,
                                                                   std::int64_t lo, std::int64_t hi);
// A model id (1 to 2^63 - 1) in `key`; required. "<key> must be a model id".
tl::expected<storage::row_id, bad_parameter> model_id_field(const nlohmann::json& object,
                                                            const std::string& key);

// Account and model names: 1-32 characters of letters, digits, '_', '-', '.'.
bool valid_account_name(std::string_view name);
// Model (and league) names: 1-64 bytes of UTF-8, no control characters.
bool valid_model_name(std::string_view name);

}  // namespace soda::server::http
