// Reading what a client sent: ids, paging and other query parameters, with
// the exact complaint for a 400 when they are wrong. Values, no state.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "storage/records.hpp"

namespace soda::server::http {

struct bad_parameter {
  std::string where;    // "limit", "id", ...
  std::string message;  // a plain sentence
};

// Decoded query parameters; the last of repeated names wins.
tl::expected<std::map<std::string, std::string>, bad_parameter> parse_query(std::string_view query);

// A positive decimal id.
std::optional<storage::row_id> parse_id(std::string_view text);

struct paging {
  int offset = 0;
  int limit = 50;
};
inline constexpr int max_page = 200;
tl::expected<paging, bad_parameter> parse_paging(const std::map<std::string, std::string>& q);

// Account and model names: 1-32 characters of letters, digits, '_', '-', '.'.
bool valid_account_name(std::string_view name);
// Model names: 1-64 printable characters, no control characters.
bool valid_model_name(std::string_view name);

}  // namespace soda::server::http
