// POST /api/models/import and `sodasumo import` against the real server, with
// the files served by a real HTTP server on loopback (model_host, below), and
// listeners that only count connections to prove the server never reached an
// address it must not. The import's own rules (address ranges, URLs, refs,
// content sniffing) are also checked as plain functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "config.hpp"
#include "import/address_policy.hpp"
#include "import/content_check.hpp"
#include "import/import_url.hpp"
#include "server_fixture.hpp"

namespace {

using namespace soda::test;
namespace net = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = net::ip::tcp;
using namespace std::chrono_literals;

// A web host on loopback that serves whatever `pages` says, one thread per
// connection (sync Beast), and can hold a response back until it is stopped.
class model_host {
 public:
  struct page {
    unsigned status = 200;
    std::string content_type = "application/xml";
    std::string body;
    std::string location;  // for a redirect
    bool slow = false;     // answer only when the host stops
  };

  explicit model_host(std::string address = "127.0.0.1")
      : acceptor_(ioc_, {net::ip::make_address(address), 0}) {
    accept_thread_ = std::thread([this] { accept_loop(); });
  }
  ~model_host() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    released_.notify_all();
    // A connection of our own wakes the blocking accept(), which then sees stopping_.
    beast::error_code ignored;
    tcp::socket poke(ioc_);
    poke.connect(endpoint_, ignored);
    accept_thread_.join();
    acceptor_.close(ignored);
    for (auto& t : workers_) t.join();
  }

  unsigned short port() const { return port_; }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port_) + path; }
  void serve(const std::string& path, page p) {
    std::lock_guard lock(mutex_);
    pages_[path] = std::move(p);
  }
  int connections() const { return connections_.load(); }
  int requests_for(const std::string& path) {
    std::lock_guard lock(mutex_);
    return hits_[path];
  }

 private:
  void accept_loop() {
    while (true) {
      beast::error_code ec;
      tcp::socket socket(ioc_);
      acceptor_.accept(socket, ec);
      {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
        if (ec) continue;
        connections_.fetch_add(1);
        workers_.emplace_back([this, s = std::move(socket)]() mutable { answer(std::move(s)); });
      }
    }
  }

  void answer(tcp::socket socket) {
    beast::error_code ec;
    beast::flat_buffer buffer;
    bhttp::request<bhttp::string_body> req;
    bhttp::read(socket, buffer, req, ec);
    if (ec) return;
    const std::string path(req.target());
    page p;
    {
      std::unique_lock lock(mutex_);
      ++hits_[path];
      const auto it = pages_.find(path);
      if (it == pages_.end()) {
        p.status = 404;
        p.content_type = "text/plain";
        p.body = "no such file";
      } else {
        p = it->second;
      }
      if (p.slow) released_.wait(lock, [this] { return stopping_; });
    }
    bhttp::response<bhttp::string_body> res{static_cast<bhttp::status>(p.status), 11};
    res.set(bhttp::field::content_type, p.content_type);
    if (!p.location.empty()) res.set(bhttp::field::location, p.location);
    res.body() = p.body;
    res.keep_alive(false);
    res.prepare_payload();
    bhttp::write(socket, res, ec);
    socket.shutdown(tcp::socket::shutdown_both, ec);
  }

  net::io_context ioc_;
  tcp::acceptor acceptor_;
  tcp::endpoint endpoint_ = acceptor_.local_endpoint();
  unsigned short port_ = endpoint_.port();
  std::mutex mutex_;
  std::condition_variable released_;
  bool stopping_ = false;
  std::map<std::string, page> pages_;
  std::map<std::string, int> hits_;
  std::atomic<int> connections_{0};
  std::thread accept_thread_;
  std::vector<std::thread> workers_;
};

model_host::page xml_file(std::string body) {
  model_host::page p;
  p.body = std::move(body);
  return p;
}

model_host::page redirect(unsigned status, std::string location) {
  model_host::page p;
  p.status = status;
  p.location = std::move(location);
  return p;
}

constexpr auto import_timeout = 1500ms;

struct ImportTest : ::testing::Test {
  temp_dir dir;
  model_host host;                          // 127.0.0.1: allowed, and allowed to be private
  model_host forbidden_local{"127.0.0.1"};  // reached only as "localhost": allowed, not private
  model_host elsewhere{"127.0.0.2"};        // a host not on the list at all
  std::unique_ptr<running_server> server;
  std::string token;
  std::string good_xml = read_text(project_model_path("inchworm"));

  void SetUp() override {
    host.serve("/good.xml", xml_file(good_xml));
    host.serve("/models/alice/walker.xml", xml_file(read_text(project_model_path("caterpillar"))));
    auto page = xml_file("<!doctype html><html><body>a page about a walker</body></html>");
    page.content_type = "text/html; charset=utf-8";
    host.serve("/page.html", page);
    host.serve("/big.xml", xml_file("<model>" + std::string(2 << 20, 'x') + "</model>"));
    auto slow = xml_file(good_xml);
    slow.slow = true;
    host.serve("/slow.xml", slow);
    host.serve("/not-a-model.xml", xml_file("<?xml version=\"1.0\"?><recipe>soup</recipe>"));
    host.serve("/away", redirect(302, "http://127.0.0.2:" + std::to_string(elsewhere.port()) + "/m.xml"));
    host.serve("/to-localhost", redirect(302, "http://localhost:" + std::to_string(forbidden_local.port()) + "/m.xml"));
    host.serve("/hop", redirect(301, "/good.xml"));
    host.serve("/loop", redirect(302, "/loop"));
    elsewhere.serve("/m.xml", xml_file(good_xml));
    forbidden_local.serve("/m.xml", xml_file(good_xml));

    auto c = test_config(dir.path() / "import.db");
    c.ladder = false;
    c.imports.hosts.allowed = {"127.0.0.1", "localhost"};
    c.imports.hosts.private_allowed = {"127.0.0.1"};
    c.imports.url_template = "http://127.0.0.1:" + std::to_string(host.port()) + "/models/{user}/{model}.xml";
    c.imports.timeout = import_timeout;
    c.imports.max_concurrent = 2;
    configure(c);
    server = std::make_unique<running_server>(std::move(c));
    token = register_account(server->port(), "importer");
  }
  virtual void configure(soda::server::config&) {}

  http_result import(const nlohmann::json& body) {
    auto h = bearer(token);
    h["Content-Type"] = "application/json";
    return http_post(server->port(), "/api/models/import", body.dump(), h);
  }
  http_result import_url(const std::string& url) { return import({{"url", url}}); }

  // Never contacted: no connection reached either listener it must not reach.
  void expect_untouched() {
    EXPECT_EQ(forbidden_local.connections(), 0);
    EXPECT_EQ(elsewhere.connections(), 0);
  }
};

// Never throws, so the checks after it (the connection counts) always run.
void expect_import_refusal(const http_result& r, unsigned status, const std::string& code, const std::string& words) {
  EXPECT_EQ(r.status, status) << r.body;
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  const auto error = j.is_object() && j.contains("error") && j["error"].is_object() ? j["error"] : nlohmann::json::object();
  EXPECT_EQ(error.value("code", ""), code) << r.body;
  EXPECT_NE(error.value("message", "").find(words), std::string::npos) << r.body;
}

TEST_F(ImportTest, AGoodModelIsStoredAsAnUploadWouldBe) {
  const auto r = import({{"url", host.url("/good.xml")}, {"name", "fetched worm"}});
  ASSERT_EQ(r.status, 201u) << r.body;
  EXPECT_EQ(r.json()["name"], "fetched worm");
  EXPECT_EQ(r.header("location"), "/api/models/" + std::to_string(r.json()["id"].get<int>()));
  const auto stored = http_get(server->port(), r.header("location") + "/xml");
  EXPECT_EQ(stored.body, good_xml);

  // The same checks as an upload: the same creature again is a duplicate,
  // whichever way it comes.
  expect_import_refusal(import_url(host.url("/good.xml")), 409, "duplicate_model", "already on the server");
  expect_import_refusal(upload(server->port(), token, good_xml), 409, "duplicate_model", "already on the server");
  expect_import_refusal(import_url(host.url("/not-a-model.xml")), 422, "invalid_model", "");
  EXPECT_EQ(import_url(host.url("/not-a-model.xml")).json()["error"]["where"], "line 1")
      << "the loader's own location";
}

TEST_F(ImportTest, EachRefusalHasItsOwnStatusAndMessage) {
  expect_import_refusal(import_url(host.url("/page.html")), 415, "import_not_xml", "HTML page");
  expect_import_refusal(import_url(host.url("/big.xml")), 413, "import_too_large", "larger than the limit of 1048576 bytes");
  const auto started = std::chrono::steady_clock::now();
  expect_import_refusal(import_url(host.url("/slow.xml")), 424, "import_timeout", "took longer than the limit of 1.5 s");
  EXPECT_LT(std::chrono::steady_clock::now() - started, import_timeout + 2s);
  const auto away = import_url(host.url("/away"));
  expect_import_refusal(away, 403, "import_host_not_allowed", "goes to the host 127.0.0.2, which is not one");
  EXPECT_EQ(away.json()["error"]["where"], "redirect 1");
  expect_import_refusal(import_url(host.url("/loop")), 422, "import_too_many_redirects", "redirects more than 3 times");
  EXPECT_EQ(host.requests_for("/loop"), 4) << "the first request and three redirects, no more";
  expect_import_refusal(import_url(host.url("/missing.xml")), 424, "import_upstream_status", "answered 404");
  expect_import_refusal(import_url("ftp://127.0.0.1/good.xml"), 400, "import_bad_url", "not http:// or https://");
  expect_import_refusal(import_url("https://user:pw@127.0.0.1/x.xml"), 400, "import_bad_url", "user name or password");
  // TLS to a host that speaks plain HTTP: the handshake runs, and fails.
  expect_import_refusal(import_url("https://127.0.0.1:" + std::to_string(host.port()) + "/good.xml"), 424,
                 "import_tls_failed", "TLS handshake with 127.0.0.1 failed");
  expect_untouched();
}

TEST_F(ImportTest, AddressesOutsideTheAllowlistAreNeverContacted) {
  // Not on --import-hosts at all, directly or by a redirect.
  expect_import_refusal(import_url("http://127.0.0.2:" + std::to_string(elsewhere.port()) + "/m.xml"), 403,
                 "import_host_not_allowed", "the host 127.0.0.2 is not one");
  expect_import_refusal(import_url(host.url("/away")), 403, "import_host_not_allowed", "127.0.0.2");
  // On the list, but its name resolves to loopback and it is not on the
  // private list: refused before any connection, directly or by a redirect.
  const auto direct = import_url("http://localhost:" + std::to_string(forbidden_local.port()) + "/m.xml");
  expect_import_refusal(direct, 403, "import_address_forbidden", "(loopback); imports go to public addresses only");
  expect_import_refusal(import_url(host.url("/to-localhost")), 403, "import_address_forbidden", "loopback");
  expect_untouched();
}

TEST_F(ImportTest, ARedirectOnAnAllowedHostIsFollowed) {
  const auto r = import_url(host.url("/hop"));
  ASSERT_EQ(r.status, 201u) << r.body;
  EXPECT_EQ(host.requests_for("/good.xml"), 1);
}

TEST_F(ImportTest, AUserModelReferenceGoesThroughTheTemplate) {
  const auto r = import({{"ref", "alice/walker"}});
  ASSERT_EQ(r.status, 201u) << r.body;
  EXPECT_EQ(host.requests_for("/models/alice/walker.xml"), 1);
  expect_import_refusal(import({{"ref", "alice/../../etc"}}), 400, "import_bad_ref", "is not user/model");
  expect_import_refusal(import({{"ref", "alice"}}), 400, "import_bad_ref", "is not user/model");
  expect_import_refusal(import({{"ref", "a/b"}, {"url", host.url("/good.xml")}}), 400, "bad_parameter", "exactly one");
  expect_import_refusal(import({{"url", 7}}), 400, "bad_parameter", "url must be a string");
}

TEST_F(ImportTest, TheTokenIsRequired) {
  const auto r = http_post(server->port(), "/api/models/import", nlohmann::json{{"url", host.url("/good.xml")}}.dump());
  EXPECT_EQ(r.status, 401u) << r.body;
  EXPECT_EQ(host.connections(), 0);
}

TEST_F(ImportTest, AtMostTheConfiguredNumberOfImportsAtOnce) {
  // Two slow imports fill both places; a third is refused at once.
  std::vector<std::thread> slow;
  std::vector<http_result> slow_results(2);
  for (int i = 0; i < 2; ++i) slow.emplace_back([&, i] { slow_results[i] = import_url(host.url("/slow.xml")); });
  ASSERT_TRUE(wait_for([&] { return host.requests_for("/slow.xml") == 2; }, 5));
  expect_import_refusal(import_url(host.url("/good.xml")), 503, "import_busy", "2 imports are already under way");
  for (auto& t : slow) t.join();
  for (const auto& r : slow_results) EXPECT_EQ(r.status, 424u) << r.body;
  // The places are given back.
  EXPECT_TRUE(wait_for([&] { return import_url(host.url("/good.xml")).status == 201; }, 3));
}

struct ImportOffTest : ImportTest {
  void configure(soda::server::config& c) override { c.imports.hosts = {}; }
};

TEST_F(ImportOffTest, WithoutHostsTheFeatureIsOff) {
  expect_import_refusal(import_url(host.url("/good.xml")), 403, "import_disabled", "does not import models by URL");
  EXPECT_EQ(host.connections(), 0);
}

TEST_F(ImportTest, TheCliImportsByUrlAndByReference) {
  const auto server_url = "http://127.0.0.1:" + std::to_string(server->port());
  ASSERT_EQ(run_cli(dir.path(), server_url, "register cli-user").code, 0);
  const auto ok = run_cli(dir.path(), server_url, "import " + host.url("/good.xml") + " --name from-cli");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("(from-cli, "), std::string::npos) << ok.out;
  const auto ref = run_cli(dir.path(), server_url, "import alice/walker");
  EXPECT_EQ(ref.code, 0) << ref.err;
  EXPECT_NE(ref.out.find("model "), std::string::npos) << ref.out;

  const auto page = run_cli(dir.path(), server_url, "import " + host.url("/page.html"));
  EXPECT_EQ(page.code, 1);
  EXPECT_EQ(std::count(page.err.begin(), page.err.end(), '\n'), 1) << page.err;
  EXPECT_NE(page.err.find("is not a model file: it is an HTML page"), std::string::npos) << page.err;
  const auto bad = run_cli(dir.path(), server_url, "import not-a-url-or-ref");
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("is neither a URL"), std::string::npos) << bad.err;
}

// ---- the rules as plain functions --------------------------------------------

std::optional<soda::server::config> parse(std::vector<const char*> args, int& code) {
  args.insert(args.begin(), "sodasumo-server");
  return soda::server::parse_config(static_cast<int>(args.size()), args.data(), code);
}

TEST(ImportFlags, HostListsAreNormalisedAndCheckedAtStart) {
  int code = -1;
  const auto c = parse({"--import-hosts", " Models.Example., 127.0.0.1 ", "--import-private-hosts", "127.0.0.1",
                        "--import-url-template", "https://models.example/{user}/{model}.xml",
                        "--import-timeout", "3", "--import-concurrency", "2"},
                       code);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->imports.hosts.allowed, (std::vector<std::string>{"models.example", "127.0.0.1"}));
  EXPECT_TRUE(c->imports.hosts.allows_private("127.0.0.1"));
  EXPECT_FALSE(c->imports.hosts.allows_private("models.example"));
  EXPECT_EQ(c->imports.timeout, 3s);
  EXPECT_EQ(c->imports.max_concurrent, 2);
  EXPECT_FALSE(parse({}, code)->imports.hosts.enabled()) << "off by default";

  ::setenv("SODASUMO_IMPORT_HOSTS", "a.example,b.example", 1);
  const auto from_env = parse({}, code);
  ::unsetenv("SODASUMO_IMPORT_HOSTS");
  ASSERT_TRUE(from_env);
  EXPECT_EQ(from_env->imports.hosts.allowed.size(), 2u);

  // A private host that is not allowed at all, and templates that cannot work.
  EXPECT_FALSE(parse({"--import-hosts", "a.example", "--import-private-hosts", "localhost"}, code));
  EXPECT_EQ(code, 2);
  EXPECT_FALSE(parse({"--import-url-template", "ftp://models.example/{model}.xml"}, code));
  EXPECT_EQ(code, 2);
  EXPECT_FALSE(parse({"--import-url-template", "https://models.example/walker.xml"}, code));
  EXPECT_EQ(code, 2);
}

TEST(ImportAddressPolicy, RefusesEveryLocalRangeInEverySpelling) {
  using soda::server::import::forbidden_range;
  const auto forbidden = [](const char* text) { return forbidden_range(net::ip::make_address(text)).has_value(); };
  for (const char* a : {"127.0.0.1", "127.255.0.9", "10.1.2.3", "172.16.0.1", "172.31.255.255", "192.168.1.1",
                        "169.254.169.254", "100.64.0.1", "100.127.255.255", "0.0.0.0", "224.0.0.1",
                        "255.255.255.255", "::", "::1", "fe80::1", "fc00::1", "fd12:3456::1", "ff02::1",
                        "::ffff:127.0.0.1", "::ffff:10.0.0.1", "::ffff:169.254.169.254", "::127.0.0.1",
                        "64:ff9b::7f00:1", "2002:7f00:1::1", "2002:a00:1::"}) {
    EXPECT_TRUE(forbidden(a)) << a;
  }
  for (const char* a : {"93.184.216.34", "8.8.8.8", "172.32.0.1", "100.128.0.1", "192.169.0.1", "1.1.1.1",
                        "2606:4700::1111", "::ffff:8.8.8.8", "64:ff9b::808:808", "2002:808:808::"}) {
    EXPECT_FALSE(forbidden(a)) << a;
  }
  EXPECT_EQ(*forbidden_range(net::ip::make_address("::ffff:192.168.0.1")), "private (RFC 1918)");
}

TEST(ImportUrls, ParsedOnceIntoWhatTheFetchNeeds) {
  using soda::server::import::parse_fetch_url;
  const auto t = parse_fetch_url("HTTPS://Example.ORG./models/walker.xml?v=2#top", "url");
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_TRUE(t->tls);
  EXPECT_EQ(t->host, "example.org");
  EXPECT_EQ(t->port, "443");
  EXPECT_EQ(t->host_header, "example.org");
  EXPECT_EQ(t->target, "/models/walker.xml?v=2");
  EXPECT_EQ(t->file_stem, "walker");
  const auto v6 = parse_fetch_url("http://[::1]:8080", "url");
  ASSERT_TRUE(v6);
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->host_header, "[::1]:8080");
  EXPECT_EQ(v6->target, "/");
  for (const char* bad : {"walker.xml", "//example.org/x", "file:///etc/passwd", "http://", "http://a b/",
                          "http://example.org:99999/", "http://u@example.org/", "gopher://example.org/"}) {
    EXPECT_FALSE(parse_fetch_url(bad, "url")) << bad;
  }
  EXPECT_FALSE(parse_fetch_url("http://example.org/" + std::string(3000, 'a'), "url"));
}

TEST(ImportContent, HtmlAndOtherTypesAreNotModelFiles) {
  using soda::server::import::not_xml_reason;
  EXPECT_FALSE(not_xml_reason("application/xml", "<?xml version=\"1.0\"?><a/>"));
  EXPECT_FALSE(not_xml_reason("text/plain", "\xEF\xBB\xBF\n <object/>"));
  EXPECT_FALSE(not_xml_reason("", "<object/>"));
  EXPECT_TRUE(not_xml_reason("text/html", "<object/>"));
  EXPECT_TRUE(not_xml_reason("application/json", "{}"));
  EXPECT_TRUE(not_xml_reason("application/octet-stream", "<!DOCTYPE html><html>"));
  EXPECT_TRUE(not_xml_reason("text/plain", "walker"));
  EXPECT_TRUE(not_xml_reason("application/xml", ""));
}

}  // namespace
