// The REST API (docs/openapi.yaml): the route table and its handlers. Handlers
// run on IO threads and do only quick work there: parse, validate, read or
// write the database, answer. Anything CPU-bound (replays) goes to the worker
// pool, which answers through the responder when it is done. A handler that
// writes publishes one event after the write (events/events.hpp) rather than
// telling caches or threads itself; app.cpp decides who hears it.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <variant>

#include "bouts/replay_service.hpp"
#include "bouts/sandbox.hpp"
#include "bouts/worker_pool.hpp"
#include "config.hpp"
#include "events/bus.hpp"
#include "http/edge_limits.hpp"
#include "http/rate_limiter.hpp"
#include "http/router.hpp"
#include "http/websocket_session.hpp"
#include "ladder/ladder_cache.hpp"
#include "ladder/ladder_service.hpp"
#include "live/live_service.hpp"
#include "metrics.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::import {
class import_service;
}  // namespace soda::server::import

namespace soda::server::http {

struct services {
  const config& settings;
  storage::database& db;
  ladder::ladder_cache& ladder;
  bouts::worker_pool& pool;
  bouts::replay_service& replays;
  server::metrics& stats;
  live::live_service& live;
  ladder::ladder_service& ladder_facts;
  import::import_service& imports;
  bouts::sandbox& sandbox;
  events::bus& events;
};

// Who made a request: an account, the admin, or both unknown (no token).
struct identity {
  std::optional<storage::account> account;
  bool admin = false;
};

class api {
 public:
  explicit api(services s);
  // The route table only; `metrics` needs the names before an api exists.
  static std::vector<std::string> route_names();
  // The per-address limit a route (by index in route_names) is under.
  static route_cost cost_of(std::size_t route);

  const router& routes() const { return router_; }
  // Dispatches: unknown paths get 404, known paths with another method 405.
  // Guarded (http/handler_guard): an exception is this request's 500 or 503.
  void handle(const request& req, const route_match& m, responder respond) const;
  void set_stopping() { stopping_ = true; }
  // A WebSocket upgrade request: what it asks to watch (the viewer is then
  // admitted), or the HTTP error to answer instead.
  std::variant<watch_target, reply> websocket_target(const request& req, const route_match& m) const;
  live::live_service& live() const { return s_.live; }

 private:
  void add_routes();
  void dispatch(const request& req, const route_match& m, responder respond) const;
  // 400 for a target that is not UTF-8, which every route might quote back.
  static std::optional<reply> refuse_target(const request& req);
  std::variant<watch_target, reply> check_websocket_target(const request& req,
                                                           const route_match& m) const;
  std::optional<identity> authenticate(const request& req) const;
  std::optional<identity> authenticate_token(std::string_view token) const;

  // api_accounts.cpp
  void create_account(const request&, const route_match&, responder) const;
  void me(const request&, const route_match&, responder) const;
  // api_models.cpp
  void upload_model(const request&, const route_match&, responder) const;
  void list_models(const request&, const route_match&, responder) const;
  void get_model(const request&, const route_match&, responder) const;
  void get_model_xml(const request&, const route_match&, responder) const;
  void retire_model(const request&, const route_match&, responder) const;
  void get_ladder(const request&, const route_match&, responder) const;
  void get_ladder_progress(const request&, const route_match&, responder) const;
  void get_ladder_matrix(const request&, const route_match&, responder) const;
  void get_model_facts(const request&, const route_match&, responder) const;
  // The one way XML becomes a stored model, for an upload and an import
  // alike: the loader's checks (422 located), the name, the quota (429) and
  // duplicates (409), then 201 with the model. `name` is the client's, else
  // the model's own, else `fallback_name`. `parent` (a remix's) must exist
  // (404 at `where: parent`). Answers through `respond`.
  void accept_model(const request& req, const storage::account& owner, std::string_view xml,
                    std::optional<std::string> name, const std::string& fallback_name,
                    std::optional<storage::row_id> parent, const responder& respond) const;
  // api_import.cpp
  void import_model(const request&, const route_match&, responder) const;
  // api_bouts.cpp
  void create_bout(const request&, const route_match&, responder) const;
  void get_bout(const request&, const route_match&, responder) const;
  void list_bouts(const request&, const route_match&, responder) const;
  void get_replay(const request&, const route_match&, responder) const;
  // api_live.cpp (a plain GET; the upgrade goes through websocket_target)
  void live_bout(const request&, const route_match&, responder) const;
  void tv(const request&, const route_match&, responder) const;
  // api_leagues.cpp
  void create_league(const request&, const route_match&, responder) const;
  void list_leagues(const request&, const route_match&, responder) const;
  void get_league(const request&, const route_match&, responder) const;
  void enter_league(const request&, const route_match&, responder) const;
  // api_editor.cpp
  void validate_model(const request&, const route_match&, responder) const;
  // A preview or evaluation the sandbox did not play: 500 for an error, else
  // 503 busy (Retry-After `busy_retry_after`) or stopping (Retry-After 30).
  static reply sandbox_refusal(const request& shape, bouts::sandbox_failure failure,
                               const std::string& message, const char* busy_retry_after);
  void preview(const request&, const route_match&, responder) const;
  // api_evaluate.cpp
  void evaluate(const request&, const route_match&, responder) const;
  // The per-account limit of `limiter` for `who`: the 429 to answer, or
  // nothing (the admin is not limited).
  std::optional<reply> over_account_rate(const request& req, const identity& who,
                                         account_rate_limiter& limiter, const std::string& what,
                                         int per, const char* period) const;
  // api_ops.cpp
  void healthz(const request&, const route_match&, responder) const;
  void get_metrics(const request&, const route_match&, responder) const;
  void get_openapi(const request&, const route_match&, responder) const;
  void static_file(const request&, const route_match&, responder) const;

  services s_;
  router router_;
  // Per-account limits (per-address ones are at the edge): a preview with a
  // token, an evaluation. Thread-safe; mutable because handlers are const.
  mutable account_rate_limiter account_previews_;
  mutable account_rate_limiter account_evaluations_;
  std::atomic<bool> stopping_{false};
};

}  // namespace soda::server::http
