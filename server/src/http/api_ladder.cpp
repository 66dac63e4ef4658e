// The ladder's transparency views (issue 13, docs/ladder.md): progress, the
// head-to-head matrix of the top models, and one model's facts. Each reads
// the ladder service's last fit; none runs a fit on the IO thread.
#include "http/api.hpp"
#include "http/request_parsing.hpp"

namespace soda::server::http {
namespace {

using status = beast_http::status;

constexpr int matrix_min = 2, matrix_max = 64, matrix_default = 16;

}  // namespace

void api::get_ladder_progress(const request& req, const route_match&, responder respond) const {
  respond(json_reply(req, status::ok, s_.ladder_facts.progress_json()));
}

void api::get_ladder_matrix(const request& req, const route_match& m, responder respond) const {
  const auto query = parse_query(m.query);
  if (!query) {
    return respond(error_reply(req, status::bad_request, "bad_parameter", query.error().message,
                               {{"where", query.error().where}}));
  }
  int top = matrix_default;
  if (auto it = query->find("top"); it != query->end()) {
    const auto v = parse_id(it->second);
    if (!v || *v < matrix_min || *v > matrix_max) {
      return respond(error_reply(req, status::bad_request, "bad_parameter",
                                 "top must be a whole number from " + std::to_string(matrix_min) +
                                     " to " + std::to_string(matrix_max),
                                 {{"where", "top"}}));
    }
    top = static_cast<int>(*v);
  }
  respond(json_reply(req, status::ok, s_.ladder_facts.matrix_json(top)));
}

void api::get_model_facts(const request& req, const route_match& m, responder respond) const {
  const auto id = parse_id(m.params.at(0));
  auto body = id ? s_.ladder_facts.facts_json(*id) : std::nullopt;
  if (!body) {
    return respond(error_reply(req, status::not_found, "not_found",
                               "there is no model " + m.params.at(0)));
  }
  respond(json_reply(req, status::ok, *body));
}

}  // namespace soda::server::http
