#include "http/handler_guard.hpp"

#include <atomic>
#include <memory>

#include <spdlog/spdlog.h>

#include "soda/utf8.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::http {
namespace {

constexpr std::size_t max_logged_target = 200;

// What a guarded handler's responder shares between its copies.
struct pending_answer {
  responder respond;
  metrics& stats;
  unsigned version;
  bool keep_alive;
  beast_http::verb method;
  std::string doing;
  std::atomic<bool> answered{false};

  pending_answer(responder r, metrics& s, const request& req)
      : respond(std::move(r)),
        stats(s),
        version(req.version()),
        keep_alive(req.keep_alive()),
        method(req.method()),
        doing(describe_request(req)) {}

  bool claim() { return !answered.exchange(true); }

  void fail(failure_kind kind, std::string_view what) {
    report_failure(stats, failure_source::http, kind, doing, what);
    if (claim()) respond(failure_reply(version, keep_alive, method, kind));
  }

  // The last copy of the responder is gone: whoever was to answer never will.
  ~pending_answer() {
    if (answered.load()) return;
    try {
      fail(failure_kind::internal, "the handler ended without answering");
    } catch (...) {
      // Nothing more to do from a destructor; the client's read times out.
    }
  }
};

}  // namespace

failure_kind classify(const std::exception& e) {
  if (const auto* s = dynamic_cast<const storage::sql::error*>(&e)) {
    if (s->kind() == storage::sql::error_kind::busy) return failure_kind::busy;
  }
  return failure_kind::internal;
}

failure_kind classify(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return classify(x);
  } catch (...) {
    return failure_kind::internal;
  }
}

std::string current_exception_text() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

std::string describe_request(const request& req) {
  const std::string_view target = req.target();
  std::string out = escape_utf8(req.method_string()) + " " +
                    escape_utf8(truncate_utf8(target, max_logged_target));
  if (target.size() > max_logged_target) out += "...";
  return out;
}

reply failure_reply(unsigned version, bool keep_alive, beast_http::verb method, failure_kind kind) {
  request shape{method, "/", version};
  shape.keep_alive(keep_alive);
  if (kind == failure_kind::busy) {
    auto res = error_response(shape, beast_http::status::service_unavailable, "busy",
                              "the database is busy; try again in a second");
    res.set(beast_http::field::retry_after, "1");
    return make_reply(shape, std::move(res));
  }
  return error_reply(shape, beast_http::status::internal_server_error, "internal",
                     "the server failed to answer this request; the error is in its log");
}

void report_failure(metrics& stats, failure_source source, failure_kind kind,
                    const std::string& doing, std::string_view what) {
  stats.record_handler_error(source, kind == failure_kind::busy);
  spdlog::error("{}: {}{}", doing, repair_utf8(what),
                kind == failure_kind::busy ? " (database busy: answered 503)" : "");
}

void guard(const request& req, metrics& stats, responder respond,
           const std::function<void(responder)>& body) {
  auto state = std::make_shared<pending_answer>(std::move(respond), stats, req);
  responder answer = [state](reply r) {
    if (state->claim()) state->respond(std::move(r));
  };
  try {
    body(std::move(answer));
  } catch (...) {
    state->fail(classify(std::current_exception()), current_exception_text());
  }
}

}  // namespace soda::server::http
