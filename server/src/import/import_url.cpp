#include "import/import_url.hpp"
#include "import/import_settings.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

#include <boost/url/parse.hpp>
#include <boost/url/url.hpp>

namespace soda::server::import {
namespace {

namespace urls = boost::urls;

refusal bad_url(std::string message, const std::string& where) {
  return {refusal_kind::bad_url, std::move(message), where};
}

bool host_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_';
}

std::string quote_input(std::string_view text) {
  // Messages quote what the client sent; cut it so a reply stays small.
  constexpr std::size_t max_quoted = 200;
  if (text.size() <= max_quoted) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, max_quoted)) + "...'";
}

tl::expected<fetch_target, refusal> from_url(const urls::url_view& u, const std::string& where) {
  const auto text = std::string(u.buffer());
  if (text.size() > max_url_bytes) {
    return tl::unexpected(bad_url("the URL is longer than " + std::to_string(max_url_bytes) + " bytes", where));
  }
  fetch_target t;
  const auto scheme = u.scheme_id();
  if (scheme != urls::scheme::http && scheme != urls::scheme::https) {
    return tl::unexpected(bad_url("the URL " + quote_input(text) + " is not http:// or https://", where));
  }
  t.tls = scheme == urls::scheme::https;
  if (u.has_userinfo()) {
    return tl::unexpected(bad_url("the URL " + quote_input(text) + " carries a user name or password; imports send none",
                                  where));
  }
  switch (u.host_type()) {
    case urls::host_type::name:
    case urls::host_type::ipv4:
    case urls::host_type::ipv6:
      break;
    default:
      return tl::unexpected(bad_url("the URL " + quote_input(text) + " has no host name or IP address", where));
  }
  t.host = normalise_host(u.host_type() == urls::host_type::name ? std::string(u.host()) : u.host_address());
  if (t.host.empty() || !std::all_of(t.host.begin(), t.host.end(), [&](char c) {
        return host_char(c) || (u.host_type() == urls::host_type::ipv6 && c == ':');
      })) {
    return tl::unexpected(bad_url("the URL " + quote_input(text) + " has a host that is not a plain name", where));
  }
  t.port = u.has_port() && !u.port().empty() ? std::string(u.port()) : (t.tls ? "443" : "80");
  // port_number() wraps 99999 into 16 bits: read the digits themselves.
  const bool digits = std::all_of(t.port.begin(), t.port.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || t.port.size() > 5 || std::stoul(t.port) < 1 || std::stoul(t.port) > 65535) {
    return tl::unexpected(bad_url("the URL " + quote_input(text) + " has a port outside 1-65535", where));
  }
  const bool default_port = t.port == (t.tls ? "443" : "80");
  const auto bracketed = u.host_type() == urls::host_type::ipv6 ? "[" + t.host + "]" : t.host;
  t.host_header = default_port ? bracketed : bracketed + ":" + t.port;
  t.target = std::string(u.encoded_path());
  if (t.target.empty()) t.target = "/";
  if (u.has_query()) t.target += "?" + std::string(u.encoded_query());
  const auto segments = u.segments();
  if (!segments.empty()) {
    std::string last = *std::prev(segments.end());
    t.file_stem = last.substr(0, last.rfind('.'));
  }
  urls::url normal(u);
  normal.remove_fragment();
  t.url = std::string(normal.buffer());
  return t;
}

bool ref_part_ok(std::string_view part) {
  if (part.empty() || part.size() > 64 || part == "." || part == "..") return false;
  return std::all_of(part.begin(), part.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

void replace_all(std::string& s, std::string_view what, std::string_view with) {
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) {
    s.replace(at, what.size(), with);
  }
}

bool listed(const std::vector<std::string>& list, std::string_view host) {
  return std::find(list.begin(), list.end(), host) != list.end();
}

}  // namespace

std::string normalise_host(std::string_view host) {
  std::string h(host);
  if (h.size() >= 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  while (!h.empty() && h.back() == '.') h.pop_back();
  return h;
}

tl::expected<fetch_target, refusal> parse_fetch_url(std::string_view text, const std::string& where) {
  if (text.size() > max_url_bytes) {
    return tl::unexpected(bad_url("the URL is longer than " + std::to_string(max_url_bytes) + " bytes", where));
  }
  const auto parsed = urls::parse_uri(text);
  if (!parsed) {
    return tl::unexpected(bad_url("the URL " + quote_input(text) + " is not an absolute URL such as "
                                  "https://example.org/walker.xml",
                                  where));
  }
  return from_url(*parsed, where);
}

tl::expected<fetch_target, refusal> resolve_redirect(const fetch_target& from, std::string_view location,
                                                     const std::string& where) {
  const auto base = urls::parse_uri(from.url);
  const auto ref = urls::parse_uri_reference(location);
  urls::url dest;
  if (!base || !ref || !urls::resolve(*base, *ref, dest)) {
    return tl::unexpected(bad_url("the redirect from " + from.url + " goes to " + quote_input(location) +
                                      ", which is not a URL",
                                  where));
  }
  return from_url(dest, where);
}

tl::expected<std::string, refusal> expand_ref(std::string_view url_template, std::string_view ref) {
  if (url_template.empty()) {
    return tl::unexpected(refusal{refusal_kind::bad_ref,
                                  "this server has no URL template for user/model references; send a url instead",
                                  "ref"});
  }
  const auto slash = ref.find('/');
  if (slash == std::string_view::npos || !ref_part_ok(ref.substr(0, slash)) || !ref_part_ok(ref.substr(slash + 1))) {
    return tl::unexpected(refusal{refusal_kind::bad_ref,
                                  "the reference " + quote_input(ref) +
                                      " is not user/model (each 1-64 letters, digits, '.', '_' or '-')",
                                  "ref"});
  }
  std::string url(url_template);
  replace_all(url, "{user}", ref.substr(0, slash));
  replace_all(url, "{model}", ref.substr(slash + 1));
  return url;
}

std::string check_url_template(const std::string& url_template) {
  if (url_template.find("{model}") == std::string::npos) return "it has no {model}";
  const auto example = expand_ref(url_template, "user/model");
  if (!example) return example.error().message;
  const auto parsed = parse_fetch_url(*example, "template");
  if (!parsed) return parsed.error().message;
  return {};
}

bool host_lists::allows(std::string_view host) const { return listed(allowed, host); }
bool host_lists::allows_private(std::string_view host) const { return listed(private_allowed, host); }

}  // namespace soda::server::import
