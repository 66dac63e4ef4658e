#include "config.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <boost/asio/ip/address.hpp>

#include "soda/bout.hpp"
#include "soda/ruleset.hpp"

namespace soda::server {
namespace {

// "a.example, B.example." -> {"a.example", "b.example"}
std::vector<std::string> host_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const auto comma = std::min(text.find(',', at), text.size());
    auto item = text.substr(at, comma - at);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(import::normalise_host(item));
    at = comma + 1;
  }
  return out;
}

int cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

}  // namespace

std::string_view to_string(node_role r) {
  switch (r) {
    case node_role::all: return "all";
    case node_role::api: return "api";
    case node_role::worker: return "worker";
  }
  return "all";
}

int config::resolved_workers() const { return workers > 0 ? workers : std::max(1, cores() - 1); }
int config::resolved_io_threads() const { return io_threads > 0 ? io_threads : std::min(cores(), 2); }

std::optional<config> parse_config(int argc, const char* const* argv, int& exit_code) {
  config c;
  CLI::App app{"sodasumo-server: the SodaSumo tournament server (REST + WebSocket)",
               "sodasumo-server"};
  app.set_version_flag("--version", "sodasumo-server 0.1.0");
  std::string port_file;
  int quota_minutes = 60;
  int request_timeout = 30;
  std::string ruleset(to_string(c.ladder_settings.ruleset));
  app.add_option("--listen", c.listen, "Address and port to listen on (port 0: any free port)")
      ->envname("SODASUMO_LISTEN")
      ->capture_default_str();
  app.add_option("--db", c.database,
                 "SQLite database file, or a postgresql:// URL; created or migrated on start")
      ->envname("SODASUMO_DB")
      ->capture_default_str();
  app.add_option("--db-connections", c.db_connections,
                 "PostgreSQL sessions this process opens (SQLite always uses one)")
      ->envname("SODASUMO_DB_CONNECTIONS")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  std::string role(to_string(c.role));
  app.add_option("--role", role,
                 "all, api (serves the API; plays no queued bouts) or worker (plays bouts, runs the "
                 "matchmaker and league scheduler; serves only /healthz and /metrics)")
      ->envname("SODASUMO_ROLE")
      ->check(CLI::IsMember({"all", "api", "worker"}))
      ->capture_default_str();
  app.add_option("--node-name", c.node_name,
                 "This process's name in bout leases (default: the host's name; a process id and "
                 "a random suffix are added)")
      ->envname("SODASUMO_NODE_NAME")
      ->check([](const std::string& name) -> std::string {
        const bool printable = std::all_of(name.begin(), name.end(), [](char ch) { return ch > ' ' && ch < 127; });
        return name.size() <= 64 && printable ? "" : "a node name is 1 to 64 printable ASCII characters, no spaces";
      });
  int lease_seconds = static_cast<int>(c.lease.count());
  app.add_option("--lease-seconds", lease_seconds,
                 "How long a bout stays a stopped or unreachable worker's before another takes it")
      ->envname("SODASUMO_LEASE_SECONDS")
      ->check(CLI::Range(3, 3600))
      ->capture_default_str();
  app.add_option("--pending-matches", c.pending_matches,
                 "Ladder matches the matchmaker keeps booked ahead (0: 2 per worker thread; on PostgreSQL, "
                 "where one matchmaker books for every worker of the fleet, 32)")
      ->envname("SODASUMO_PENDING_MATCHES")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app.add_option("--workers", c.workers, "Bout worker threads (0: cores - 1, at least 1)")
      ->envname("SODASUMO_WORKERS")
      ->check(CLI::Range(0, 256));
  app.add_option("--io-threads", c.io_threads, "HTTP/WebSocket threads (0: up to 2)")
      ->envname("SODASUMO_IO_THREADS")
      ->check(CLI::Range(0, 64));
  app.add_option("--web-root", c.web_root, "Folder of the web client's static files")
      ->envname("SODASUMO_WEB_ROOT");
  app.add_option("--log-level", c.log_level, "trace, debug, info, warn, error or off")
      ->envname("SODASUMO_LOG_LEVEL")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.add_option("--admin-token", c.admin_token,
                 "Token that may retire any model (visible in ps: prefer the file or the variable)")
      ->envname("SODASUMO_ADMIN_TOKEN");
  std::string admin_token_file;
  app.add_option("--admin-token-file", admin_token_file,
                 "File whose first line is the admin token")
      ->envname("SODASUMO_ADMIN_TOKEN_FILE")
      ->check(CLI::ExistingFile);
  app.add_option("--seed-models", c.seed_models,
                 "Folder of .xml models the house account uploads on start (skips duplicates)")
      ->envname("SODASUMO_SEED_MODELS");
  app.add_flag("!--no-ladder", c.ladder, "Do not schedule ladder matches")
      ->envname("SODASUMO_NO_LADDER");
  app.add_option("--port-file", port_file, "Write the port the server listens on to this file");
  app.add_option("--ruleset", ruleset, "Rule set of ladder bouts")
      ->envname("SODASUMO_RULESET")
      ->check(CLI::IsMember({"classic", "arena"}))
      ->capture_default_str();
  app.add_option("--seconds", c.ladder_settings.seconds, "Length of ladder bouts in seconds")
      ->envname("SODASUMO_SECONDS")
      ->check(CLI::Range(1, max_bout_seconds))
      ->capture_default_str();
  app.add_option("--placement-matches", c.ladder_settings.placement_matches,
                 "Facts a model needs to stop being provisional")
      ->envname("SODASUMO_PLACEMENT_MATCHES")
      ->check(CLI::Range(0, 50))
      ->capture_default_str();
  app.add_option("--upload-quota", c.upload_quota.models, "Uploads per account per quota window")
      ->envname("SODASUMO_UPLOAD_QUOTA")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--quota-window", quota_minutes, "Quota window in minutes")
      ->envname("SODASUMO_QUOTA_WINDOW")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-queued-challenges", c.max_queued_challenges,
                 "Challenges an account may have queued or running")
      ->envname("SODASUMO_MAX_QUEUED_CHALLENGES")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-live-bouts", c.max_live_bouts, "Bouts broadcast live at once")
      ->envname("SODASUMO_MAX_LIVE_BOUTS")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--max-viewers", c.max_viewers, "WebSocket viewers at once")
      ->envname("SODASUMO_MAX_VIEWERS")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--min-round-interval", c.min_round_interval,
                 "Shortest round interval a league may have, in seconds")
      ->envname("SODASUMO_MIN_ROUND_INTERVAL")
      ->check(CLI::Range(0, 7 * 86400))
      ->capture_default_str();
  app.add_option("--max-leagues-per-account", c.max_leagues_per_account,
                 "Open or running leagues an account may have")
      ->envname("SODASUMO_MAX_LEAGUES_PER_ACCOUNT")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--request-timeout", request_timeout,
                 "Seconds allowed to read a request or write a response")
      ->envname("SODASUMO_REQUEST_TIMEOUT")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  int replay_cache_mb = 256;
  app.add_option("--replay-cache-mb", replay_cache_mb,
                 "MiB of recent replays kept (at least 128: one limit-sized replay fits)")
      ->envname("SODASUMO_REPLAY_CACHE_MB")
      ->check(CLI::Range(128, 1 << 20))
      ->capture_default_str();
  app.add_option("--replay-workers", c.replay_workers,
                 "Replay threads, at a lower OS priority than the bout workers")
      ->envname("SODASUMO_REPLAY_WORKERS")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--replay-queue", c.replay_queue,
                 "Distinct replays that may wait; beyond that, 503 busy with Retry-After")
      ->envname("SODASUMO_REPLAY_QUEUE")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--preview-workers", c.preview_workers,
                 "Threads that play previews (POST /api/preview), at the bout workers' priority")
      ->envname("SODASUMO_PREVIEW_WORKERS")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--preview-queue", c.preview_queue,
                 "Previews that may wait; beyond that, 503 busy with Retry-After")
      ->envname("SODASUMO_PREVIEW_QUEUE")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--previews-per-minute", c.previews_per_minute,
                 "Previews without a token per client address per minute")
      ->envname("SODASUMO_PREVIEWS_PER_MINUTE")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--account-previews-per-minute", c.account_previews_per_minute,
                 "Previews with a token per account per minute")
      ->envname("SODASUMO_ACCOUNT_PREVIEWS_PER_MINUTE")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--evaluate-workers", c.evaluate_workers,
                 "Threads that play evaluations (POST /api/evaluate), below the bout workers' priority")
      ->envname("SODASUMO_EVALUATE_WORKERS")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--evaluate-queue", c.evaluate_queue,
                 "Evaluations that may wait; beyond that, 503 busy with Retry-After")
      ->envname("SODASUMO_EVALUATE_QUEUE")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--evaluations-per-hour", c.evaluations_per_hour, "Evaluations per account per hour")
      ->envname("SODASUMO_EVALUATIONS_PER_HOUR")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--max-bout-attempts", c.max_bout_attempts,
                 "Times a bout may be claimed by processes that crashed before it is failed")
      ->envname("SODASUMO_MAX_BOUT_ATTEMPTS")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  int busy_timeout_ms = static_cast<int>(c.busy_timeout.count());
  app.add_option("--busy-timeout", busy_timeout_ms,
                 "Milliseconds a write waits for another process's lock on the database before 503 busy")
      ->envname("SODASUMO_BUSY_TIMEOUT")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  std::string synchronous = "normal";
  app.add_option("--synchronous", synchronous,
                 "SQLite synchronous mode: normal (may lose the last commits on power loss) or full")
      ->envname("SODASUMO_SYNCHRONOUS")
      ->check(CLI::IsMember({"normal", "full"}))
      ->capture_default_str();
  app.add_option("--max-connections", c.max_connections,
                 "Open connections in total (0: the file limit less a reserve)")
      ->envname("SODASUMO_MAX_CONNECTIONS")
      ->check(CLI::Range(0, 10000000))
      ->capture_default_str();
  app.add_option("--max-connections-per-address", c.max_connections_per_address,
                 "Open connections per client address")
      ->envname("SODASUMO_MAX_CONNECTIONS_PER_ADDRESS")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--accounts-per-hour", c.accounts_per_hour, "Accounts created per client address per hour")
      ->envname("SODASUMO_ACCOUNTS_PER_HOUR")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--costly-per-minute", c.costly_per_minute,
                 "Uploads, challenges, replays, league writes and WebSocket upgrades per client address per minute")
      ->envname("SODASUMO_COSTLY_PER_MINUTE")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--rate-table-size", c.rate_table_size,
                 "Client addresses each rate limit remembers (the least recent are forgotten)")
      ->envname("SODASUMO_RATE_TABLE_SIZE")
      ->check(CLI::Range(16, 10000000))
      ->capture_default_str();
  app.add_option("--trusted-proxy", c.trusted_proxy,
                 "Address of a proxy whose X-Forwarded-For names the client")
      ->envname("SODASUMO_TRUSTED_PROXY");
  std::string import_hosts;
  std::string import_private_hosts;
  int import_timeout = 10;
  app.add_option("--import-hosts", import_hosts,
                 "Comma-separated hosts POST /api/models/import may fetch from (empty: import is off)")
      ->envname("SODASUMO_IMPORT_HOSTS");
  app.add_option("--import-private-hosts", import_private_hosts,
                 "Comma-separated hosts of --import-hosts that may resolve to loopback or private addresses")
      ->envname("SODASUMO_IMPORT_PRIVATE_HOSTS");
  app.add_option("--import-url-template", c.imports.url_template,
                 "URL for {\"ref\": \"user/model\"} imports, with {user} and {model}")
      ->envname("SODASUMO_IMPORT_URL_TEMPLATE");
  app.add_option("--import-concurrency", c.imports.max_concurrent, "Imports fetched at once; beyond: 503")
      ->envname("SODASUMO_IMPORT_CONCURRENCY")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--import-timeout", import_timeout, "Seconds an import may take, redirects included")
      ->envname("SODASUMO_IMPORT_TIMEOUT")
      ->check(CLI::Range(1, 60))
      ->capture_default_str();
  app.add_option("--import-ca-file", c.imports.ca_file,
                 "PEM file of CA certificates trusted for imports besides the system's")
      ->envname("SODASUMO_IMPORT_CA_FILE")
      ->check(CLI::ExistingFile);
  std::string kernels = "widest";
  app.add_option("--vector-kernels", kernels,
                 "widest: AVX-512F where the CPU has it; baseline: SSE2 only (same results)")
      ->envname("SODASUMO_VECTOR_KERNELS")
      ->check(CLI::Validator(
          [](std::string& word) {
            return parse_vector_kernels(word) ? std::string() : "'" + word + "' is not widest or baseline";
          },
          "widest|baseline"))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (105 for a bad value, ...) become the one usage code.
    exit_code = app.exit(e, std::cout, std::cerr) == 0 ? 0 : 2;
    return std::nullopt;
  }
  if (!port_file.empty()) c.port_file = port_file;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--admin-token") == 0 || std::strncmp(argv[i], "--admin-token=", 14) == 0) {
      c.admin_token_from_argv = true;
    }
  }
  if (!admin_token_file.empty()) {
    std::ifstream in(admin_token_file);
    std::string line;
    std::getline(in, line);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) {
      std::cerr << "sodasumo-server: the admin token file " << admin_token_file
                << " is empty or unreadable.\n";
      exit_code = 2;
      return std::nullopt;
    }
    c.admin_token = line;
    c.admin_token_from_argv = false;
  }
  if (!c.trusted_proxy.empty()) {
    boost::system::error_code ec;
    boost::asio::ip::make_address(c.trusted_proxy, ec);
    if (ec) {
      std::cerr << "sodasumo-server: --trusted-proxy " << c.trusted_proxy << " is not an IP address.\n";
      exit_code = 2;
      return std::nullopt;
    }
  }
  c.role = role == "api" ? node_role::api : role == "worker" ? node_role::worker : node_role::all;
  if (c.role != node_role::all && !c.database.starts_with("postgresql://") &&
      !c.database.starts_with("postgres://")) {
    std::cerr << "sodasumo-server: --role " << to_string(c.role)
              << " needs a postgresql:// database; a SQLite file is one process's, which runs every role.\n";
    exit_code = 2;
    return std::nullopt;
  }
  c.imports.hosts.allowed = host_list(import_hosts);
  c.imports.hosts.private_allowed = host_list(import_private_hosts);
  for (const auto& host : c.imports.hosts.private_allowed) {
    if (!c.imports.hosts.allows(host)) {
      std::cerr << "sodasumo-server: --import-private-hosts lists " << host
                << ", which is not on --import-hosts; list it on both.\n";
      exit_code = 2;
      return std::nullopt;
    }
  }
  if (!c.imports.url_template.empty()) {
    if (const auto problem = import::check_url_template(c.imports.url_template); !problem.empty()) {
      std::cerr << "sodasumo-server: --import-url-template " << c.imports.url_template
                << " is not usable: " << problem << ".\n";
      exit_code = 2;
      return std::nullopt;
    }
  }
  c.imports.timeout = std::chrono::seconds(import_timeout);
  c.replay_cache_bytes = static_cast<std::size_t>(replay_cache_mb) << 20;
  c.synchronous_full = synchronous == "full";
  c.busy_timeout = std::chrono::milliseconds(busy_timeout_ms);
  c.lease = std::chrono::seconds(lease_seconds);
  c.vector_kernels = *parse_vector_kernels(kernels);
  c.upload_quota.window = std::chrono::minutes(quota_minutes);
  c.ladder_settings.ruleset = *parse_ruleset(ruleset);
  c.request_timeout = std::chrono::seconds(request_timeout);
  exit_code = 0;
  return c;
}

}  // namespace soda::server
