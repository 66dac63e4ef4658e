// The one way the server turns JSON into text for the wire: HTTP bodies,
// WebSocket messages, cached ladder pages. nlohmann's plain dump() throws on a
// string that is not UTF-8; this one writes U+FFFD in its place instead, so
// bytes that got into the store before the edges checked them (or any future
// hole) cost a replacement character, never the process. New input is refused
// at the edges (http/request_parsing, the model loader) long before this.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace soda::server {

inline std::string to_json_text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace soda::server
