// POST /api/models/import: a model file fetched from a host the operator
// allows (import/import_service.hpp), then stored exactly as an upload is
// (api::accept_model). The handler only checks the request and starts the
// fetch; the answer comes from the import thread when the fetch ends, so an
// IO thread never waits on a remote host.
#include "http/api.hpp"
#include "http/handler_guard.hpp"
#include "http/request_parsing.hpp"
#include "import/content_check.hpp"
#include "import/import_service.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

reply refusal_reply(const request& req, const import::refusal& r) {
  nlohmann::json extra = nlohmann::json::object();
  if (!r.where.empty()) extra["where"] = r.where;
  auto res = error_response(req, static_cast<status>(import::status_of(r.kind)), import::code_of(r.kind),
                            r.message, std::move(extra));
  if (r.kind == import::refusal_kind::busy || r.kind == import::refusal_kind::stopping) {
    res.set(beast_http::field::retry_after, "5");
  }
  return make_reply(req, std::move(res));
}

// What survives the handler: the request's shape, for the answer's version
// and keep-alive (the request itself is the session's, and may be gone).
request shape_of(const request& req) {
  request shape{req.method(), req.target(), req.version()};
  shape.keep_alive(req.keep_alive());
  return shape;
}

}  // namespace

void api::import_model(const request& req, const route_match&, responder respond) const {
  const auto who = authenticate(req);
  if (!who) return respond(unauthorized_reply(req));
  if (!who->account) {
    return respond(error_reply(req, status::forbidden, "forbidden",
                               "the admin token owns no models; import with an account's token"));
  }
  const auto& settings = s_.imports.settings();
  if (!settings.hosts.enabled()) {
    return respond(refusal_reply(req, {import::refusal_kind::disabled,
                                       "this server does not import models by URL; upload the file instead",
                                       {}}));
  }
  const auto parsed = parse_json_object(req.body(), "{\"url\": \"https://example.org/walker.xml\"}");
  if (!parsed) return respond(bad_parameter_reply(req, parsed.error()));
  const auto& body = *parsed;
  const auto url = body.find("url");
  const auto ref = body.find("ref");
  if ((url == body.end()) == (ref == body.end())) {
    return respond(bad_parameter_reply(req, {"body", "send exactly one of url (an http or https URL) and ref "
                                                     "(user/model)"}));
  }
  const auto& given = url != body.end() ? *url : *ref;
  const std::string key = url != body.end() ? "url" : "ref";
  if (!given.is_string()) return respond(bad_parameter_reply(req, {key, key + " must be a string"}));
  std::optional<std::string> name;
  if (const auto it = body.find("name"); it != body.end()) {
    if (!it->is_string() || !valid_model_name(it->get<std::string>())) {
      return respond(bad_parameter_reply(req, {"name", "a model name is 1 to 64 printable characters"}));
    }
    name = it->get<std::string>();
  }
  std::optional<storage::row_id> parent;
  if (body.contains("parent")) {
    const auto id = model_id_field(body, "parent");
    if (!id) return respond(bad_parameter_reply(req, id.error()));
    parent = *id;
  }
  std::string text = given.get<std::string>();
  if (key == "ref") {
    auto expanded = import::expand_ref(settings.url_template, text);
    if (!expanded) return respond(refusal_reply(req, expanded.error()));
    text = std::move(*expanded);
  }
  auto target = import::parse_fetch_url(text, key);
  if (!target) return respond(refusal_reply(req, target.error()));

  s_.imports.fetch(std::move(*target), [this, shape = shape_of(req), owner = *who->account, name,
                                        parent, respond](import::fetch_result fetched) {
    // On the import thread: outside the IO threads' guard, so under its own.
    guard(shape, s_.stats, respond, [&](responder answer) {
      if (!fetched) return answer(refusal_reply(shape, fetched.error()));
      if (const auto why = import::not_xml_reason(fetched->content_type, fetched->body)) {
        return answer(refusal_reply(shape, {import::refusal_kind::not_xml,
                                            "the file at " + fetched->from.url + " is not a model file: " + *why,
                                            "url"}));
      }
      accept_model(shape, owner, fetched->body, name, fetched->from.file_stem, parent, answer);
    });
  });
}

}  // namespace soda::server::http
