// The server's settings, from flags or their SODASUMO_* environment variables
// (a flag wins). Parsing is separate from running so tests build configs
// directly. Documented in docs/server.md.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "import/import_settings.hpp"
#include "soda/vector_kernels.hpp"
#include "ladder/ladder_settings.hpp"
#include "storage/models.hpp"

namespace soda::server {

// What a process does in a fleet on one PostgreSQL database (docs/scale.md).
enum class node_role {
  all,     // everything: the default, and the only role on SQLite
  api,     // serves the API, the web client and viewers; plays no queued bouts
  worker,  // plays bouts and runs the matchmaker and the league scheduler (one node
           // of the fleet at a time each); serves only /healthz and /metrics
};
std::string_view to_string(node_role r);

struct config {
  std::string listen = "127.0.0.1:8080";  // host:port; port 0 picks a free one
  std::string database = "sodasumo.db";  // a SQLite path or a postgresql:// URL
  int db_connections = 8;                 // PostgreSQL sessions (SQLite: one)
  node_role role = node_role::all;
  std::string node_name;                  // names this process's bout leases; empty: the host's name
  int pending_matches = 0;  // ladder matches booked ahead; 0: 2 per worker thread, 32 on PostgreSQL
  std::chrono::seconds lease{30};         // a claimed bout is another node's to play this long after
                                          // its player's last renewal (every third of it)
  int workers = 0;     // bout threads; 0 = cores - 1, at least 1
  int io_threads = 0;  // HTTP threads; 0 = min(cores, 2)
  std::string web_root;  // static files for the web client; empty = none
  std::string log_level = "info";
  std::string admin_token;  // may retire any model; empty = no admin
  bool admin_token_from_argv = false;  // visible in `ps`: the app warns
  std::string seed_models;  // a folder of .xml files uploaded on start by the "house" account
  bool ladder = true;       // run matchmaking
  std::optional<std::string> port_file;  // write the bound port here once listening
  soda::vector_kernels vector_kernels = soda::vector_kernels::widest;

  ladder::ladder_settings ladder_settings;
  storage::upload_quota upload_quota;
  int max_queued_challenges = 20;  // per account, queued or running
  int max_live_bouts = 64;         // broadcast at once (docs/live.md)
  int max_viewers = 10000;         // WebSocket viewers at once
  int min_round_interval = 60;  // seconds: the shortest round interval a league may have
  int max_leagues_per_account = 5;  // open or running

  std::size_t max_body_bytes = 1 << 20;   // = the loader's file limit
  std::size_t max_header_bytes = 8 * 1024;
  std::chrono::seconds request_timeout{30};  // to read a request or write a response
  // Holds at least one limit-sized replay (about 93 MB): see replay_service.hpp.
  std::size_t replay_cache_bytes = std::size_t{256} << 20;
  int replay_workers = 1;  // replay threads, below the bout workers' priority
  int replay_queue = 16;   // distinct replays waiting; beyond: 503 busy
  // Previews and evaluations (bouts/sandbox.hpp): their own threads and queues.
  int preview_workers = 1;
  int preview_queue = 8;    // previews waiting; beyond: 503 busy
  int evaluate_workers = 1;  // at nice 10, below the bout workers
  int evaluate_queue = 2;    // evaluations waiting; beyond: 503 busy
  int account_previews_per_minute = 30;  // per account (a preview with a token)
  int evaluations_per_hour = 60;         // per account
  int max_bout_attempts = 3;  // claims of a bout whose runs crashed the server, then failed
  bool synchronous_full = false;  // SQLite synchronous=FULL instead of NORMAL (docs/server.md)
  // How long a write waits for another process's lock on the database before 503 busy.
  std::chrono::milliseconds busy_timeout{5000};

  // Abuse limits at the edge, per client address (http/rate_limiter.hpp,
  // http/connection_limiter.hpp). Tests lower them per server instance.
  int max_connections = 0;  // in total; 0 = the file limit less a reserve
  int max_connections_per_address = 64;
  int accounts_per_hour = 20;       // account creations per address, a bucket of this size
  int costly_per_minute = 120;      // uploads, challenges, replays, leagues, WebSocket upgrades, ...
  int previews_per_minute = 10;     // previews without a token, per address
  int rate_table_size = 16384;      // addresses each limiter remembers (least recent evicted)
  std::string trusted_proxy;        // an address whose X-Forwarded-For is believed; empty = none

  // POST /api/models/import (import/import_service.hpp): off until hosts are listed.
  import::import_settings imports;

  int resolved_workers() const;
  int resolved_io_threads() const;
};

// Parses argv. Returns the config, or nothing after printing help or an
// error (exit_code tells which: 0 help/version, 2 bad usage).
std::optional<config> parse_config(int argc, const char* const* argv, int& exit_code);

}  // namespace soda::server
