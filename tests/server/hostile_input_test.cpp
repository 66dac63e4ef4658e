// Hostile input against the real server on loopback (issue 12): bytes that are
// not UTF-8 at every place a request is quoted back (path, query keys and
// values, JSON strings, model XML, the Authorization header), integers past
// every range, and a database held locked past SQLite's busy timeout. Before
// the edges were checked, each of these either aborted the process (nlohmann
// throws on dumping a string that is not UTF-8; nothing caught) or stored a
// wrong value. After each: the answer is a JSON error that is itself valid
// UTF-8, /healthz answers 200, and what was stored is intact.
#include <gtest/gtest.h>

#include <SQLiteCpp/Database.h>

#include <chrono>
#include <ctime>

#include "server_fixture.hpp"
#include "storage/database.hpp"
#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"

namespace {

using namespace soda::test;
using namespace std::string_literals;

struct HostileInputTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;
  std::string token;
  std::string stored_xml;
  long long stored_id = 0;

  std::filesystem::path db() const { return dir.path() / "hostile.db"; }
  // Short, so the locked-database test waits it out quickly; the default is 5 s.
  static constexpr std::chrono::milliseconds busy_timeout{500};

  void start() {
    auto c = test_config(db());
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    c.busy_timeout = busy_timeout;
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }

  void SetUp() override {
    start();
    token = register_account(port, "alice");
    stored_xml = read_text(project_model_path("bulldozer"));
    const auto r = upload(port, token, stored_xml, "bulldozer");
    ASSERT_EQ(r.status, 201u) << r.body;
    stored_id = r.json()["id"].get<long long>();
  }

  // The server is up and the model stored in SetUp is as it was.
  void expect_intact(int models = 1) {
    const auto h = http_get(port, "/healthz");
    EXPECT_EQ(h.status, 200u) << h.body;
    const auto list = http_get(port, "/api/models");
    ASSERT_EQ(list.status, 200u) << list.body;
    EXPECT_EQ(list.json()["total"], models);
    const auto xml = http_get(port, "/api/models/" + std::to_string(stored_id) + "/xml");
    EXPECT_EQ(xml.status, 200u);
    EXPECT_EQ(xml.body, stored_xml);
  }
};

// A JSON error with this status and code, `where` if given, and a body that is
// valid UTF-8 with no raw byte of what was sent.
void expect_hostile_refusal(const http_result& r, unsigned status, const std::string& code,
                    const std::string& where = {}) {
  EXPECT_EQ(r.status, status) << soda::escape_utf8(r.body);
  EXPECT_TRUE(soda::valid_utf8(r.body)) << soda::escape_utf8(r.body);
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << soda::escape_utf8(r.body);
  EXPECT_EQ(j["error"]["code"], code) << r.body;
  if (!where.empty()) {
    EXPECT_EQ(j["error"]["where"], where) << r.body;
  }
}

// A league start the API takes: a day from now, ISO 8601 UTC.
// The same creature with one mass moved: a new model.
std::string nudged_variant(const std::string& xml, double dy) {
  auto m = soda::load_model(xml).value();
  m.masses.at(0).y += dy;
  return soda::export_model(m);
}

std::string message_of(const http_result& r) {
  return nlohmann::json::parse(r.body)["error"]["message"].get<std::string>();
}

TEST_F(HostileInputTest, QueryValuesThatAreNotUtf8AreRefusedNotEchoed) {
  // The attacker's request: this aborted the process.
  const auto r = http_get(port, "/api/models?owner=%ff");
  expect_hostile_refusal(r, 400, "bad_parameter", "owner");
  EXPECT_NE(message_of(r).find("not valid UTF-8 (byte 0xff at offset 0)"), std::string::npos) << r.body;
  for (const auto* value : {"%c0%af", "%ed%a0%80", "%f4%90%80%80", "caf%e9", "%80", "%e2%82"}) {
    expect_hostile_refusal(http_get(port, "/api/models?owner="s + value), 400, "bad_parameter", "owner");
    expect_hostile_refusal(http_get(port, "/api/leagues?status="s + value), 400, "bad_parameter", "status");
    expect_hostile_refusal(http_get(port, "/api/ladder?offset="s + value), 400, "bad_parameter", "offset");
  }
  // NUL is a character: no such account, quoted as JSON escapes it.
  expect_hostile_refusal(http_get(port, "/api/models?owner=a%00b"), 404, "not_found", "owner");
  expect_intact();
}

TEST_F(HostileInputTest, QueryKeysThatAreNotUtf8AreRefusedEscaped) {
  const auto r = http_get(port, "/api/models?%ff%fe=1");
  expect_hostile_refusal(r, 400, "bad_parameter", "\\xff\\xfe");
  EXPECT_NE(message_of(r).find("'\\xff\\xfe' is not valid UTF-8"), std::string::npos) << r.body;
  expect_hostile_refusal(http_get(port, "/api/bouts?%c0%80"), 400, "bad_parameter");
  expect_intact();
}

TEST_F(HostileInputTest, RawBytesInThePathAreRefused) {
  for (const auto& path : {"/api/bouts/\xff"s, "/api/models/\xc0\xaf"s, "/api/leagues/\xed\xa0\x80"s,
                           "/api/nothing/\x80"s, "/\xfe"s, "/api/models?owner=\xff"s}) {
    const auto r = http_get(port, path);
    // Beast may refuse some bytes itself (400 bad_request); either way JSON.
    expect_hostile_refusal(r, 400, "bad_request");
  }
  const auto r = http_get(port, "/api/bouts/\xff");
  EXPECT_NE(message_of(r).find("the request target is not valid UTF-8 (byte 0xff at offset 11)"),
            std::string::npos)
      << r.body;
  // Escapes in a path stay escapes: quoted back as sent, plain ASCII.
  const auto e = http_get(port, "/api/bouts/%ff");
  expect_hostile_refusal(e, 404, "not_found");
  EXPECT_EQ(message_of(e), "there is no bout %ff");
  expect_intact();
}

TEST_F(HostileInputTest, WebSocketUpgradesWithBadTargetsAreRefused) {
  connection c(port);
  const header_map upgrade{{"Connection", "Upgrade"}, {"Upgrade", "websocket"},
                           {"Sec-WebSocket-Version", "13"},
                           {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}};
  expect_hostile_refusal(c.request("GET", "/api/bouts/\xff/live", {}, upgrade), 400, "bad_request", "target");
  connection d(port);
  expect_hostile_refusal(d.request("GET", "/api/\xff", {}, upgrade), 400, "bad_request", "target");
  connection e(port);
  expect_hostile_refusal(e.request("GET", "/api/bouts/1/live?speed=%ff", {}, upgrade), 404, "not_found");
  expect_intact();
}

TEST_F(HostileInputTest, JsonBodiesThatAreNotUtf8AreRefused) {
  const auto r = http_post(port, "/api/accounts", "{\"name\":\"\xff\"}");
  expect_hostile_refusal(r, 400, "bad_request", "body");
  EXPECT_NE(message_of(r).find("the body is not valid UTF-8 (byte 0xff at offset 9)"), std::string::npos)
      << r.body;
  for (const auto& body : {"{\"name\":\"\xc0\xaf\"}"s, "{\"name\":\"\xed\xa0\x80\"}"s,
                           "{\"\xfe\":1}"s, "\xef\xbb\xbf\xff"s}) {
    expect_hostile_refusal(http_post(port, "/api/accounts", body), 400, "bad_request", "body");
  }
  // Escaped surrogates are not JSON text nlohmann accepts; \u0000 is a control character.
  expect_hostile_refusal(http_post(port, "/api/accounts", R"({"name":"\ud800"})"), 400, "bad_request", "body");
  expect_hostile_refusal(http_post(port, "/api/accounts", R"({"name":"a\u0000b"})"), 400, "bad_name", "name");
  const auto auth = bearer(token);
  expect_hostile_refusal(http_post(port, "/api/bouts", "{\"left\":1,\"right\":1,\"ruleset\":\"\xff\"}", auth),
                 400, "bad_request", "body");
  expect_hostile_refusal(http_post(port, "/api/leagues", "{\"name\":\"fr\xe9\"}", auth), 400, "bad_request", "body");
  expect_hostile_refusal(http_post(port, "/api/leagues", R"({"name":"a\u0001b","start_at":")" + tomorrow() + R"("})", auth),
                 400, "bad_parameter", "name");
  expect_hostile_refusal(http_post(port, "/api/leagues/1/entries", "{\"model_id\":\"\x80\"}", auth), 404,
                 "not_found");
  expect_intact();
}

TEST_F(HostileInputTest, ModelXmlThatIsNotUtf8IsRefusedWithItsLine) {
  auto with_name = [&](const std::string& name, const std::string& base = {}) {
    auto xml = base.empty() ? stored_xml : base;
    const auto at = xml.find("<field name=\"name\">");
    EXPECT_NE(at, std::string::npos);
    const auto open = xml.find("<string>", at) + 8;
    const auto close = xml.find("</string>", open);
    return xml.replace(open, close - open, name);
  };
  for (const auto& name : {"caf\xe9"s, "\xc0\xaf"s, "\xed\xa0\x80"s, "\xff\xfe"s}) {
    const auto r = upload(port, token, with_name(name));
    expect_hostile_refusal(r, 422, "invalid_model");
    EXPECT_NE(message_of(r).find("is not valid UTF-8"), std::string::npos) << soda::escape_utf8(r.body);
    EXPECT_EQ(nlohmann::json::parse(r.body)["error"]["where"].get<std::string>().rfind("line ", 0), 0u);
  }
  // Character references the parser would turn into bytes that are not UTF-8.
  const auto ref = upload(port, token, with_name("&#xD800;"));
  expect_hostile_refusal(ref, 422, "invalid_model");
  EXPECT_NE(message_of(ref).find("the name is not valid UTF-8"), std::string::npos) << ref.body;
  auto bad_id = stored_xml;
  bad_id.replace(bad_id.find("id=\"Mass#1\""), 11, "id=\"Mass#1&#xDFFF;\"");
  const auto id = upload(port, token, bad_id);
  expect_hostile_refusal(id, 422, "invalid_model");
  EXPECT_NE(message_of(id).find("the object's id is not valid UTF-8"), std::string::npos) << id.body;
  // A name given in the query is checked like one in the file.
  expect_hostile_refusal(upload(port, token, with_name("other"), "%ff"), 400, "bad_parameter", "name");
  // A name in another script is fine, and comes back as it went in.
  const auto ok = upload(port, token, with_name("\xe7\x9b\xb8\xe6\x92\xb2", nudged_variant(stored_xml, 0.75)));
  ASSERT_EQ(ok.status, 201u) << ok.body;
  EXPECT_EQ(ok.json()["name"], "\xe7\x9b\xb8\xe6\x92\xb2");
  expect_intact(2);
}

TEST_F(HostileInputTest, AuthorizationHeadersOfAnyBytesAreJustWrongTokens) {
  for (const auto& value : {"Bearer \xff\xfe"s, "Bearer sst_\xc0\xaf"s, "\x80\x81"s, "Bearer "s + std::string(300, '\xe9')}) {
    const auto r = http_get(port, "/api/accounts/me", {{"Authorization", value}});
    EXPECT_TRUE(r.status == 401 || r.status == 400) << r.status;
    EXPECT_TRUE(soda::valid_utf8(r.body));
    EXPECT_TRUE(nlohmann::json::parse(r.body, nullptr, false).is_object()) << r.body;
  }
  expect_intact();
}

TEST_F(HostileInputTest, IntegersBeyondTheirRangeAreRefusedNeverTruncated) {
  const auto auth = bearer(token);
  const auto other = upload(port, token, nudged_variant(stored_xml, 0.5));
  ASSERT_EQ(other.status, 201u) << other.body;
  const auto id2 = std::to_string(other.json()["id"].get<long long>());
  const auto id1 = std::to_string(stored_id);
  const auto bout = [&](const std::string& extra) {
    return http_post(port, "/api/bouts", "{\"left\":" + id1 + ",\"right\":" + id2 + extra + "}", auth);
  };
  // 2^32 + 1 was stored as 1 by get<int>().
  for (const auto* s : {"4294967297", "2147483648", "-1", "0", "601", "18446744073709551615",
                        "9223372036854775808", "1e300", "1.5", "10.0", "1e2", "\"10\"", "true", "null"}) {
    expect_hostile_refusal(bout(",\"seconds\":"s + s), 400, "bad_parameter", "seconds");
  }
  expect_hostile_refusal(bout(",\"seconds\":1e400"), 400, "bad_request", "body");  // not JSON nlohmann reads
  for (const auto* id : {"18446744073709551617", "18446744073709551615", "9223372036854775808",
                         "-9223372036854775808", "0", "1.0", "1e3"}) {
    expect_hostile_refusal(http_post(port, "/api/bouts", "{\"left\":"s + id + ",\"right\":" + id2 + "}", auth),
                   400, "bad_parameter", "left");
  }
  // The largest id is a valid id, just not one that exists.
  expect_hostile_refusal(http_post(port, "/api/bouts", "{\"left\":9223372036854775807,\"right\":" + id2 + "}", auth),
                 404, "not_found", "left");
  const std::string league =
      R"({"name":"big","start_at":")" + tomorrow() + R"(","round_interval":3600)";
  for (const auto* field : {"seconds", "max_entries", "round_interval"}) {
    for (const auto* v : {"4294967297", "18446744073709551616", "-4294967295", "2.0"}) {
      expect_hostile_refusal(http_post(port, "/api/leagues", league + ",\"" + field + "\":" + v + "}", auth), 400,
                     "bad_parameter", field);
    }
  }
  // A start past 2262 overflowed the clock's nanoseconds when compared with now.
  for (const auto* year : {"2263", "2347", "9999"}) {
    const auto far = http_post(port, "/api/leagues",
                               R"({"name":"far","start_at":")" + std::string(year) + R"(-01-01T18:00:00Z"})", auth);
    expect_hostile_refusal(far, 400, "bad_parameter", "start_at");
    EXPECT_EQ(message_of(far), "start_at is more than a year ahead");
  }
  expect_hostile_refusal(http_post(port, "/api/leagues/1/entries", R"({"model_id":4294967297})", auth), 404,
                 "not_found");
  const auto created = http_post(port, "/api/leagues", league + "}", auth);
  ASSERT_EQ(created.status, 201u) << created.body;
  const auto lid = std::to_string(created.json()["id"].get<long long>());
  for (const auto* v : {"18446744073709551615", "9223372036854775808", "1.0", "-1", "0"}) {
    expect_hostile_refusal(http_post(port, "/api/leagues/" + lid + "/entries", "{\"model_id\":"s + v + "}", auth),
                   400, "bad_parameter", "model_id");
  }
  // 2^32 + 1 is a model id that does not exist, not model 1.
  const auto big = http_post(port, "/api/leagues/" + lid + "/entries", R"({"model_id":4294967297})", auth);
  expect_hostile_refusal(big, 404, "not_found", "model_id");
  EXPECT_EQ(message_of(big), "there is no model 4294967297");
  // Paging: offsets up to 10^6, and nothing that overflows offset + limit.
  for (const auto* path : {"/api/ladder", "/api/models", "/api/leagues"}) {
    for (const auto* q : {"?offset=2147483647", "?offset=1000001", "?offset=4294967296",
                          "?offset=99999999999999999999", "?offset=-1", "?limit=2147483647",
                          "?limit=0", "?offset=1e3"}) {
      expect_hostile_refusal(http_get(port, path + std::string(q)), 400, "bad_parameter");
    }
    const auto last = http_get(port, path + std::string("?offset=1000000&limit=200"));
    EXPECT_EQ(last.status, 200u) << last.body;
  }
  // The one bout this test asked for that was valid is the only one queued.
  const auto good = bout(",\"seconds\":1");
  EXPECT_EQ(good.status, 202u) << good.body;
  expect_intact(2);
}

TEST_F(HostileInputTest, ALockedDatabaseIsA503NotAnAbort) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  SQLite::Database holder(db().string(), SQLite::OPEN_READWRITE);
  // The server may be writing as the test starts (the ladder's first fit):
  // wait for it, as the server itself would.
  holder.setBusyTimeout(10000);
  holder.exec("BEGIN EXCLUSIVE");
  const auto started = std::chrono::steady_clock::now();
  const auto r = http_post(port, "/api/accounts", R"({"name":"bob"})");
  const std::chrono::duration<double> waited = std::chrono::steady_clock::now() - started;
  expect_hostile_refusal(r, 503, "busy");
  EXPECT_EQ(r.header("retry-after"), "1");
  // The server's busy timeout ran out first: it waited, and did not give up at once.
  EXPECT_GE(waited, busy_timeout * 0.8);
  const auto up = upload(port, token, nudged_variant(stored_xml, 0.5));
  expect_hostile_refusal(up, 503, "busy");
  holder.exec("ROLLBACK");
  // The process went on, and the write goes through once the lock is gone.
  EXPECT_EQ(http_post(port, "/api/accounts", R"({"name":"bob"})").status, 201u);
  const auto metrics = http_get(port, "/metrics").body;
  EXPECT_NE(metrics.find("sodasumo_handler_errors_total{source=\"http\",kind=\"busy\"} 2"), std::string::npos)
      << metrics;
  expect_intact();
}

// A database written before the edges were checked: a Latin-1 model name and
// league name stored raw. Every listing of them aborted the restarted server;
// migration 0004 repairs them when the server starts.
TEST(StoredNames, NamesThatAreNotUtf8AreRepairedOnStart) {
  SODA_SQLITE_ONLY();  // works on the SQLite file itself (its locks, triggers, PRAGMAs or SQL)

  temp_dir dir;
  const auto path = dir.path() / "old.db";
  const std::string xml = read_text(project_model_path("bulldozer"));
  const long long model = 1;
  {
    // As a server before migration 0004 left it: schema 3, and raw bytes
    // stored by the edges that did not check them.
    auto raw = soda::server::storage::database::open(
        path.string(), soda::server::storage::embedded_migrations().first(3));
    raw->write([&](soda::server::storage::sql::transaction& t) {
      t.run("INSERT INTO accounts(id, name, token_hash) VALUES (1, 'carol', X'00')");
      t.run("INSERT INTO models(id, owner_id, name, xml, canonical_hash, masses, springs, "
            "muscles, rating, deviation, volatility) "
            "VALUES (1, 1, CAST(X'636166E9' AS TEXT), ?, '0123456789abcdef0123456789abcdef', 1, 1, 1, 1500, 350, 0.06)",  // "caf\xe9"
            {xml});
      t.run("INSERT INTO leagues(owner_id, name, ruleset, seconds, start_at, round_interval, "
            "recurrence, max_entries, series_id) "
            "VALUES (1, CAST(X'4C696761C0AF' AS TEXT), 'arena', 60, ?, 3600, 'none', 16, 1)",  // "Liga" and an overlong '/'
            {std::string("2099-01-01T00:00:00.000Z")});
    });
    ASSERT_EQ(raw->schema_version(), 3);
  }
  auto c = test_config(path);
  c.ladder = false;
  running_server s(std::move(c));
  const auto list = http_get(s.port(), "/api/models");
  ASSERT_EQ(list.status, 200u) << soda::escape_utf8(list.body);
  EXPECT_EQ(list.json()["models"][0]["name"], "caf\xef\xbf\xbd");
  const auto leagues = http_get(s.port(), "/api/leagues");
  ASSERT_EQ(leagues.status, 200u) << soda::escape_utf8(leagues.body);
  EXPECT_EQ(leagues.json()["leagues"][0]["name"], "Liga\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(http_get(s.port(), "/api/models/" + std::to_string(model)).status, 200u);
  EXPECT_EQ(http_get(s.port(), "/api/models/" + std::to_string(model) + "/xml").body, xml);
  SQLite::Database raw(path.string(), SQLite::OPEN_READONLY);
  EXPECT_GE(raw.execAndGet("PRAGMA user_version").getInt(), 4);
  EXPECT_EQ(raw.execAndGet("SELECT name FROM models").getString(), "caf\xef\xbf\xbd");
  EXPECT_EQ(raw.execAndGet("SELECT xml FROM models").getString(), xml);
}

}  // namespace
