#include "http/router.hpp"

namespace soda::server::http {
namespace {

// Splits "/a/b/c" into {"a","b","c"}; a trailing slash gives an empty last segment.
std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  if (!path.empty() && path.front() == '/') path.remove_prefix(1);
  while (true) {
    const auto slash = path.find('/');
    out.push_back(path.substr(0, slash));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return out;
}

bool matches(std::string_view pattern, const std::vector<std::string_view>& path,
             std::vector<std::string>* params) {
  const auto parts = segments(pattern);
  if (parts.size() != path.size()) return false;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool capture = parts[i].size() >= 2 && parts[i].front() == '{' && parts[i].back() == '}';
    if (capture) {
      if (path[i].empty()) return false;
      if (params) params->emplace_back(path[i]);
    } else if (parts[i] != path[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string route::name() const {
  return std::string(beast_http::to_string(method)) + " " + pattern;
}

void router::add(beast_http::verb method, std::string pattern, handler fn) {
  routes_.push_back({method, std::move(pattern), std::move(fn)});
}

route_match router::find(beast_http::verb method, std::string_view target) const {
  route_match m;
  m.index = routes_.size();
  const auto q = target.find('?');
  if (q != std::string_view::npos) m.query = target.substr(q + 1);
  const auto path = segments(target.substr(0, q));
  // Every GET route answers HEAD too (make_reply leaves the body out).
  const auto answers = [method](beast_http::verb route_method) {
    return route_method == method ||
           (method == beast_http::verb::head && route_method == beast_http::verb::get);
  };
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const auto& r = routes_[i];
    if (answers(r.method)) {
      std::vector<std::string> params;
      if (matches(r.pattern, path, &params)) {
        m.found = &r;
        m.index = i;
        m.params = std::move(params);
        m.allow.clear();
        return m;
      }
    } else if (matches(r.pattern, path, nullptr)) {
      if (!m.allow.empty()) m.allow += ", ";
      m.allow += beast_http::to_string(r.method);
      if (r.method == beast_http::verb::get) m.allow += ", HEAD";
    }
  }
  return m;
}

std::vector<std::string> router::names() const {
  std::vector<std::string> out;
  for (const auto& r : routes_) out.push_back(r.name());
  return out;
}

}  // namespace soda::server::http
