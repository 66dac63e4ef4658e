#include "app.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <boost/asio/executor_work_guard.hpp>
#include <spdlog/spdlog.h>

#include "bouts/bout_runner.hpp"
#include "http/handler_guard.hpp"
#include "http/in_flight.hpp"
#include "ladder/match_completion.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"
#include "soda/vector_kernels.hpp"
#include "storage/accounts.hpp"
#include "storage/bouts.hpp"
#include "storage/models.hpp"
#include "storage/postgres/migrations.hpp"
#include "tokens.hpp"
#include "utc_time.hpp"

namespace soda::server {

namespace net = boost::asio;

namespace {

ladder::service_settings ladder_service_settings(const config& c, std::function<bool()> writes_back) {
  ladder::service_settings s;
  s.writes_back = std::move(writes_back);
  s.engine_version = std::string(bouts::engine_version);
  s.booking = c.ladder;
  s.matchmaking.established_facts = c.ladder_settings.placement_matches;
  s.fit.prior_sd = c.ladder_settings.initial_uncertainty;
  return s;
}

}  // namespace

net::ip::tcp::endpoint parse_listen_address(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) {
    throw std::runtime_error("the listen address '" + text + "' is not host:port");
  }
  auto host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  const auto port_text = text.substr(colon + 1);
  boost::system::error_code ec;
  const auto address = net::ip::make_address(host.empty() ? "0.0.0.0" : host, ec);
  if (ec) throw std::runtime_error("the listen address '" + text + "' has no valid IP address");
  int port = -1;
  try {
    std::size_t used = 0;
    port = std::stoi(port_text, &used);
    if (used != port_text.size()) port = -1;
  } catch (const std::exception&) {
    port = -1;
  }
  if (port < 0 || port > 65535) throw std::runtime_error("the listen address '" + text + "' has no valid port");
  return {address, static_cast<unsigned short>(port)};
}

namespace {

http::edge_settings edge_settings_for(const config& c, const file_limit& files) {
  http::edge_settings e;
  e.accounts_per_hour = c.accounts_per_hour;
  e.costly_per_minute = c.costly_per_minute;
  e.previews_per_minute = c.previews_per_minute;
  e.rate_table_size = c.rate_table_size;
  e.max_connections = connection_cap(files, c.max_connections);
  e.max_connections_per_address = c.max_connections_per_address;
  if (!c.trusted_proxy.empty()) e.trusted_proxy = net::ip::make_address(c.trusted_proxy);
  return e;
}

}  // namespace

app::app(config c)
    : config_(std::move(c)),
      files_(raise_file_limit()),
      db_(storage::database::open(config_.database, storage::embedded_migrations(),
                                  {static_cast<std::size_t>(config_.db_connections)})),
      metrics_(http::api::route_names()),
      events_([this](std::string_view event, std::string_view what) {
        metrics_.record_handler_error(failure_source::event, false);
        spdlog::error("a subscriber to {} failed: {}", event, what);
      }),
      ladder_service_(*db_, config_.ladder_settings, events_,
                      ladder_service_settings(config_,
                                              [this] {
                                                return config_.role != node_role::api && matchmaker_lock_.held();
                                              })),
      ladder_(*db_, config_.ladder_settings.placement_matches,
              [this] { return ladder_service_.progress_json(); }),
      models_(*db_, events_),
      replay_cache_(config_.replay_cache_bytes),
      replay_queue_({config_.replay_workers, config_.replay_queue, 10}),
      replays_(*db_, models_, replay_queue_, replay_cache_),
      preview_queue_({config_.preview_workers, config_.preview_queue, 0}),
      evaluate_queue_({config_.evaluate_workers, config_.evaluate_queue, 10}),
      sandbox_(models_, preview_queue_, evaluate_queue_),
      ioc_(config_.resolved_io_threads()),
      live_(ioc_, *db_, replays_, metrics_,
            {config_.max_live_bouts, config_.max_viewers, config_.role != node_role::worker,
             db_->shared() && config_.role != node_role::worker}),
      leases_(*db_, events_,
              {bouts::unique_holder(config_.node_name), config_.lease, db_->shared(), config_.max_bout_attempts,
               config_.ladder_settings.max_attempts},
              [this] { return pool_.holding() > 0; }),
      matchmaker_lock_(*db_, storage::postgres::matchmaker_lock_key, "matchmaker"),
      scheduler_lock_(*db_, storage::postgres::league_scheduler_lock_key, "league scheduler"),
      pool_(*db_, models_, metrics_, events_, leases_,
            {config_.resolved_workers(), true,
             config_.pending_matches > 0 ? config_.pending_matches : db_->shared() ? 32 : 0,
             config_.ladder_settings.max_attempts},
            &live_,
            [this](int pending) { return book_ladder(pending); }),
      leagues_(*db_, events_, [this] { return scheduler_lock_.held(); }),
      imports_(config_.imports),
      api_({config_, *db_, ladder_, pool_, replays_, metrics_, live_, ladder_service_, imports_,
            sandbox_, events_}),
      edge_(edge_settings_for(config_, files_)),
      signals_(ioc_),
      stop_timer_(ioc_) {
  // Other nodes hear of this node's writes, and this node of theirs.
  if (db_->shared()) {
    relay_ = std::make_unique<events::postgres_relay>(*db_, events_, config_.database, leases_.settings().holder);
  }
  wire_events();
  db_->set_synchronous_full(config_.synchronous_full);
  db_->set_busy_timeout(config_.busy_timeout);
  if (config_.admin_token_from_argv) {
    spdlog::warn("the admin token was given with --admin-token, which any local user can read in "
                 "ps; use --admin-token-file or SODASUMO_ADMIN_TOKEN");
  }
  spdlog::info("open files: soft limit {} (was {}), hard limit {}; at most {} connections, {} per address",
               files_.now, files_.before, files_.hard < 0 ? std::string("unlimited") : std::to_string(files_.hard),
               connection_cap(files_, config_.max_connections), config_.max_connections_per_address);
  spdlog::info("bout leases: holder {}, {} s", leases_.settings().holder, config_.lease.count());
  leases_.recover_at_start();
  if (!config_.seed_models.empty()) seed(config_.seed_models);
  ladder_service_.start();
  http::session_limits limits{config_.max_body_bytes, config_.max_header_bytes,
                              config_.request_timeout};
  try {
    listener_ = std::make_shared<http::listener>(ioc_, parse_listen_address(config_.listen), api_,
                                                 metrics_, limits, edge_);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + config_.listen + ": " + e.code().message());
  }
  port_ = listener_->local_endpoint().port();
  if (config_.port_file) {
    std::ofstream(*config_.port_file) << port_ << "\n";
  }
}

// Who hears what (docs/server.md, "Events"). Subscribers of one event run in
// the order below, on the publisher's thread (events/bus.hpp).
void app::wire_events() {
  using namespace events;
  // A fact, or a failed attempt: refit (here, on the worker that stored it).
  // On a fleet a worker that is not the matchmaker shows no ladder: it skips the fit.
  events_.subscribe<bout_stored>([this](const bout_stored& e) {
    if (!e.bout.match_id || !(e.match_completed || e.bout.status == storage::bout_status::failed)) return;
    if (config_.role == node_role::worker && !matchmaker_lock_.held()) return;
    ladder_service_.match_settled(*e.bout.match_id);
    // On a fleet the matchmaker books the next match now rather than when its
    // own workers next run dry, so the other nodes' workers do not wait on it.
    if (db_->shared() && config_.role != node_role::api) book_ladder(pool_.pending_target());
  });
  // Ends its broadcast, or hands its waiting viewers a replay.
  events_.subscribe<bout_stored>([this](const bout_stored& e) { live_.on_stored(e.bout); });
  // Another node's worker broadcasts a bout: this node plays it too and shows
  // it from the stored start (its own are shown already).
  events_.subscribe<broadcast_started>([this](const broadcast_started& e) { live_.adopt(e.bout); });
  events_.subscribe<bout_stored>([this](const bout_stored& e) {
    if (e.bout.spec.kind == storage::bout_kind::league) leagues_.notify();
  });
  events_.subscribe<ladder_changed>([this](const ladder_changed& e) {
    ladder_.invalidate();
    // Matches booked, here or by the matchmaker on another node: idle workers claim them now.
    if (e.change == ladder_change::booked) pool_.wake();
  });
  events_.subscribe<model_changed>([this](const model_changed& e) {
    if (e.change == model_change::natural_direction) return;  // no ranking or pairing changes
    ladder_service_.models_changed();
    ladder_.invalidate();
    pool_.wake();  // an idle worker books the new pairings
  });
  events_.subscribe<bouts_queued>([this](const bouts_queued&) { pool_.wake(); });
  // A league created or entered: a start that is due soon is not left to the poll.
  events_.subscribe<league_changed>([this](const league_changed& e) {
    if (e.change != league_change::advanced) leagues_.notify();
  });
}

app::~app() {
  stop();
  if (stopper_.joinable()) stopper_.join();
  imports_.join();  // its handlers use the api and the store
  leagues_.stop();
  replay_queue_.stop();
  preview_queue_.stop();
  evaluate_queue_.stop();
  pool_.stop();
  leases_.stop();
  if (relay_) relay_->stop();
}

int app::book_ladder(int pending) {
  bool taken = false;
  if (!matchmaker_lock_.held(&taken)) return 0;
  // Another node booked meanwhile: what this one knows is stale.
  if (taken) ladder_service_.models_changed();
  return ladder_service_.book(pending);
}

void app::seed(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (e.path().extension() == ".xml") files.push_back(e.path());
  }
  if (ec) throw std::runtime_error("cannot read the seed folder " + folder + ": " + ec.message());
  std::sort(files.begin(), files.end());
  auto house = db_->read(storage::accounts::by_name, std::string("house"));
  if (!house) house = db_->write(storage::accounts::create, std::string("house"), token_hash(new_token()));
  int added = 0;
  for (const auto& path : files) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const auto xml = text.str();
    auto loaded = load_model(xml);
    if (!loaded) {
      spdlog::warn("seed {}: {}", path.string(), loaded.error().to_string());
      continue;
    }
    // A file name is whatever bytes the file system holds: stored as UTF-8,
    // within the 64-byte limit of a name, like every other name.
    const auto name = std::string(truncate_utf8(repair_utf8(path.stem().string()), 64));
    storage::new_model m{house->id, name, xml, canonical_hash(*loaded),
                         static_cast<int>(loaded->masses.size()),
                         static_cast<int>(loaded->springs.size()),
                         static_cast<int>(loaded->muscles.size())};
    if (db_->read(storage::models::by_hash, m.hash)) continue;
    const auto inserted = db_->write(storage::models::insert, m, std::nullopt,
                                     config_.ladder_settings.prior(), utc_now());
    if (const auto* model = std::get_if<storage::model_record>(&inserted)) {
      events_.publish(events::model_changed{model->id, events::model_change::uploaded});
      ++added;
    }
  }
  spdlog::info("seed: {} of {} models in {} were new", added, files.size(), folder);
}

int app::run(bool handle_signals) {
  if (handle_signals) {
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
    signals_.async_wait([this](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      spdlog::info("signal {}: stopping", signal);
      stop();
    });
  }
  use_vector_kernels(config_.vector_kernels);  // before any bout starts
  // An api node plays no queued bouts and schedules nothing: its pool and
  // scheduler stay stopped (replays, previews and evaluations still run).
  const bool plays = config_.role != node_role::api;
  if (relay_) relay_->start();
  if (plays) pool_.start();
  leases_.start();
  replay_queue_.start();
  preview_queue_.start();
  evaluate_queue_.start();
  if (plays) leagues_.start();
  listener_->run();
  spdlog::info("sodasumo-server listening on {}:{} (role {}, {} workers, {} IO threads, {} ladder, {} kernels)",
               listener_->local_endpoint().address().to_string(), port_, to_string(config_.role),
               plays ? config_.resolved_workers() : 0, config_.resolved_io_threads(),
               to_string(config_.ladder_settings.ruleset), vector_kernels_in_use());
  // An exception out of a callback outside any request (a timer, a posted
  // job) would end the thread that ran it, and with it the process: log it,
  // count it, and rejoin (Asio allows run() again after a handler threw).
  const auto run_io = [this] {
    while (true) {
      try {
        ioc_.run();
        return;
      } catch (...) {
        http::report_failure(metrics_, failure_source::io, http::failure_kind::internal,
                             "IO thread callback", http::current_exception_text());
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = config_.resolved_io_threads();
  for (int i = 1; i < n; ++i) threads.emplace_back(run_io);
  run_io();
  for (auto& t : threads) t.join();
  if (stopper_.joinable()) stopper_.join();
  spdlog::info("sodasumo-server stopped");
  return 0;
}

void app::stop() {
  std::call_once(stopping_, [this] {
    // Once the listener is closed, the IO threads may find no work left (a
    // session waiting for a replay has no operation pending) and return
    // before the answers the stop gives are posted: keep them running until
    // the end below.
    auto keep_running = std::make_shared<net::executor_work_guard<net::io_context::executor_type>>(
        ioc_.get_executor());
    api_.set_stopping();
    listener_->stop();
    // Waiting for the workers blocks, so it happens off the IO threads.
    stopper_ = std::thread([this, keep_running] {
      // No new league bouts for workers that are stopping.
      leagues_.stop();
      // Broadcasts store their results now; workers that finish a live bout
      // after this store it straight away.
      live_.stop();
      // Queued replays, previews and evaluations are answered 503 now
      // rather than computed first.
      replay_queue_.stop();
      // So are imports being fetched.
      imports_.stop();
      preview_queue_.stop();
      evaluate_queue_.stop();
      pool_.stop();
      leases_.stop();
      matchmaker_lock_.release();
      scheduler_lock_.release();
      if (relay_) relay_->stop();  // after the last bout_stored is queued
      // The answers the stop gave (503 to queued replays) are posted to
      // their sessions; on a busy machine they may need longer than the
      // moment below to be taken up. Bounded: a stop takes at most 2 s more.
      for (int i = 0; i < 200 && http::requests_in_flight() > 0; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      // A moment for viewers' close frames to go out before the IO threads end.
      net::post(ioc_, [this, keep_running] {
        stop_timer_.expires_after(std::chrono::milliseconds(300));
        stop_timer_.async_wait([this, keep_running](const boost::system::error_code&) {
          keep_running->reset();
          signals_.cancel();
          ioc_.stop();
        });
      });
    });
  });
}

}  // namespace soda::server
