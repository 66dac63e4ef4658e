// preview_bench: issue 14's figure, the server's part of "a 10 s preview of a
// car-sized model, from request to the first frame on the canvas, in at most
// 300 ms". The real server runs in-process on loopback (its own temporary
// database); a plain socket client sends POST /api/preview and reads the
// answer as it arrives, stopping the clock once the header message and the
// first frame record have arrived and decode (soda::replay_stream_decoder):
// what the web player needs to draw frame 1. Baselines in the same run: a
// GET /healthz round trip, and the preview's computation alone, in-process
// (bouts::play_preview). Build in Release; report the medians.
//
//   preview_bench [--benchmark_repetitions=N]   (model: $SODA_PREVIEW_MODEL,
//   else ../shared/models/car.xml, else the largest model in models/)
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <span>
#include <variant>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

#include "app.hpp"
#include "bouts/sandbox_bouts.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/replay.hpp"
#include "storage/accounts.hpp"
#include "storage/models.hpp"
#include "utc_time.hpp"

namespace {

namespace fs = std::filesystem;
namespace net = boost::asio;
using clock_type = std::chrono::steady_clock;

fs::path preview_model_path() {
  if (const char* env = std::getenv("SODA_PREVIEW_MODEL")) return env;
  const fs::path car = fs::path(SODA_SHARED_MODELS) / "car.xml";
  if (fs::exists(car)) return car;
  fs::path largest;
  std::uintmax_t size = 0;
  for (const auto& e : fs::directory_iterator(SODA_PROJECT_MODELS)) {
    if (e.path().extension() == ".xml" && e.file_size() > size) {
      size = e.file_size();
      largest = e.path();
    }
  }
  return largest;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One server for the whole run.
struct bench_server {
  fs::path dir = fs::temp_directory_path() / ("preview_bench_" + std::to_string(::getpid()));
  std::unique_ptr<soda::server::app> app;
  std::thread thread;
  std::string xml = read_file(preview_model_path());
  long long stored_id = 0;

  bench_server() {
    fs::create_directories(dir);
    soda::server::config c;
    c.listen = "127.0.0.1:0";
    c.database = (dir / "bench.db").string();
    c.ladder = false;
    c.log_level = "warn";
    c.previews_per_minute = 1'000'000;  // the limits are not what is measured
    c.account_previews_per_minute = 1'000'000;
    c.costly_per_minute = 1'000'000;
    spdlog::set_level(spdlog::level::warn);
    app = std::make_unique<soda::server::app>(c);
    const auto m = soda::load_model(xml).value();
    namespace storage = soda::server::storage;
    const auto owner =
        app->database().write(storage::accounts::create, std::string("bench"), std::string("not a token's hash")).value();
    const storage::new_model nm{owner.id, "preview", xml, soda::canonical_hash(m), static_cast<int>(m.masses.size()),
                                static_cast<int>(m.springs.size()), static_cast<int>(m.muscles.size())};
    const auto stored = app->database().write(storage::models::insert, nm, std::nullopt,
                                              c.ladder_settings.prior(), soda::server::utc_now());
    stored_id = std::get<soda::server::storage::model_record>(stored).id;
    thread = std::thread([this] { app->run(false); });
  }
  ~bench_server() {
    app->stop();
    thread.join();
    app.reset();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  unsigned short port() const { return app->port(); }
};

bench_server& server() {
  static bench_server s;
  return s;
}

struct timed_answer {
  double first_frame = 0;  // seconds from send to the first frame decodable
  double whole = 0;        // to the last byte
  std::size_t bytes = 0;
};

// Sends one request on a fresh connection and reads the answer as it comes.
timed_answer send(const std::string& method, const std::string& target, const std::string& body,
                  bool replay) {
  net::io_context ioc;
  net::ip::tcp::socket sock(ioc);
  sock.connect({net::ip::make_address("127.0.0.1"), server().port()});
  sock.set_option(net::ip::tcp::no_delay(true));
  std::string req = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n";
  if (!body.empty()) req += "Content-Type: application/xml\r\n";
  req += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  const auto started = clock_type::now();
  net::write(sock, net::buffer(req));
  std::string in;
  std::size_t body_at = std::string::npos;
  timed_answer t;
  std::array<char, 65536> buf{};
  boost::system::error_code ec;
  while (true) {
    const auto n = sock.read_some(net::buffer(buf), ec);
    in.append(buf.data(), n);
    if (body_at == std::string::npos) {
      const auto end = in.find("\r\n\r\n");
      if (end != std::string::npos) {
        body_at = end + 4;
        if (in.compare(9, 3, "200") != 0) throw std::runtime_error("answer: " + in.substr(0, 200));
      }
    }
    if (t.first_frame == 0 && body_at != std::string::npos) {
      const auto bytes = std::span(reinterpret_cast<const std::uint8_t*>(in.data()) + body_at,
                                   in.size() - body_at);
      if (!replay) {
        t.first_frame = std::chrono::duration<double>(clock_type::now() - started).count();
      } else if (auto h = soda::replay_header_size(bytes); h && *h <= bytes.size()) {
        if (auto r = soda::replay_record_size(bytes.subspan(*h)); r && *h + *r <= bytes.size()) {
          soda::replay_stream_decoder d;
          if (!d.accept_header(bytes.first(*h)) || !d.accept_record(bytes.subspan(*h, *r)) || d.frame() != 1) {
            throw std::runtime_error("the first frame does not decode");
          }
          t.first_frame = std::chrono::duration<double>(clock_type::now() - started).count();
        }
      }
    }
    if (ec) break;
  }
  t.whole = std::chrono::duration<double>(clock_type::now() - started).count();
  t.bytes = body_at == std::string::npos ? 0 : in.size() - body_at;
  return t;
}

// POST /api/preview of the model: its XML as the body (a model being edited:
// its natural direction is computed on every request), or model=ID (stored:
// the model cache holds it and its direction after the first request).
void preview_first_frame(benchmark::State& state, bool stored) {
  auto& s = server();
  const std::string target =
      "/api/preview?seconds=10" + (stored ? "&model=" + std::to_string(s.stored_id) : std::string());
  const std::string body = stored ? std::string() : s.xml;
  if (stored) send("POST", target, body, true);  // warm the model cache
  std::size_t bytes = 0;
  double whole = 0;
  for (auto _ : state) {
    const auto t = send("POST", target, body, true);
    state.SetIterationTime(t.first_frame);
    bytes = t.bytes;
    whole += t.whole;
  }
  state.counters["replay_bytes"] = static_cast<double>(bytes);
  state.counters["last_byte_ms"] = 1e3 * whole / static_cast<double>(state.iterations());
}

void preview_of_xml(benchmark::State& state) { preview_first_frame(state, false); }
void preview_of_stored(benchmark::State& state) { preview_first_frame(state, true); }

// Baseline: a round trip that does no work.
void healthz(benchmark::State& state) {
  server();
  for (auto _ : state) state.SetIterationTime(send("GET", "/healthz", {}, false).whole);
}

// Baseline: the preview's computation alone, on this thread: the natural
// direction's solo run, the bout against nobody, the replay's recording.
void compute_only(benchmark::State& state) {
  const auto m = std::make_shared<const soda::model>(soda::load_model(server().xml).value());
  const std::atomic<bool> cancel{false};
  for (auto _ : state) {
    const auto started = clock_type::now();
    const auto subject = soda::server::bouts::with_natural_direction(m);
    auto out = soda::server::bouts::play_preview(subject, nullptr, {soda::ruleset::arena, 10, {}, {}}, cancel);
    benchmark::DoNotOptimize(out.replay.data());
    state.SetIterationTime(std::chrono::duration<double>(clock_type::now() - started).count());
  }
}

// The natural direction's 60 s classic solo run alone (part of compute_only).
void natural_direction_only(benchmark::State& state) {
  const auto m = soda::load_model(server().xml).value();
  for (auto _ : state) {
    const auto started = clock_type::now();
    benchmark::DoNotOptimize(soda::natural_direction(m));
    state.SetIterationTime(std::chrono::duration<double>(clock_type::now() - started).count());
  }
}

}  // namespace

BENCHMARK(healthz)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20)->Repetitions(5);
BENCHMARK(preview_of_xml)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(5);
BENCHMARK(preview_of_stored)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(5);
BENCHMARK(compute_only)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(5);
BENCHMARK(natural_direction_only)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(5);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("model: %s\n", preview_model_path().string().c_str());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
