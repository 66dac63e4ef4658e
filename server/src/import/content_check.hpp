// Whether a fetched file can be a model file at all, before the loader sees
// it: HTML pages, JSON, images and the like are refused by their
// Content-Type or their first bytes, so a user who pasted a page's address
// hears "that is a web page", not an XML parser's line 1 complaint.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace soda::server::import {

// Why the file is not XML ("it is an HTML page (text/html)"), or nullopt when
// the loader should judge it. An empty Content-Type, text/plain and
// application/octet-stream are left to the body (many hosts serve .xml so).
std::optional<std::string> not_xml_reason(std::string_view content_type, std::string_view body);

}  // namespace soda::server::import
