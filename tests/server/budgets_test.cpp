// The work budgets (docs/server.md, "Limits and budgets") against the server
// binary as a child process, so that its memory can be read from /proc and it
// can be killed with -9: replays never delay bouts, a bout that keeps
// crashing the server is failed, and a kill -9 in the middle of writes loses
// nothing that was answered.
#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <boost/asio/ip/tcp.hpp>

#include "server_fixture.hpp"
#include "soda/model_xml.hpp"
#include "test_websocket.hpp"

namespace {

using namespace soda::test;
using clock_type = std::chrono::steady_clock;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif
#else
constexpr bool sanitized = false;
#endif

// The resident set of a process, in MiB, from /proc/PID/status.
double rss_mib(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

// A creature at the loader's limits (docs/models.md): 400 masses in a 20 x 20
// grid, 1,200 links (neighbours and one diagonal per cell as springs, the rest
// muscles), with `base`'s physics. What an attacker would upload.
std::string limit_sized(const std::string& base_name, double spacing) {
  auto m = soda::load_model(read_text(project_model_path(base_name))).value();
  m.masses.clear();
  m.springs.clear();
  m.muscles.clear();
  constexpr int side = 20;
  auto at = [](int i, int j) { return i * side + j; };
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      soda::mass x;
      x.id = at(i, j) + 1;
      x.x = 50 + spacing * j;
      x.y = spacing * i;
      m.masses.push_back(x);
    }
  }
  int link = 0;
  auto add = [&](int a, int b, bool muscle) {
    const auto& p = m.masses[static_cast<std::size_t>(a)];
    const auto& q = m.masses[static_cast<std::size_t>(b)];
    const double length = std::hypot(p.x - q.x, p.y - q.y);
    if (muscle) {
      soda::muscle u;
      u.id = ++link;
      u.a = a;
      u.b = b;
      u.rest_length = length;
      u.amplitude = 0.3;
      u.phase = 0.05 * link;
      m.muscles.push_back(u);
    } else {
      soda::spring sp;
      sp.id = ++link;
      sp.a = a;
      sp.b = b;
      sp.rest_length = length;
      m.springs.push_back(sp);
    }
  };
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      if (j + 1 < side) add(at(i, j), at(i, j + 1), false);
      if (i + 1 < side) add(at(i, j), at(i + 1, j), false);
      if (i + 1 < side && j + 1 < side) add(at(i, j), at(i + 1, j + 1), false);
    }
  }
  // The other diagonal as muscles, up to the link limit.
  for (int i = 0; i + 1 < side && link < 1200; ++i) {
    for (int j = 0; j + 1 < side && link < 1200; ++j) add(at(i, j + 1), at(i + 1, j), true);
  }
  return soda::export_model(m);
}

long long upload_xml(unsigned short port, const std::string& token, const std::string& xml) {
  const auto r = upload(port, token, xml);
  if (r.status != 201) throw std::runtime_error(r.body);
  return r.json()["id"].get<long long>();
}

long long upload_id(unsigned short port, const std::string& token, const std::string& name) {
  const auto r = upload(port, token, read_text(project_model_path(name)));
  if (r.status != 201) throw std::runtime_error(r.body);
  return r.json()["id"].get<long long>();
}

long long challenge(unsigned short port, const std::string& token, long long a, long long b,
                    int seconds, const std::string& ruleset) {
  const auto r = http_post(port, "/api/bouts",
                           nlohmann::json{{"left", a}, {"right", b}, {"seconds", seconds},
                                          {"ruleset", ruleset}}.dump(),
                           bearer(token));
  if (r.status != 202) throw std::runtime_error(r.body);
  return r.json()["id"].get<long long>();
}

std::string status_of(unsigned short port, long long id) {
  return http_get(port, "/api/bouts/" + std::to_string(id)).json()["status"].get<std::string>();
}

// The figure of issue 12. The largest project pair (bulldozer v caterpillar)
// over 600 s of classic (a 15 MB replay); with SODA_FIGURE_LIMIT_SIZED=1, two
// creatures at the loader's limits (limit_sized: 400 masses, 1,200 links
// each), the real worst case, whose replay is several times larger and
// slower. Under the sanitizers, which run bouts several times slower, the
// bout is 120 s. Twelve anonymous replay requests and four viewers of it
// are in flight when a 1 s challenge is posted: it must finish within 5 s, and
// the server's RSS must stay within the bound docs/server.md states: the
// process before the replay plus three replay sizes (the recorder's buffer,
// the shared copy the cache and every answer point at, and the viewers' one
// shared tape), here 400 MiB in all.
TEST(Budgets, AChallengeFinishesWithinFiveSecondsWhileAnonymousReplaysAndViewersWait) {
  temp_dir dir;
  server_process server(dir.path() / "figure.db",
                        {"--workers", "1", "--no-ladder", "--placement-matches", "0"});
  const auto port = server.port();
  const auto token = register_account(port, "alice");
  const char* limit_env = std::getenv("SODA_FIGURE_LIMIT_SIZED");
  const bool limit = limit_env && std::string(limit_env) == "1";
  const auto big_a = limit ? upload_xml(port, token, limit_sized("bulldozer", 10))
                           : upload_id(port, token, "bulldozer");
  const auto big_b = limit ? upload_xml(port, token, limit_sized("caterpillar", 9))
                           : upload_id(port, token, "caterpillar");
  const auto small_a = upload_id(port, token, "inchworm");
  const auto small_b = upload_id(port, token, "jelly_blob");
  const int seconds = sanitized ? 120 : 600;
  const auto big = challenge(port, token, big_a, big_b, seconds, "classic");
  ASSERT_TRUE(wait_for([&] { return status_of(port, big) == "done"; }, 900));
  const double rss_before = rss_mib(server.pid());

  std::atomic<bool> sampling{true};
  std::atomic<double> rss_max{rss_before};
  std::thread sampler([&] {
    while (sampling) {
      const double now = rss_mib(server.pid());
      if (now > rss_max) rss_max = now;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  std::mutex results_mutex;
  std::vector<http_result> replays;
  std::vector<std::thread> requests;
  const auto replay_path = "/api/bouts/" + std::to_string(big) + "/replay";
  for (int i = 0; i < 12; ++i) {
    requests.emplace_back([&] {
      auto r = http_get(port, replay_path);
      std::scoped_lock lock(results_mutex);
      replays.push_back(std::move(r));
    });
  }
  std::vector<std::unique_ptr<ws_viewer>> viewers;
  for (int i = 0; i < 4; ++i) {
    viewers.push_back(std::make_unique<ws_viewer>(port, "/api/bouts/" + std::to_string(big) + "/live"));
  }
  // Let the replay start before the challenge arrives.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto posted = clock_type::now();
  const auto quick = challenge(port, token, small_a, small_b, 1, "arena");
  EXPECT_TRUE(wait_for([&] { return status_of(port, quick) == "done"; }, 120));
  const std::chrono::duration<double> took = clock_type::now() - posted;
  std::cout << "[figure] a 1 s challenge finished " << took.count()
            << " s after it was posted, behind 12 replay requests and 4 viewers of a " << seconds
            << " s classic bout" << std::endl;
  EXPECT_LT(took.count(), 5.0);

  // Every request gets the same replay: one computation served them all.
  for (auto& t : requests) t.join();
  for (auto& v : viewers) {
    // Each is told about the bout (the replay's `bout` message) once the replay is there.
    auto m = v->read(std::chrono::seconds(60));
    EXPECT_TRUE(m.has_value());
  }
  viewers.clear();
  sampling = false;
  sampler.join();
  std::set<std::size_t> sizes;
  for (const auto& r : replays) {
    EXPECT_EQ(r.status, 200u) << r.body.substr(0, 200);
    sizes.insert(r.body.size());
  }
  EXPECT_EQ(sizes.size(), 1u);
  const double replay_mib = static_cast<double>(*sizes.begin()) / (1 << 20);
  std::cout << "[figure] replay " << replay_mib << " MiB; server RSS " << rss_before
            << " MiB before, at most " << rss_max.load() << " MiB while serving" << std::endl;
  EXPECT_LT(rss_max.load(), limit ? 800.0 : 400.0);
  EXPECT_LT(rss_max.load(), rss_before + 3 * replay_mib + 64);
  EXPECT_EQ(http_get(port, "/healthz").status, 200u);
}

TEST(Budgets, AFullReplayQueueIsBusyAndAStopAnswersQueuedReplaysInsteadOfComputingThem) {
  temp_dir dir;
  server_process server(dir.path() / "queue.db", {"--workers", "2", "--no-ladder", "--placement-matches",
                                                  "0", "--replay-queue", "2"});
  const auto port = server.port();
  const auto token = register_account(port, "alice");
  const auto a = upload_id(port, token, "bulldozer");
  const auto b = upload_id(port, token, "caterpillar");
  std::vector<long long> bouts;
  for (int i = 0; i < 8; ++i) bouts.push_back(challenge(port, token, a, b, 600 - i, "classic"));
  ASSERT_TRUE(wait_for([&] {
    for (const auto id : bouts) {
      if (status_of(port, id) != "done") return false;
    }
    return true;
  }, 300));
  // Eight distinct replays at once: one computed, two queued, the rest busy.
  std::mutex mutex;
  std::vector<http_result> answers;
  std::vector<std::thread> requests;
  for (const auto id : bouts) {
    requests.emplace_back([&, id] {
      http_result r;
      try {
        r = http_get(port, "/api/bouts/" + std::to_string(id) + "/replay");
      } catch (const std::exception& e) {
        r.body = e.what();  // status 0: no answer
      }
      std::scoped_lock lock(mutex);
      answers.push_back(std::move(r));
    });
  }
  const bool refused = wait_for([&] {
    std::scoped_lock lock(mutex);
    return answers.size() >= 5;
  }, 60);
  // A moment for every request to have been read: one still in the kernel's
  // backlog at the stop would be closed unanswered, as at any server's stop.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto stopped_at = clock_type::now();
  server.kill(SIGTERM);
  for (auto& t : requests) t.join();
  EXPECT_EQ(server.wait(), 0) << server.log();
  ASSERT_TRUE(refused);
  const std::chrono::duration<double> stopping = clock_type::now() - stopped_at;
  int busy = 0, refused_by_stop = 0, served = 0;
  for (const auto& r : answers) {
    if (r.status == 200) {
      ++served;
      continue;
    }
    ASSERT_EQ(r.status, 503u) << r.body;
    EXPECT_FALSE(r.header("retry-after").empty());
    const auto code = r.json()["error"]["code"];
    if (code == "busy") ++busy;
    if (code == "stopping") ++refused_by_stop;
  }
  EXPECT_EQ(answers.size(), 8u);
  EXPECT_GE(busy, 1);
  EXPECT_GE(refused_by_stop, 1) << served << " served, " << busy << " busy";
  // Computing the queued replays first would take seconds each.
  EXPECT_LT(stopping.count(), 5.0);
}

// At the total connection cap the listener stops accepting (new clients wait
// in the kernel's backlog) and logs so at most once a second, instead of
// spinning; once connections close, the waiting ones are served.
TEST(Budgets, AtTheConnectionCapTheListenerPausesAndLogsAtMostOnceASecond) {
  temp_dir dir;
  server_process server(dir.path() / "cap.db", {"--no-ladder", "--max-connections", "8",
                                                "--max-connections-per-address", "1000"});
  const auto port = server.port();
  namespace net = boost::asio;
  net::io_context ioc;
  std::vector<std::unique_ptr<net::ip::tcp::socket>> held;
  for (int i = 0; i < 8; ++i) {
    held.push_back(std::make_unique<net::ip::tcp::socket>(ioc));
    held.back()->connect({net::ip::make_address("127.0.0.1"), port});
  }
  ASSERT_TRUE(wait_for([&] { return server.log().find("the most the server takes") != std::string::npos; }, 10))
      << server.log();
  // A ninth client is connected by the kernel but not served while the cap holds.
  std::atomic<unsigned> status{0};
  std::thread waiting([&] { status = http_get(port, "/healthz").status; });
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_EQ(status.load(), 0u);
  held.clear();
  waiting.join();
  EXPECT_EQ(status.load(), 200u);
  // 2.5 s at the cap, a pause every 100 ms: three lines at most, not 25.
  std::size_t lines = 0;
  const auto log = server.log();
  for (auto at = log.find("the most the server takes"); at != std::string::npos;
       at = log.find("the most the server takes", at + 1)) {
    ++lines;
  }
  EXPECT_GE(lines, 1u);
  EXPECT_LE(lines, 4u) << log;
}

TEST(Budgets, ABoutThatKeepsCrashingTheServerIsFailedAfterItsAttempts) {
  temp_dir dir;
  const auto db = dir.path() / "crashing.db";
  // A short lease: on a shared database (PostgreSQL) a dead process's bout
  // comes back when its lease ends, not when the next process starts.
  const std::vector<std::string> args = {"--workers", "1", "--no-ladder", "--placement-matches", "0",
                                         "--max-bout-attempts", "2", "--lease-seconds", "3"};
  long long id = 0;
  for (int run = 1; run <= 2; ++run) {
    server_process server(db, args);
    if (run == 1) {
      const auto token = register_account(server.port(), "alice");
      id = challenge(server.port(), token, upload_id(server.port(), token, "bulldozer"),
                     upload_id(server.port(), token, "caterpillar"), 600, "classic");
    }
    // The bout is in a worker's hands, for the run-th time, when the process
    // dies (as a crash it caused would kill it).
    ASSERT_TRUE(wait_for(
        [&] {
          return query_int(*open_raw(db), "SELECT count(*) FROM bouts WHERE status = 'running' AND attempts = " +
                                              std::to_string(run)) == 1;
        },
        60));
    server.kill(SIGKILL);
    server.wait();
  }
  server_process server(db, args);
  ASSERT_TRUE(wait_for([&] { return status_of(server.port(), id) == "failed"; }, 30));
  const auto bout = http_get(server.port(), "/api/bouts/" + std::to_string(id)).json();
  EXPECT_EQ(bout["error"], "crashed the server 2 times");
  EXPECT_NE(server.log().find("crashed the server 2 times"), std::string::npos) << server.log();
  // Its viewers are told so (an `error` message) instead of waiting for ever.
  ws_viewer viewer(server.port(), "/api/bouts/" + std::to_string(id) + "/live");
  const auto told = viewer.read();
  ASSERT_TRUE(told.has_value());
  EXPECT_EQ(told->type(), "error");
  EXPECT_EQ(told->json()["error"]["code"], "bout_failed") << told->data;
  EXPECT_EQ(http_get(server.port(), "/healthz").status, 200u);
}

TEST(Budgets, KillNineDuringWritesLosesNothingThatWasAnswered) {
  temp_dir dir;
  const auto db = dir.path() / "writes.db";
  const auto base = soda::load_model(read_text(project_model_path("inchworm"))).value();
  struct stored {
    long long id;
    std::string xml;
  };
  std::mutex mutex;
  std::vector<stored> answered;
  std::vector<std::string> tokens;
  {
    server_process server(db, {"--no-ladder", "--placement-matches", "1", "--upload-quota", "100000"});
    const auto port = server.port();
    std::atomic<bool> go{true};
    std::vector<std::thread> writers;
    for (int t = 0; t < 4; ++t) {
      writers.emplace_back([&, t] {
        std::string token;
        try {
          token = register_account(port, "writer" + std::to_string(t));
        } catch (const std::exception&) {
          return;
        }
        {
          std::scoped_lock lock(mutex);
          tokens.push_back(token);
        }
        for (int i = 0; go && i < 10000; ++i) {
          auto m = base;
          m.masses.at(static_cast<std::size_t>(i) % m.masses.size()).y += 0.01 * (t * 10000 + i + 1);
          const auto xml = soda::export_model(m);
          try {
            const auto r = upload(port, token, xml);
            if (r.status == 201) {
              std::scoped_lock lock(mutex);
              answered.push_back({r.json()["id"].get<long long>(), xml});
            }
          } catch (const std::exception&) {
            return;  // the server died under us
          }
        }
      });
    }
    const bool enough = wait_for([&] {
      std::scoped_lock lock(mutex);
      return answered.size() >= 40;
    }, 60);
    server.kill(SIGKILL);
    EXPECT_EQ(server.wait(), 128 + SIGKILL);
    go = false;
    for (auto& w : writers) w.join();
    ASSERT_TRUE(enough);
  }
  if (!testing_postgres()) {
    SQLite::Database raw(db.string());
    EXPECT_EQ(raw.execAndGet("PRAGMA integrity_check").getString(), "ok");
  }
  server_process again(db, {"--no-ladder"});
  EXPECT_EQ(http_get(again.port(), "/healthz").status, 200u);
  for (const auto& t : tokens) EXPECT_EQ(http_get(again.port(), "/api/accounts/me", bearer(t)).status, 200u);
  for (const auto& s : answered) {
    const auto r = http_get(again.port(), "/api/models/" + std::to_string(s.id) + "/xml");
    ASSERT_EQ(r.status, 200u) << "model " << s.id;
    EXPECT_EQ(r.body, s.xml) << "model " << s.id;
  }
  // The placement matches booked with each upload are there, none half-written.
  EXPECT_EQ(query_int(*open_raw(db), "SELECT count(*) FROM bouts WHERE kind = 'placement' AND left_id NOT IN "
                                     "(SELECT id FROM models)"),
            0);
}

}  // namespace
