#include "http/request_parsing.hpp"

#include <charconv>

#include <boost/url/parse_query.hpp>

namespace soda::server::http {
namespace {

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

tl::expected<std::map<std::string, std::string>, bad_parameter> parse_query(std::string_view query) {
  std::map<std::string, std::string> out;
  if (query.empty()) return out;
  // Boost.URL 1.81 reads the byte after the last value when the query is a
  // view into a larger buffer (the request's target), so parse a copy.
  const std::string copy(query);
  auto parsed = boost::urls::parse_query(copy);
  if (!parsed) return tl::unexpected(bad_parameter{"query", "the query string is malformed"});
  for (const auto& p : *parsed) {
    out[p.key.decode()] = p.has_value ? p.value.decode() : std::string();
  }
  return out;
}

std::optional<storage::row_id> parse_id(std::string_view text) {
  storage::row_id v = 0;
  const auto* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || text.empty() || v <= 0) return std::nullopt;
  return v;
}

tl::expected<paging, bad_parameter> parse_paging(const std::map<std::string, std::string>& q) {
  paging p;
  if (auto it = q.find("offset"); it != q.end()) {
    const auto v = parse_int(it->second);
    if (!v || *v < 0) return tl::unexpected(bad_parameter{"offset", "offset must be a whole number, 0 or more"});
    p.offset = *v;
  }
  if (auto it = q.find("limit"); it != q.end()) {
    const auto v = parse_int(it->second);
    if (!v || *v < 1 || *v > max_page) {
      return tl::unexpected(
          bad_parameter{"limit", "limit must be a whole number from 1 to " + std::to_string(max_page)});
    }
    p.limit = *v;
  }
  return p;
}

bool valid_account_name(std::string_view name) {
  if (name.empty() || name.size() > 32) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

bool valid_model_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) return false;
  }
  return true;
}

}  // namespace soda::server::http
