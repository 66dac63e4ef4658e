// Why an import was refused: one kind per reason, each with its own HTTP
// status and stable `code` (docs/server.md has the table). Kinds are decided
// where the reason is found (URL parsing, the host policy, the fetch) and
// turned into the JSON error only at the HTTP edge (http/api_import.cpp).
#pragma once

#include <string>

namespace soda::server::import {

enum class refusal_kind {
  disabled,            // 403 import_disabled: --import-hosts is empty
  bad_url,             // 400 import_bad_url: not an absolute http(s) URL with a host
  bad_ref,             // 400 import_bad_ref: not user/model, or no --import-url-template
  host_not_allowed,    // 403 import_host_not_allowed: the host is not on --import-hosts
  address_forbidden,   // 403 import_address_forbidden: resolves to loopback, private, ...
  too_many_redirects,  // 422 import_too_many_redirects: more than max_redirects
  too_large,           // 413 import_too_large: the body is over the file limit
  not_xml,             // 415 import_not_xml: HTML, JSON, ... not an XML file
  unreachable,         // 424 import_unreachable: no such name, refused, reset, not HTTP
  tls_failed,          // 424 import_tls_failed: handshake or certificate check failed
  upstream_status,     // 424 import_upstream_status: the host answered 4xx/5xx (or 1xx, 204, ...)
  timeout,             // 424 import_timeout: the whole import took longer than its limit
  busy,                // 503 import_busy: --import-concurrency imports already running
  stopping,            // 503 stopping: the server is shutting down
};

struct refusal {
  refusal_kind kind;
  std::string message;  // one plain sentence, naming the URL or host at fault
  std::string where;    // "url", "ref", "redirect 2", ...
};

unsigned status_of(refusal_kind kind);
const char* code_of(refusal_kind kind);

}  // namespace soda::server::import
