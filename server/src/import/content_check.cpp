#include "import/content_check.hpp"

#include <algorithm>
#include <cctype>

namespace soda::server::import {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string media_type(std::string_view content_type) {
  auto t = lower(content_type.substr(0, content_type.find(';')));
  t.erase(0, t.find_first_not_of(" \t"));
  t.erase(t.find_last_not_of(" \t") + 1);
  return t;
}

bool xml_type(const std::string& t) {
  return t == "application/xml" || t == "text/xml" || (t.size() > 4 && t.ends_with("+xml") && t != "application/xhtml+xml");
}

bool undecided_type(const std::string& t) {
  return t.empty() || t == "text/plain" || t == "application/octet-stream" || t == "binary/octet-stream";
}

}  // namespace

std::optional<std::string> not_xml_reason(std::string_view content_type, std::string_view body) {
  const auto type = media_type(content_type);
  if (type == "text/html" || type == "application/xhtml+xml") return "it is an HTML page (" + type + ")";
  if (!xml_type(type) && !undecided_type(type)) return "its type is " + type + ", not XML";
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);
  const auto first = body.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return "it is empty";
  if (body[first] != '<') return "it does not start with '<' as XML does";
  const auto head = lower(body.substr(first, 64));
  if (head.starts_with("<!doctype html") || head.starts_with("<html")) return "it is an HTML page";
  return std::nullopt;
}

}  // namespace soda::server::import
