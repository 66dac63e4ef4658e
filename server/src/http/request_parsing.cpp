#include "http/request_parsing.hpp"

#include <charconv>
#include <limits>

#include <boost/url/parse_query.hpp>

#include "soda/utf8.hpp"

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

std::optional<bad_parameter> utf8_problem(std::string_view text, std::string where,
                                          std::string_view what) {
  if (valid_utf8(text)) return std::nullopt;
  return bad_parameter{std::move(where), std::string(what) + " is not valid UTF-8 (" +
                                             describe_invalid_utf8(text) + ")"};
}

tl::expected<std::map<std::string, std::string>, bad_parameter> parse_query(std::string_view query) {
  std::map<std::string, std::string> out;
  if (query.empty()) return out;
  // Boost.URL 1.81 reads the byte after the last value when the query is a
  // view into a larger buffer (the request's target), so parse a copy.
  const std::string copy(query);
  auto parsed = boost::urls::parse_query(copy);
  if (!parsed) return tl::unexpected(bad_parameter{"query", "the query string is malformed"});
  for (const auto& p : *parsed) {
    auto key = p.key.decode();
    if (!valid_utf8(key)) {
      const auto shown = escape_utf8(key);
      return tl::unexpected(bad_parameter{
          shown, "the query parameter name '" + shown + "' is not valid UTF-8 (" +
                     describe_invalid_utf8(key) + ")"});
    }
    auto value = p.has_value ? p.value.decode() : std::string();
    if (auto bad = utf8_problem(value, key, "the value of query parameter '" + key + "'")) {
      return tl::unexpected(std::move(*bad));
    }
    out[std::move(key)] = std::move(value);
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
    if (!v || *v < 0 || *v > max_offset) {
      return tl::unexpected(bad_parameter{
          "offset", "offset must be a whole number from 0 to " + std::to_string(max_offset)});
    }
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

tl::expected<nlohmann::json, bad_parameter> parse_json_object(std::string_view body,
                                                              std::string_view example) {
  if (auto bad = utf8_problem(body, "body", "the body")) return tl::unexpected(std::move(*bad));
  auto j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return tl::unexpected(
        bad_parameter{"body", "the body must be a JSON object such as " + std::string(example)});
  }
  return j;
}

tl::expected<std::optional<std::int64_t>, bad_parameter> int_field(const nlohmann::json& object,
                                                                   const std::string& key,
                                                                   std::int64_t lo, std::int64_t hi) {
  const auto it = object.find(key);
  if (it == object.end()) return std::optional<std::int64_t>();
  // nlohmann keeps 2^63..2^64-1 as unsigned and anything larger as a double:
  // compare in the type it holds, so nothing wraps on the way.
  bool ok = false;
  std::int64_t v = 0;
  if (it->is_number_unsigned()) {
    const auto u = it->get<std::uint64_t>();
    ok = hi >= 0 && u <= static_cast<std::uint64_t>(hi) && static_cast<std::int64_t>(u) >= lo;
    v = static_cast<std::int64_t>(u);
  } else if (it->is_number_integer()) {
    v = it->get<std::int64_t>();
    ok = v >= lo && v <= hi;
  }
  if (!ok) {
    return tl::unexpected(bad_parameter{key, key + " must be a whole number from " +
                                                 std::to_string(lo) + " to " + std::to_string(hi)});
  }
  return std::optional<std::int64_t>(v);
}

tl::expected<storage::row_id, bad_parameter> model_id_field(const nlohmann::json& object,
                                                            const std::string& key) {
  const auto v = int_field(object, key, 1, std::numeric_limits<std::int64_t>::max());
  if (!v || !*v) return tl::unexpected(bad_parameter{key, key + " must be a model id"});
  return **v;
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
  if (name.empty() || name.size() > 64 || !valid_utf8(name)) return false;
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) return false;
  }
  return true;
}

}  // namespace soda::server::http
