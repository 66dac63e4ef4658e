// libFuzzer target: arbitrary bytes as an HTTP/1.1 request, through the
// server's own request handling, in-process: Beast's request parser (with the
// server's body and header limits), the real router and http::api over a real
// database on a temporary SQLite file, and the reply serialised as it would be
// written to the socket.
//
// A finding is anything that escapes: an exception out of api::handle or
// api::websocket_target (they must answer every request, errors included),
// a crash or a sanitizer report, a request answered twice, or a reply whose
// JSON body does not parse or is not UTF-8. The store starts with one
// account (token sst_fuzz, in http.dict), the admin token "fuzz-admin", one
// model and one queued bout, so the dictionary's routes reach real rows.
// Workers never start: no bout is played, and state grows only by what the
// requests themselves write (accounts, models, bouts, leagues).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "bouts/bout_runner.hpp"
#include "bouts/model_cache.hpp"
#include "bouts/replay_cache.hpp"
#include "bouts/replay_queue.hpp"
#include "bouts/replay_service.hpp"
#include "bouts/sandbox.hpp"
#include "bouts/worker_pool.hpp"
#include "events/bus.hpp"
#include "config.hpp"
#include "http/api.hpp"
#include "import/import_service.hpp"
#include "ladder/ladder_cache.hpp"
#include "ladder/ladder_service.hpp"
#include "live/live_service.hpp"
#include "metrics.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"
#include "storage/accounts.hpp"
#include "storage/bouts.hpp"
#include "storage/database.hpp"
#include "storage/models.hpp"
#include "tokens.hpp"
#include "utc_time.hpp"

namespace {

namespace beast = boost::beast;
namespace http = soda::server::http;
namespace srv = soda::server;

[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "invariant violated: %s\n%s\n", what, soda::escape_utf8(detail).c_str());
  __builtin_trap();
}

// The server's parts, as app wires them, minus the listener and threads.
struct harness {
  std::filesystem::path dir;
  srv::config settings;
  std::unique_ptr<srv::storage::database> db;
  srv::metrics stats;
  srv::events::bus events;
  srv::ladder::ladder_service ladder_facts;
  srv::ladder::ladder_cache ladder;
  srv::bouts::model_cache models;
  srv::bouts::lease_keeper leases;  // never started: the pool plays nothing here
  srv::bouts::worker_pool pool;
  srv::bouts::replay_cache replay_cache;
  srv::bouts::replay_queue replay_queue;
  srv::bouts::replay_service replays;
  srv::bouts::replay_queue preview_queue;
  srv::bouts::replay_queue evaluate_queue;
  srv::bouts::sandbox sandbox;
  boost::asio::io_context ioc;
  srv::import::import_service imports;
  srv::live::live_service live;
  http::api api;

  static std::filesystem::path make_dir() {
    auto d = std::filesystem::temp_directory_path() /
             ("soda-http-fuzz-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }
  static srv::config make_config(const std::filesystem::path& d) {
    srv::config c;
    c.database = (d / "fuzz.db").string();
    c.admin_token = "fuzz-admin";
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    return c;
  }

  harness()
      : dir(make_dir()),
        settings(make_config(dir)),
        db(srv::storage::database::open(settings.database)),
        stats(http::api::route_names()),
        ladder_facts(*db, settings.ladder_settings, events,
                     {std::string(srv::bouts::engine_version), false, {}, {}, {}}),
        ladder(*db, settings.ladder_settings.placement_matches, nullptr),
        models(*db, events),
        leases(*db, events, {"fuzz/1/00000000"}, [] { return false; }),
        pool(*db, models, stats, events, leases, {1, false, 0, 3}, nullptr, nullptr),
        replay_cache(1 << 20),
        replay_queue({1, 16, 10}),  // never started: the store has no finished bout to replay
        replays(*db, models, replay_queue, replay_cache),
        // Room for no job: a preview or an evaluation that passes every check
        // is refused 503 busy inline, so each request is answered before
        // LLVMFuzzerTestOneInput returns.
        preview_queue({1, 0, 0}),
        evaluate_queue({1, 0, 10}),
        sandbox(models, preview_queue, evaluate_queue),
        imports(settings.imports),  // no --import-hosts: imports are refused before any fetch
        live(ioc, *db, replays, stats, {4, 16}),
        api({settings, *db, ladder, pool, replays, stats, live, ladder_facts, imports, sandbox, events}) {
    namespace storage = srv::storage;
    const auto account =
        db->write(storage::accounts::create, std::string("fuzzer"), srv::token_hash("sst_fuzz"));
    const std::string xml = SODA_FUZZ_SEED_MODEL;
    std::ifstream in(xml, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const auto loaded = soda::load_model(text.str());
    if (!account || !loaded) violated("the harness could not seed its store", xml);
    const storage::new_model nm{account->id, "seed", text.str(), soda::canonical_hash(*loaded),
                                static_cast<int>(loaded->masses.size()), static_cast<int>(loaded->springs.size()),
                                static_cast<int>(loaded->muscles.size())};
    const auto seeded =
        db->write(storage::models::insert, nm, std::nullopt, settings.ladder_settings.prior(), srv::utc_now());
    const auto& m = std::get<srv::storage::model_record>(seeded);
    srv::storage::bout_spec spec;
    spec.kind = storage::bout_kind::challenge;
    spec.ruleset = soda::ruleset::arena;
    spec.left_id = m.id;
    spec.right_id = m.id;
    db->write(storage::bouts::insert, storage::new_bout{spec, storage::priority_challenge}, srv::utc_now_text());
    ladder_facts.start();
  }
  ~harness() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

harness& instance() {
  static harness* h = [] {
    spdlog::set_level(spdlog::level::off);  // every refusal would be logged
    return new harness();                   // never destroyed: libFuzzer exits from anywhere
  }();
  return *h;
}

// What the session would write, as bytes.
std::string serialise(http::reply& r) {
  std::string out;
  beast::error_code ec;
  while (!r.message.is_done()) {
    const auto buffers = r.message.prepare(ec);
    if (ec) violated("a reply does not serialise", ec.message());
    out += beast::buffers_to_string(buffers);
    r.message.consume(beast::buffer_bytes(buffers));
  }
  return out;
}

void check_reply(http::reply& r) {
  const std::string wire = serialise(r);
  const auto split = wire.find("\r\n\r\n");
  if (split == std::string::npos) violated("a reply has no end of header", wire);
  const std::string head = wire.substr(0, split);
  const std::string body = wire.substr(split + 4);
  if (head.find("Content-Type: application/json") != std::string::npos && !body.empty()) {
    if (!soda::valid_utf8(body)) violated("a JSON reply is not UTF-8", body);
    const auto j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_discarded()) violated("a JSON reply does not parse", body);
    if (r.status >= 400 && !j.contains("error")) violated("an error reply has no error object", body);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& h = instance();
  beast::http::request_parser<beast::http::string_body> parser;
  parser.body_limit(h.settings.max_body_bytes);
  parser.header_limit(static_cast<std::uint32_t>(h.settings.max_header_bytes));
  parser.eager(true);
  beast::error_code ec;
  parser.put(boost::asio::buffer(data, size), ec);
  if (!ec && !parser.is_done()) parser.put_eof(ec);
  if (ec || !parser.is_done()) return 0;  // the session answers these itself, with fixed text
  auto req = parser.release();
  const auto match = h.api.routes().find(req.method(), req.target());
  if (beast::websocket::is_upgrade(req)) {
    auto target = h.api.websocket_target(req, match);
    if (auto* refused = std::get_if<http::reply>(&target)) check_reply(*refused);
    return 0;  // an admitted viewer's ticket is released here
  }
  int answers = 0;
  h.api.handle(req, match, [&answers](http::reply r) {
    if (++answers > 1) violated("a request was answered twice", "");
    check_reply(r);
  });
  // Replays of finished bouts answer from a worker; this store has none, the
  // sandbox queues hold nothing and imports are off, so every answer is in by now.
  if (answers != 1) violated("a request was not answered", std::string(req.target()));
  return 0;
}
