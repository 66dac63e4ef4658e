// Operations (health, metrics, the API's own description) and the web
// client's static files.
#include <filesystem>

#include <boost/beast/core/file.hpp>

#include "http/api.hpp"
#include "openapi_document.hpp"
#include "storage/bouts.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

std::string_view mime_type(std::string_view path) {
  const auto dot = path.rfind('.');
  const auto ext = dot == std::string_view::npos ? std::string_view() : path.substr(dot);
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".xml") return "application/xml";
  if (ext == ".webmanifest") return "application/manifest+json";
  return "application/octet-stream";
}

}  // namespace

void api::healthz(const request& req, const route_match&, responder respond) const {
  const bool stopping = stopping_.load();
  respond(json_reply(req, stopping ? status::service_unavailable : status::ok,
                     nlohmann::json{{"status", stopping ? "stopping" : "ok"},
                                    {"version", "0.1.0"},
                                    {"queue", s_.db.read(storage::bouts::queue_depth)},
                                    {"running", s_.pool.running()},
                                    {"ruleset", std::string(to_string(s_.settings.ladder_settings.ruleset))}}));
}

void api::get_metrics(const request& req, const route_match&, responder respond) const {
  respond(text_reply(req, status::ok,
                     s_.stats.render({s_.db.read(storage::bouts::queue_depth), s_.pool.running()}),
                     "text/plain; version=0.0.4; charset=utf-8"));
}

void api::get_openapi(const request& req, const route_match&, responder respond) const {
  respond(text_reply(req, status::ok, std::string(openapi_document()), "application/yaml"));
}

namespace {

// What the page loads: its shell and icon, css/, js/ and the editor's model
// templates. The web root also holds the client's tests, benchmarks and
// node_modules, which stay private.
bool is_page_file(std::string_view path) {
  return path == "/index.html" || path == "/favicon.svg" || path.starts_with("/css/") ||
         path.starts_with("/js/") || path.starts_with("/templates/");
}

}  // namespace

void api::static_file(const request& req, const route_match&, responder respond) const {
  auto path = std::string_view(req.target());
  path = path.substr(0, path.find('?'));
  // No "..", no backslashes, no NULs: the path stays inside the web root.
  if (path.empty() || path.front() != '/' || path.find("..") != std::string_view::npos ||
      path.find('\\') != std::string_view::npos || path.find('\0') != std::string_view::npos) {
    return respond(error_reply(req, status::bad_request, "bad_request", "that path is not allowed"));
  }
  const auto shell = s_.settings.web_root + "/index.html";
  std::string file;
  if (path == "/") {
    file = shell;
  } else if (is_page_file(path)) {
    file = s_.settings.web_root + std::string(path);
  } else if (path.find('.') == std::string_view::npos) {
    file = shell;  // a client-side route of the single-page app
  } else {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is nothing at " + std::string(path)));
  }
  beast_http::file_body::value_type body;
  boost::beast::error_code bec;
  body.open(file.c_str(), boost::beast::file_mode::scan, bec);
  std::error_code ec;
  if (bec || std::filesystem::is_directory(file, ec)) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is nothing at " + std::string(path)));
  }
  const auto size = body.size();
  beast_http::response<beast_http::file_body> res{std::piecewise_construct,
                                                  std::make_tuple(std::move(body)),
                                                  std::make_tuple(status::ok, req.version())};
  res.set(beast_http::field::content_type, mime_type(file));
  res.set(beast_http::field::cache_control, "no-cache");
  res.content_length(size);
  res.keep_alive(req.keep_alive());
  respond(make_reply(req, std::move(res)));
}

}  // namespace soda::server::http
