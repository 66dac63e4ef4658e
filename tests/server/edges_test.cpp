// The pieces every request edge is built from, one by one: query decoding,
// JSON objects and their integer fields, paging bounds, names, the handler
// guard (http/handler_guard) and the SQL functions the migrations use.
#include <gtest/gtest.h>

#include <SQLiteCpp/Database.h>
#include <sqlite3.h>

#include <limits>
#include <optional>

#include "http/handler_guard.hpp"
#include "http/request_parsing.hpp"
#include "storage/sql/sqlite_connection.hpp"
#include "storage/sql_functions.hpp"

namespace {

using namespace soda::server;
using namespace soda::server::http;
using nlohmann::json;

TEST(QueryParsing, DecodesAndRefusesWhatIsNotUtf8) {
  const auto ok = parse_query("owner=caf%C3%A9&x");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->at("owner"), "caf\xc3\xa9");
  EXPECT_EQ(ok->at("x"), "");
  const auto bad_value = parse_query("owner=%ff");
  ASSERT_FALSE(bad_value);
  EXPECT_EQ(bad_value.error().where, "owner");
  EXPECT_EQ(bad_value.error().message,
            "the value of query parameter 'owner' is not valid UTF-8 (byte 0xff at offset 0)");
  const auto bad_key = parse_query("a%c0%afb=1");
  ASSERT_FALSE(bad_key);
  EXPECT_EQ(bad_key.error().where, "a\\xc0\\xafb");
  for (const auto* q : {"x=%ed%a0%80", "x=%f8%88%80%80%80", "x=%e2%82", "%80"}) {
    EXPECT_FALSE(parse_query(q)) << q;
  }
}

TEST(Paging, BoundsOffsetAndLimit) {
  using q = std::map<std::string, std::string>;
  EXPECT_EQ(parse_paging(q{{"offset", "1000000"}, {"limit", "200"}})->offset, max_offset);
  for (const auto* v : {"1000001", "2147483647", "2147483648", "-1", "1e3", "", " 1", "+1"}) {
    const auto p = parse_paging(q{{"offset", v}});
    ASSERT_FALSE(p) << v;
    EXPECT_EQ(p.error().where, "offset");
    EXPECT_EQ(p.error().message, "offset must be a whole number from 0 to 1000000");
  }
  for (const auto* v : {"0", "201", "2147483648", "1.0"}) EXPECT_FALSE(parse_paging(q{{"limit", v}})) << v;
  // Nothing a client can send makes offset + limit overflow an int.
  static_assert(max_offset + max_page > max_offset);
  static_assert(static_cast<long long>(max_offset) + max_page <= std::numeric_limits<int>::max());
}

TEST(JsonBodies, MustBeUtf8JsonObjects) {
  EXPECT_TRUE(parse_json_object(R"({"a":1})", "{}"));
  const auto bad = parse_json_object("{\"a\":\"\xff\"}", "{}");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, "body");
  EXPECT_EQ(bad.error().message, "the body is not valid UTF-8 (byte 0xff at offset 6)");
  for (const auto* b : {"", "[]", "1", "{", R"({"a":"\ud800"})", "{\"a\":1}\xc0"}) {
    EXPECT_FALSE(parse_json_object(b, "{}")) << b;
  }
}

TEST(JsonIntegers, ReadWithinTheirRangeOrRefused) {
  const auto field = [](const std::string& text, std::int64_t lo, std::int64_t hi) {
    return int_field(json::parse(R"({"n":)" + text + "}"), "n", lo, hi);
  };
  EXPECT_EQ(**field("600", 1, 600), 600);
  EXPECT_EQ(**field("-5", -10, 10), -5);
  EXPECT_EQ(**field("9223372036854775807", 0, std::numeric_limits<std::int64_t>::max()),
            std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(**field("-9223372036854775808", std::numeric_limits<std::int64_t>::min(), 0),
            std::numeric_limits<std::int64_t>::min());
  // get<int>() made 4294967297 a 1; get<int64_t>() makes 2^64 - 1 a -1.
  for (const auto* t : {"4294967297", "601", "0", "18446744073709551615", "9223372036854775808",
                        "18446744073709551616", "1e300", "1.0", "1.5", "-1", "\"5\"", "true", "null",
                        "[1]", "{}"}) {
    const auto v = field(t, 1, 600);
    ASSERT_FALSE(v) << t;
    EXPECT_EQ(v.error().where, "n");
    EXPECT_EQ(v.error().message, "n must be a whole number from 1 to 600");
  }
  EXPECT_EQ(int_field(json::object(), "n", 1, 2).value(), std::nullopt);
  // Past the range of a double, nlohmann refuses the text itself: the body is not JSON.
  EXPECT_FALSE(parse_json_object(R"({"n":1e400})", "{}"));
  EXPECT_EQ(model_id_field(json{{"left", 7}}, "left").value(), 7);
  for (const auto& v : {json(0), json(-1), json(1.0), json("7"), json(18446744073709551615ull)}) {
    const auto id = model_id_field(json{{"left", v}}, "left");
    ASSERT_FALSE(id) << v.dump();
    EXPECT_EQ(id.error().message, "left must be a model id");
  }
  EXPECT_FALSE(model_id_field(json::object(), "left"));
}

TEST(Names, ModelNamesAreUtf8WithoutControls) {
  EXPECT_TRUE(valid_model_name("caf\xc3\xa9 \xf0\x9f\x98\x80"));
  EXPECT_FALSE(valid_model_name("caf\xe9"));
  EXPECT_FALSE(valid_model_name("\xed\xa0\x80"));
  EXPECT_FALSE(valid_model_name(std::string("a\0b", 3)));
  EXPECT_FALSE(valid_model_name(""));
  EXPECT_FALSE(valid_model_name(std::string(65, 'a')));
}

struct GuardTest : ::testing::Test {
  metrics stats{std::vector<std::string>{"GET /x"}};
  request req{beast_http::verb::get, "/api/x?\xff", 11};
  std::optional<unsigned> answered;
  int answers = 0;

  responder sink() {
    return [this](reply r) {
      answered = r.status;
      ++answers;
    };
  }
  std::string rendered() const { return stats.render({}); }
};

TEST_F(GuardTest, ABugIsA500AndCounted) {
  guard(req, stats, sink(), [](responder) { throw std::logic_error("a bug \xff"); });
  EXPECT_EQ(answered.value_or(0), 500u);
  EXPECT_EQ(answers, 1);
  EXPECT_NE(rendered().find("sodasumo_handler_errors_total{source=\"http\",kind=\"internal\"} 1"),
            std::string::npos);
}

TEST_F(GuardTest, DatabaseBusyIsA503) {
  using soda::server::storage::sql::error;
  using soda::server::storage::sql::error_kind;
  using soda::server::storage::sql::translate;
  guard(req, stats, sink(), [](responder) { throw error(error_kind::busy, "database is locked"); });
  EXPECT_EQ(answered.value_or(0), 503u);
  // SQLite's locked, as the SQLite connection translates it.
  guard(req, stats, sink(), [](responder) {
    throw translate(SQLite::Exception("database table is locked", SQLITE_LOCKED));
  });
  EXPECT_EQ(answered.value_or(0), 503u);
  EXPECT_NE(rendered().find("sodasumo_handler_errors_total{source=\"http\",kind=\"busy\"} 2"),
            std::string::npos);
  guard(req, stats, sink(), [](responder) { throw error(error_kind::constraint, "constraint"); });
  EXPECT_EQ(answered.value_or(0), 500u);
}

TEST_F(GuardTest, AnswersOnceAndAnswersADroppedResponder) {
  // Answered, then threw: the answer stands, the error is still counted.
  guard(req, stats, sink(), [](responder r) {
    r(error_reply(11, beast_http::status::ok, "x", "y"));
    r(error_reply(11, beast_http::status::ok, "x", "y"));
    throw 42;  // not even a std::exception
  });
  EXPECT_EQ(answered.value_or(0), 200u);
  EXPECT_EQ(answers, 1);
  // Kept for later (as a worker job would), then dropped unanswered: a 500.
  responder kept;
  answers = 0;
  guard(req, stats, sink(), [&](responder r) { kept = std::move(r); });
  EXPECT_EQ(answers, 0);
  kept = nullptr;
  EXPECT_EQ(answers, 1);
  EXPECT_EQ(answered.value_or(0), 500u);
  EXPECT_EQ(describe_request(req), "GET /api/x?\\xff");
}

TEST(SqlFunctions, JudgeAndRepairTextAndBlobs) {
  SQLite::Database db(":memory:", SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
  soda::server::storage::register_sql_functions(db);
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_valid('caf\xc3\xa9')").getInt(), 1);
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_valid(X'636166E9')").getInt(), 0);
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_valid(CAST(X'636166E9' AS TEXT))").getInt(), 0);
  EXPECT_TRUE(db.execAndGet("SELECT soda_utf8_valid(NULL)").isNull());
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_valid(5)").getInt(), 5);
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_repair(X'636166E9')").getString(), "caf\xef\xbf\xbd");
  EXPECT_EQ(db.execAndGet("SELECT typeof(soda_utf8_repair(X'636166E9'))").getString(), "text");
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_repair('ok')").getString(), "ok");
  // Cut to 5 bytes: "caf" and the 3-byte U+FFFD would be 6, so "caf".
  EXPECT_EQ(db.execAndGet("SELECT soda_utf8_repair(X'636166E9', 5)").getString(), "caf");
}

}  // namespace
