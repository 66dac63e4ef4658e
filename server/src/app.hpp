// The server as one object: storage, the worker pool, the caches, the api and
// the listener, wired in dependency order and torn down in reverse. Tests run
// it in-process; main.cpp runs it until SIGINT or SIGTERM.
//
// Components do not call each other after a write: the writer publishes an
// event (events/events.hpp) and the subscriptions, all made in one place
// (wire_events, in the constructor, before anything publishes), decide who
// hears it. Every part is given what it uses at construction.
//
// Shutdown: stop accepting, stop the league scheduler (so no league bouts are
// queued for stopping workers), let each worker finish the bout in its hands
// (or its lease's end puts it back in the queue), hand back the leases still
// held, then stop the IO threads. Exit 0.
// Queued replays, previews and evaluations are not waited for: they are
// answered 503 `stopping`, and one being computed is cancelled at its next frame.
#pragma once

#include <memory>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "bouts/lease_keeper.hpp"
#include "bouts/model_cache.hpp"
#include "bouts/replay_cache.hpp"
#include "bouts/replay_queue.hpp"
#include "bouts/replay_service.hpp"
#include "bouts/sandbox.hpp"
#include "bouts/worker_pool.hpp"
#include "config.hpp"
#include "events/bus.hpp"
#include "events/postgres_relay.hpp"
#include "fd_limit.hpp"
#include "http/api.hpp"
#include "http/edge_limits.hpp"
#include "http/listener.hpp"
#include "import/import_service.hpp"
#include "ladder/ladder_cache.hpp"
#include "ladder/ladder_service.hpp"
#include "leagues/league_scheduler.hpp"
#include "live/live_service.hpp"
#include "metrics.hpp"
#include "storage/database.hpp"
#include "storage/node_lock.hpp"

namespace soda::server {

class app {
 public:
  // Opens and migrates the database, uploads the seed models and binds the
  // port. Throws std::runtime_error (with a plain sentence) on failure.
  explicit app(config c);
  ~app();
  app(const app&) = delete;
  app& operator=(const app&) = delete;

  unsigned short port() const { return port_; }
  // Serves until stop() or a signal (when `handle_signals`). Returns the exit code.
  int run(bool handle_signals = true);
  // Starts a graceful stop; safe from any thread, more than once.
  void stop();

  storage::database& database() { return *db_; }

 private:
  void wire_events();
  void seed(const std::string& folder);
  // Books ladder matches up to `pending` if this node runs the matchmaker.
  int book_ladder(int pending);
  void shutdown();

  config config_;
  file_limit files_;  // raised before anything opens a file
  std::unique_ptr<storage::database> db_;
  metrics metrics_;
  events::bus events_;
  ladder::ladder_service ladder_service_;
  ladder::ladder_cache ladder_;
  bouts::model_cache models_;
  bouts::replay_cache replay_cache_;
  bouts::replay_queue replay_queue_;
  bouts::replay_service replays_;
  bouts::replay_queue preview_queue_;
  bouts::replay_queue evaluate_queue_;
  bouts::sandbox sandbox_;
  boost::asio::io_context ioc_;
  live::live_service live_;  // before the pool, which hands it live bouts
  bouts::lease_keeper leases_;  // before the pool, whose claims it renews
  storage::node_lock matchmaker_lock_;  // on a fleet, one node books ladder matches
  storage::node_lock scheduler_lock_;   // and one runs the league scheduler
  bouts::worker_pool pool_;
  leagues::league_scheduler leagues_;
  import::import_service imports_;
  http::api api_;
  http::edge_limits edge_;
  std::shared_ptr<http::listener> listener_;
  std::unique_ptr<events::postgres_relay> relay_;  // on a shared database only
  boost::asio::signal_set signals_;
  boost::asio::steady_timer stop_timer_;
  unsigned short port_ = 0;
  std::once_flag stopping_;
  std::thread stopper_;
};

// "host:port" to an endpoint; throws std::runtime_error on a malformed address.
boost::asio::ip::tcp::endpoint parse_listen_address(const std::string& text);

}  // namespace soda::server
