// What the operator configures for imports (server/src/config.cpp parses the
// flags into this; docs/server.md lists them).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "import/import_url.hpp"

namespace soda::server::import {

struct import_settings {
  host_lists hosts;          // --import-hosts, --import-private-hosts
  std::string url_template;  // expands {"ref": "user/model"}; empty: refs are refused
  int max_concurrent = 4;    // fetches under way at once; beyond: 503 import_busy
  int max_redirects = 3;
  std::size_t max_bytes = std::size_t{1} << 20;  // the loader's file limit
  std::chrono::milliseconds timeout{10'000};     // the whole import, redirects included
  std::string ca_file;  // extra trusted CAs (PEM) besides the system store; empty: none
};

// A template holds {model} (and usually {user}) and, filled in, is an http(s)
// URL. Returns the complaint, or "" when it is fine.
std::string check_url_template(const std::string& url_template);

}  // namespace soda::server::import
