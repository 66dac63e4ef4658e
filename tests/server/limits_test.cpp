// The abuse limits at the edge (docs/security.md, "Budgets and abuse limits"),
// against the real server in-process on loopback. Every client here is
// 127.0.0.1, so each test lowers the limit it floods for its own server, and
// checks afterwards that the server still answers and lost nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include "config.hpp"
#include "http/rate_limiter.hpp"
#include "server_fixture.hpp"

namespace {

using namespace soda::test;
namespace net = boost::asio;

struct LimitsTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;

  soda::server::config config() {
    auto c = test_config(dir.path() / "limits.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    return c;
  }
  void start(soda::server::config c) {
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }
  void expect_healthy() {
    const auto h = http_get(port, "/healthz");
    EXPECT_EQ(h.status, 200u) << h.body;
  }
};

void expect_rate_limited(const http_result& r) {
  EXPECT_EQ(r.status, 429u) << r.body;
  EXPECT_FALSE(r.header("retry-after").empty());
  EXPECT_GE(std::stoi(r.header("retry-after")), 1);
  EXPECT_EQ(r.json()["error"]["code"], "rate_limited");
  EXPECT_FALSE(r.json()["error"]["message"].get<std::string>().empty());
}

// A raw socket: connected, nothing sent.
struct raw_client {
  net::io_context ioc;
  net::ip::tcp::socket socket{ioc};
  explicit raw_client(unsigned short port) { socket.connect({net::ip::make_address("127.0.0.1"), port}); }
  void send(const std::string& s) { net::write(socket, net::buffer(s)); }
  // Everything until the server closes (or `limit` bytes).
  std::string read_all(std::size_t limit = 1 << 16) {
    std::string out;
    std::array<char, 4096> buf{};
    boost::system::error_code ec;
    while (out.size() < limit) {
      const auto n = socket.read_some(net::buffer(buf), ec);
      if (ec) break;
      out.append(buf.data(), n);
    }
    return out;
  }
};

TEST_F(LimitsTest, AnAccountFloodFromOneAddressIs429WithRetryAfter) {
  auto c = config();
  c.accounts_per_hour = 5;
  start(std::move(c));
  std::vector<std::string> tokens;
  for (int i = 0; i < 5; ++i) tokens.push_back(register_account(port, "user" + std::to_string(i)));
  for (int i = 0; i < 20; ++i) {
    const auto r = http_post(port, "/api/accounts", nlohmann::json{{"name", "flood" + std::to_string(i)}}.dump());
    expect_rate_limited(r);
    // An hour's bucket of 5 refills one token every 720 s.
    EXPECT_GT(std::stoi(r.header("retry-after")), 60);
  }
  expect_healthy();
  // What was created is intact; the refused ones were not created.
  for (const auto& t : tokens) EXPECT_EQ(http_get(port, "/api/accounts/me", bearer(t)).status, 200u);
  EXPECT_EQ(http_post(port, "/api/accounts", nlohmann::json{{"name", "flood0"}}.dump()).status, 429u);
}

TEST_F(LimitsTest, ACostlyRouteFloodIs429WhileReadsGoOn) {
  auto c = config();
  c.costly_per_minute = 10;
  start(std::move(c));
  const auto token = register_account(port, "alice");
  const auto up = upload(port, token, read_text(project_model_path("inchworm")));
  ASSERT_EQ(up.status, 201u) << up.body;  // costly: 1 of 10
  int limited = 0, served = 0;
  for (int i = 0; i < 30; ++i) {
    // Replays of a bout that does not exist still cost a token: the limit is
    // the route's, before any handler looks.
    const auto r = http_get(port, "/api/bouts/999/replay");
    if (r.status == 429) {
      expect_rate_limited(r);
      ++limited;
    } else {
      EXPECT_EQ(r.status, 404u);
      ++served;
    }
  }
  EXPECT_EQ(served, 9);
  EXPECT_EQ(limited, 21);
  // The other costly routes share the bucket; cheap reads are not limited.
  expect_rate_limited(upload(port, token, read_text(project_model_path("caterpillar"))));
  for (int i = 0; i < 50; ++i) ASSERT_EQ(http_get(port, "/api/ladder").status, 200u);
  expect_healthy();
  EXPECT_EQ(http_get(port, "/api/models/" + std::to_string(up.json()["id"].get<int>())).status, 200u);
}

TEST_F(LimitsTest, ConnectionsBeyondTheAddressCapAre429AndTheRestAreServed) {
  auto c = config();
  c.max_connections_per_address = 8;
  start(std::move(c));
  std::vector<std::unique_ptr<raw_client>> held;
  for (int i = 0; i < 8; ++i) held.push_back(std::make_unique<raw_client>(port));
  // The kernel accepts more; the server answers each with a 429 and closes.
  for (int i = 0; i < 5; ++i) {
    raw_client extra(port);
    extra.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
    const auto answer = extra.read_all();
    EXPECT_NE(answer.find("HTTP/1.1 429"), std::string::npos) << answer;
    EXPECT_NE(answer.find("Retry-After:"), std::string::npos) << answer;
    EXPECT_NE(answer.find("too_many_connections"), std::string::npos) << answer;
  }
  // The held ones still work.
  held[0]->send("GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_NE(held[0]->read_all().find("HTTP/1.1 200"), std::string::npos);
  // Closing connections frees their places.
  held.clear();
  ASSERT_TRUE(wait_for([&] { return http_get(port, "/healthz").status == 200; }, 5));
  // Five refused above, and any of the polls just now that came before the
  // server had seen the held ones close.
  const auto metrics = http_get(port, "/metrics").body;
  const auto at = metrics.find("\nsodasumo_connections_refused_total ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GE(std::stoi(metrics.substr(at + 36)), 5);
}

TEST_F(LimitsTest, SlowLorisClientsHoldNothingOthersNeed) {
  auto c = config();
  c.request_timeout = std::chrono::seconds(2);
  c.max_connections_per_address = 1000;
  start(std::move(c));
  const auto token = register_account(port, "alice");
  // 200 clients that send a request's first bytes and then stall.
  std::vector<std::unique_ptr<raw_client>> slow;
  for (int i = 0; i < 200; ++i) {
    slow.push_back(std::make_unique<raw_client>(port));
    slow.back()->send("GET /api/ladder HTTP/1.1\r\nHost: x\r\nX-Slow: ");
  }
  // Everyone else is served at once meanwhile.
  for (int i = 0; i < 20; ++i) {
    const auto started = std::chrono::steady_clock::now();
    ASSERT_EQ(http_get(port, "/healthz").status, 200u);
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(1));
  }
  EXPECT_EQ(upload(port, token, read_text(project_model_path("inchworm"))).status, 201u);
  // The stalled ones are cut off at the timeout.
  const auto started = std::chrono::steady_clock::now();
  for (auto& s : slow) s->read_all();
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(10));
  expect_healthy();
}

TEST_F(LimitsTest, TheChallengeLimitHoldsUnderConcurrentRequests) {
  auto c = config();
  c.workers = 1;
  c.max_queued_challenges = 3;
  start(std::move(c));
  const auto token = register_account(port, "alice");
  const auto a = upload(port, token, read_text(project_model_path("inchworm"))).json()["id"];
  const auto b = upload(port, token, read_text(project_model_path("caterpillar"))).json()["id"];
  std::atomic<int> accepted{0}, refused{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 16; ++t) {
    threads.emplace_back([&] {
      const auto r = http_post(port, "/api/bouts",
                               nlohmann::json{{"left", a}, {"right", b}, {"seconds", 600}}.dump(),
                               bearer(token));
      if (r.status == 202) ++accepted;
      if (r.status == 429) ++refused;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(accepted.load(), 3);
  EXPECT_EQ(refused.load(), 13);
  expect_healthy();
}

TEST_F(LimitsTest, ABrowserOffersItsTokenAsASubprotocolAndOnlySodasumoIsEchoed) {
  start(config());
  const auto token = register_account(port, "alice");
  raw_client ws(port);
  ws.send("GET /api/tv HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
          "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
          "Sec-WebSocket-Protocol: sodasumo, sodasumo.bearer." + token + "\r\n\r\n");
  std::string head;
  std::array<char, 1024> buf{};
  while (head.find("\r\n\r\n") == std::string::npos) {
    boost::system::error_code ec;
    const auto n = ws.socket.read_some(net::buffer(buf), ec);
    ASSERT_FALSE(ec) << head;
    head.append(buf.data(), n);
  }
  EXPECT_EQ(head.rfind("HTTP/1.1 101", 0), 0u) << head;
  EXPECT_NE(head.find("Sec-WebSocket-Protocol: sodasumo\r\n"), std::string::npos) << head;
  EXPECT_EQ(head.find(token), std::string::npos) << head;
}

TEST_F(LimitsTest, BehindATrustedProxyTheForwardedAddressIsCountedAndElsewhereIgnored) {
  auto c = config();
  c.accounts_per_hour = 2;
  c.trusted_proxy = "127.0.0.1";
  start(std::move(c));
  auto make = [&](const std::string& name, const std::string& forwarded) {
    return http_post(port, "/api/accounts", nlohmann::json{{"name", name}}.dump(),
                     {{"X-Forwarded-For", forwarded}});
  };
  // The proxy appends the client it saw; what the client claimed comes first.
  EXPECT_EQ(make("a1", "10.0.0.1").status, 201u);
  EXPECT_EQ(make("a2", "6.6.6.6, 10.0.0.1").status, 201u);
  expect_rate_limited(make("a3", "10.0.0.1"));
  EXPECT_EQ(make("b1", "10.0.0.2").status, 201u);
  server.reset();

  // Without a trusted proxy the header is anyone's to send: ignored.
  temp_dir other;
  auto plain = test_config(other.path() / "plain.db");
  plain.accounts_per_hour = 2;
  start(std::move(plain));
  EXPECT_EQ(make("c1", "10.0.0.1").status, 201u);
  EXPECT_EQ(make("c2", "10.0.0.2").status, 201u);
  expect_rate_limited(make("c3", "10.0.0.3"));
}

TEST(RateLimiter, ABucketRefillsAtItsRateAndForgetsTheLeastRecentAddress) {
  using soda::server::http::client_address;
  using soda::server::http::rate_limiter;
  rate_limiter limiter({2, 1}, 3);
  const auto at = rate_limiter::clock::now();
  const auto a = client_address::of(net::ip::make_address("10.0.0.1"));
  EXPECT_FALSE(limiter.take(a, at));
  EXPECT_FALSE(limiter.take(a, at));
  const auto wait = limiter.take(a, at);
  ASSERT_TRUE(wait);
  EXPECT_EQ(wait->count(), 1);
  EXPECT_FALSE(limiter.take(a, at + std::chrono::milliseconds(1100)));
  // A flood of fresh addresses keeps the table at its size.
  for (int i = 0; i < 1000; ++i) {
    limiter.take(client_address::of(net::ip::make_address_v4(static_cast<unsigned>(0x0b000000 + i))), at);
  }
  EXPECT_EQ(limiter.size(), 3u);
  // IPv6 counts by /64: two hosts of one prefix share a bucket.
  const auto p1 = client_address::of(net::ip::make_address("2001:db8::1"));
  const auto p2 = client_address::of(net::ip::make_address("2001:db8::ffff:2"));
  EXPECT_EQ(p1, p2);
  EXPECT_NE(p1, client_address::of(net::ip::make_address("2001:db8:0:1::1")));
}

TEST(ServerConfig, TheAdminTokenComesFromAFileOrTheEnvironmentAndArgvIsFlagged) {
  temp_dir dir;
  const auto file = dir.path() / "admin-token";
  { std::ofstream(file) << "sst_from_the_file\n"; }
  int code = -1;
  const std::string path = file.string();
  const char* from_file[] = {"sodasumo-server", "--admin-token-file", path.c_str()};
  auto c = soda::server::parse_config(3, from_file, code);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->admin_token, "sst_from_the_file");
  EXPECT_FALSE(c->admin_token_from_argv);
  const char* on_argv[] = {"sodasumo-server", "--admin-token", "visible"};
  c = soda::server::parse_config(3, on_argv, code);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->admin_token_from_argv);
  { std::ofstream(file) << "\n"; }
  c = soda::server::parse_config(3, from_file, code);
  EXPECT_FALSE(c.has_value());
  EXPECT_EQ(code, 2);
}

}  // namespace
