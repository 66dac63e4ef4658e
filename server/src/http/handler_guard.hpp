// No request can stop the server: every route handler runs inside guard(),
// which turns an exception into an answer for that one request (SQLite busy or
// locked: 503 `busy` with Retry-After; anything else, a bug: 500 `internal`),
// logs it with the request's method and target, and counts it in /metrics
// (sodasumo_handler_errors_total). The responder handed to the handler answers
// at most once, from any thread, and a handler that drops it unanswered (an
// exception in a worker job that was to answer) still gets its client a 500
// when the last copy goes. The error's text goes to the log only: it may hold
// SQL or paths, so the client gets a plain sentence.
#pragma once

#include <exception>
#include <functional>
#include <string>

#include "http/response.hpp"
#include "http/router.hpp"
#include "metrics.hpp"

namespace soda::server::http {

enum class failure_kind { internal, busy };

// busy: SQLite could not get its lock within the busy timeout.
failure_kind classify(const std::exception& e);
failure_kind classify(std::exception_ptr e);

// "GET /api/models?owner=\xff" as a log can carry it: well-formed UTF-8, cut
// short if long.
std::string describe_request(const request& req);

// The 500 or 503 answer, JSON like every error.
reply failure_reply(unsigned version, bool keep_alive, beast_http::verb method, failure_kind kind);

// Counts the failure and logs it: `what` happened while `doing` (a request's
// description, "worker job", ...).
void report_failure(metrics& stats, failure_source source, failure_kind kind,
                    const std::string& doing, std::string_view what);

// Runs body(answer) where `answer` forwards to `respond` at most once; every
// exception body throws is answered and reported as above.
void guard(const request& req, metrics& stats, responder respond,
           const std::function<void(responder)>& body);

// The current exception's text (inside a catch block).
std::string current_exception_text();

}  // namespace soda::server::http
