// The URLs an import may fetch, parsed once (Boost.URL) into what the fetch
// needs, and the operator's host lists. Values, no state, no network.
//
// A URL is absolute http:// or https://, has a host, no user:password@, and
// at most max_url_bytes. Hosts compare as lowercase names without a trailing
// dot, IPv6 literals without their brackets.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <tl/expected.hpp>

#include "import/import_refusal.hpp"

namespace soda::server::import {

inline constexpr std::size_t max_url_bytes = 2048;

struct fetch_target {
  std::string url;        // as normalised by Boost.URL, for messages
  bool tls = false;       // https
  std::string host;       // lowercase, no brackets: what the lists and the resolver see
  std::string host_header;  // "host" or "host:port" (brackets kept), for the Host field
  std::string port;       // decimal, explicit
  std::string target;     // path and query, at least "/"
  std::string file_stem;  // the last path segment without its extension ("walker")
};

// `where` locates a refusal ("url", "redirect 1", ...).
tl::expected<fetch_target, refusal> parse_fetch_url(std::string_view text, const std::string& where);

// A redirect's Location, relative or absolute, against the URL it came from.
tl::expected<fetch_target, refusal> resolve_redirect(const fetch_target& from, std::string_view location,
                                                     const std::string& where);

// "user/model" through a template holding {user} and {model}. Each part is
// 1-64 letters, digits, '.', '_' or '-', and neither "." nor "..", so it
// cannot climb out of the template's path.
tl::expected<std::string, refusal> expand_ref(std::string_view url_template, std::string_view ref);

// A comma-separated host list entry, normalised as hosts are compared.
std::string normalise_host(std::string_view host);

struct host_lists {
  std::vector<std::string> allowed;          // --import-hosts; empty: import is off
  std::vector<std::string> private_allowed;  // --import-private-hosts: skip the address check
  bool enabled() const { return !allowed.empty(); }
  bool allows(std::string_view host) const;
  bool allows_private(std::string_view host) const;
};

}  // namespace soda::server::import
