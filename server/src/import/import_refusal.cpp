#include "import/import_refusal.hpp"

namespace soda::server::import {

unsigned status_of(refusal_kind kind) {
  switch (kind) {
    case refusal_kind::bad_url:
    case refusal_kind::bad_ref:
      return 400;
    case refusal_kind::disabled:
    case refusal_kind::host_not_allowed:
    case refusal_kind::address_forbidden:
      return 403;
    case refusal_kind::too_large:
      return 413;
    case refusal_kind::not_xml:
      return 415;
    case refusal_kind::too_many_redirects:
      return 422;
    case refusal_kind::unreachable:
    case refusal_kind::tls_failed:
    case refusal_kind::upstream_status:
    case refusal_kind::timeout:
      return 424;
    case refusal_kind::busy:
    case refusal_kind::stopping:
      return 503;
  }
  return 500;
}

const char* code_of(refusal_kind kind) {
  switch (kind) {
    case refusal_kind::disabled: return "import_disabled";
    case refusal_kind::bad_url: return "import_bad_url";
    case refusal_kind::bad_ref: return "import_bad_ref";
    case refusal_kind::host_not_allowed: return "import_host_not_allowed";
    case refusal_kind::address_forbidden: return "import_address_forbidden";
    case refusal_kind::too_many_redirects: return "import_too_many_redirects";
    case refusal_kind::too_large: return "import_too_large";
    case refusal_kind::not_xml: return "import_not_xml";
    case refusal_kind::unreachable: return "import_unreachable";
    case refusal_kind::tls_failed: return "import_tls_failed";
    case refusal_kind::upstream_status: return "import_upstream_status";
    case refusal_kind::timeout: return "import_timeout";
    case refusal_kind::busy: return "import_busy";
    case refusal_kind::stopping: return "stopping";
  }
  return "internal";
}

}  // namespace soda::server::import
