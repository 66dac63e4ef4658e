// The PostgreSQL backend against a real PostgreSQL 15 (scripts/postgres.sh;
// skipped when SODASUMO_TEST_POSTGRES is unset): values through the seam,
// placeholders, error kinds from real violations, the schema and its
// migrations, lease claims from concurrent sessions, LISTEN/NOTIFY, the pool.
#include <gtest/gtest.h>

#include <SQLiteCpp/Database.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include "postgres_fixture.hpp"
#include "server_fixture.hpp"
#include "storage/database.hpp"
#include "storage/postgres/migrations.hpp"
#include "storage/sql/postgres_listener.hpp"
#include "storage/sql/postgres_placeholders.hpp"
#include "storage/sql/postgres_pool.hpp"

namespace {

using namespace soda::server::storage;
using namespace std::chrono_literals;
using sql::error_kind;

using PostgresTest = soda::test::postgres_fixture;

TEST(PostgresPlaceholders, AreNumberedOutsideStringsIdentifiersAndComments) {
  const auto n = sql::number_placeholders(
      "SELECT ?, '?''?', \"a?\", E'\\'?', $$?$$, $tag$ ? $tag$, a$b, ? -- ?\n"
      "/* ? /* ? */ ? */ ?");
  EXPECT_EQ(n.text,
            "SELECT $1, '?''?', \"a?\", E'\\'?', $$?$$, $tag$ ? $tag$, a$b, $2 -- ?\n"
            "/* ? /* ? */ ? */ $3");
  EXPECT_EQ(n.parameters, 3u);
  EXPECT_EQ(sql::number_placeholders("SELECT 'it''s' || ?").text, "SELECT 'it''s' || $1");
  EXPECT_EQ(sql::number_placeholders("SELECT '?").parameters, 0u);  // unterminated: the server says so
}

TEST_F(PostgresTest, ValuesRoundTripExactly) {
  auto c = connect();
  c->run_script("CREATE TABLE v (i BIGINT, d DOUBLE PRECISION, t TEXT, b BYTEA)");
  for (const std::int64_t i : {std::numeric_limits<std::int64_t>::min(),
                               std::numeric_limits<std::int64_t>::max(), std::int64_t{0},
                               std::int64_t{-1}}) {
    const sql::value p[] = {i};
    EXPECT_EQ(c->run("SELECT ?", p).front().int64(0), i);
    c->run("INSERT INTO v(i) VALUES (?)", p);
    EXPECT_EQ(c->run("SELECT i FROM v WHERE i = ?", p).front().int64(0), i);
  }
  for (const double d : {0.1, 1e308, -0.0, 5e-324, 1.0 / 3.0, 2.2250738585072014e-308,
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    const sql::value p[] = {d};
    EXPECT_EQ(std::bit_cast<std::uint64_t>(c->run("SELECT ?", p).front().real(0)),
              std::bit_cast<std::uint64_t>(d))
        << d;
    c->run_script("DELETE FROM v");
    c->run("INSERT INTO v(d) VALUES (?)", p);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(c->run("SELECT d FROM v").front().real(0)),
              std::bit_cast<std::uint64_t>(d))
        << d;
  }
  const sql::value nan[] = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_TRUE(std::isnan(c->run("SELECT ?", nan).front().real(0)));

  const std::string text = "Zürich ⚽ 日本 \"quoted\" 'single' \\ back";
  const std::string bytes("\0\xff\x01\\x00", 6);
  const sql::value row[] = {text, bytes, std::monostate{}};
  c->run("INSERT INTO v(t, b, i) VALUES (?, ?, ?)", row);
  const sql::result r = c->run("SELECT t, b, i, d FROM v WHERE t IS NOT NULL");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.front().text(0), text);
  EXPECT_EQ(r.front().text(1), bytes);
  EXPECT_TRUE(r.front().is_null(2));
  EXPECT_TRUE(r.front().is_null(3));
  const sql::value as_text[] = {text};
  EXPECT_EQ(c->run("SELECT ?", as_text).front().text(0), text);

  const sql::row typed =
      c->run("SELECT true, false, 7::int2, 8::int4, 2.5::numeric, 1.5::real, 'x'::varchar").front();
  EXPECT_EQ(typed.int64(0), 1);
  EXPECT_EQ(typed.int64(1), 0);
  EXPECT_EQ(typed.int64(2), 7);
  EXPECT_EQ(typed.int64(3), 8);
  EXPECT_EQ(typed.real(4), 2.5);
  EXPECT_EQ(typed.real(5), 1.5);
  EXPECT_EQ(typed.text(6), "x");

  EXPECT_EQ(c->run("UPDATE v SET t = 'y'").changes, 2);  // the last double and the text row
  EXPECT_EQ(c->run("DELETE FROM v WHERE i IS NULL AND t = 'none'").changes, 0);
}

TEST_F(PostgresTest, AQuestionMarkInAStringIsNotAParameter) {
  auto c = connect();
  const sql::value p[] = {std::int64_t{5}};
  const sql::row r = c->run("SELECT '?' AS q, /* ? */ ? AS p, \"?\" FROM (SELECT 1 AS \"?\") t", p).front();
  EXPECT_EQ(r.text(0), "?");
  EXPECT_EQ(r.int64(1), 5);
  EXPECT_EQ(r.int64(2), 1);
  const sql::value two[] = {std::int64_t{1}, std::int64_t{2}};
  EXPECT_THROW(c->run("SELECT ?", two), sql::error);
}

// Prepared per session and per parameter signature: the same text with a
// NULL, then an integer, then text, gives each its own answer; past the
// cache's capacity the oldest are deallocated and prepared again when used.
TEST_F(PostgresTest, PreparedStatementsFollowTheirParametersAndOutliveTheirCache) {
  auto c = connect();
  const auto coalesce = [&](const sql::value& v) {
    const sql::value p[] = {v};
    return c->run("SELECT COALESCE(?, 7)", p).front().real(0);
  };
  // Prepared with NULL, the parameter is inferred as an integer; a double
  // then needs a statement of its own, or "2.5" would be refused.
  EXPECT_EQ(coalesce(std::monostate{}), 7);
  EXPECT_EQ(coalesce(2.5), 2.5);
  EXPECT_EQ(coalesce(std::int64_t{3}), 3);
  for (std::size_t i = 0; i < sql::postgres_connection::prepared_capacity + 10; ++i) {
    const sql::value p[] = {static_cast<std::int64_t>(i)};
    EXPECT_EQ(c->run("SELECT ? + " + std::to_string(i), p).front().int64(0), static_cast<std::int64_t>(2 * i));
  }
  EXPECT_EQ(coalesce(2.5), 2.5);  // deallocated long ago: prepared again
  EXPECT_EQ(c->run("SELECT count(*) FROM pg_prepared_statements").front().int64(0),
            static_cast<std::int64_t>(sql::postgres_connection::prepared_capacity));
}

// A migrated schema with one account and two models, as the queue needs.
std::unique_ptr<sql::postgres_connection> migrated(const soda::test::postgres_fixture& f) {
  auto c = f.connect();
  postgres::migrate(*c);
  c->run_script(
      "INSERT INTO accounts(name, token_hash) VALUES ('alice', '\\x00ff');"
      "INSERT INTO models(owner_id, name, xml, canonical_hash, masses, springs, muscles, "
      "rating, deviation, volatility) VALUES (1, 'a', '<x/>', 'h1', 3, 2, 1, 1500, 350, 0.06),"
      " (1, 'b', '<x/>', 'h2', 3, 2, 1, 1500, 350, 0.06)");
  return c;
}

void queue_bouts(sql::connection& c, int n) {
  for (int i = 0; i < n; ++i) {
    const sql::value p[] = {std::int64_t{i % 3}};
    c.run("INSERT INTO bouts(kind, priority, left_id, right_id, ruleset, seconds, left_dir, right_dir) "
          "VALUES ('challenge', ?, 1, 2, 'classic', 10, 'right', 'left')",
          p);
  }
}

error_kind kind_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const sql::error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no sql::error";
  return error_kind::other;
}

TEST_F(PostgresTest, ViolationsHaveTheirKinds) {
  auto c = migrated(*this);
  EXPECT_EQ(kind_of([&] { c->run_script("INSERT INTO accounts(name, token_hash) VALUES ('alice', '\\x01')"); }),
            error_kind::unique_violation);
  EXPECT_EQ(kind_of([&] {
              c->run_script("INSERT INTO models(owner_id, name, xml, canonical_hash, masses, springs, "
                            "muscles, rating, deviation, volatility) "
                            "VALUES (99, 'x', '', 'h9', 1, 1, 1, 0, 0, 0)");
            }),
            error_kind::foreign_key_violation);
  EXPECT_EQ(kind_of([&] {
              c->run_script("INSERT INTO bouts(kind, priority, left_id, right_id, ruleset, seconds, "
                            "left_dir, right_dir) VALUES ('brawl', 0, 1, 2, 'classic', 10, 'r', 'l')");
            }),
            error_kind::constraint);
  // The "written once" trigger, as SQLite's RAISE(ABORT) is a constraint error.
  queue_bouts(*c, 1);
  c->run_script("UPDATE bouts SET status = 'done'");
  EXPECT_EQ(kind_of([&] { c->run_script("UPDATE bouts SET score = 3"); }), error_kind::constraint);
  EXPECT_EQ(kind_of([&] { c->run_script("SELEC 1"); }), error_kind::other);
  EXPECT_TRUE(c->idle());
}

TEST_F(PostgresTest, ALockTimeoutIsBusy) {
  auto a = migrated(*this);
  auto b = connect();
  a->begin(sql::transaction_mode::write);
  a->run_script("SELECT * FROM accounts WHERE id = 1 FOR UPDATE");
  b->run_script("SET lock_timeout = '50ms'");
  b->begin(sql::transaction_mode::write);
  EXPECT_EQ(kind_of([&] { b->run_script("UPDATE accounts SET name = 'bob' WHERE id = 1"); }),
            error_kind::busy);
  b->rollback();
  a->rollback();
  EXPECT_TRUE(a->idle());
  EXPECT_TRUE(b->idle());
}

TEST_F(PostgresTest, ACommitAfterAFailedStatementThrowsAndKeepsNothing) {
  auto c = migrated(*this);
  {
    sql::transaction txn(*c, sql::transaction_mode::write);
    txn.run("UPDATE accounts SET name = 'carol' WHERE id = 1");
    EXPECT_THROW(txn.run("INSERT INTO accounts(name, token_hash) VALUES ('x', '\\x00ff')"),
                 sql::error);
    EXPECT_THROW(txn.commit(), sql::error);
  }
  EXPECT_TRUE(c->idle());
  EXPECT_EQ(c->run("SELECT name FROM accounts").front().text(0), "alice");
  {
    sql::transaction txn(*c, sql::transaction_mode::read);
    EXPECT_THROW(txn.run("UPDATE accounts SET name = 'dave'"), sql::error);  // READ ONLY
  }
  EXPECT_TRUE(c->idle());
}

TEST_F(PostgresTest, MigrationsApplyOnceAndASecondRunChangesNothing) {
  auto c = connect();
  const int newest = postgres::postgres_migrations().back().version;
  EXPECT_EQ(postgres::schema_version(*c), 0);
  EXPECT_EQ(postgres::migrate(*c), newest);
  EXPECT_EQ(postgres::migrate(*c), newest);
  EXPECT_EQ(c->run("SELECT count(*) FROM schema_migrations").front().int64(0),
            static_cast<std::int64_t>(postgres::postgres_migrations().size()));
  EXPECT_EQ(c->run("SELECT count(*) FROM pg_locks WHERE locktype = 'advisory' AND pid = pg_backend_pid()").front().int64(0), 0);
}

TEST_F(PostgresTest, TwoNodesMigratingAtOnceApplyEachMigrationOnce) {
  for (int round = 0; round < 3; ++round) {
    soda::test::postgres_schema fresh(soda::test::postgres_server_url());
    std::atomic<int> failures{0};
    std::vector<std::thread> nodes;
    for (int i = 0; i < 2; ++i) {
      nodes.emplace_back([&] {
        try {
          sql::postgres_connection c(fresh.url());
          postgres::migrate(c);
        } catch (const std::exception& e) {
          ADD_FAILURE() << e.what();
          ++failures;
        }
      });
    }
    for (auto& t : nodes) t.join();
    EXPECT_EQ(failures, 0);
    sql::postgres_connection c(fresh.url());
    EXPECT_EQ(c.run("SELECT count(*) FROM schema_migrations").front().int64(0),
              static_cast<std::int64_t>(postgres::postgres_migrations().size()));
  }
}

TEST_F(PostgresTest, ADatabaseNewerThanTheServerIsRefused) {
  auto c = connect();
  postgres::migrate(*c);
  c->run_script("INSERT INTO schema_migrations(version, name) VALUES (999, '0999_future.sql')");
  EXPECT_THROW(postgres::migrate(*c), std::runtime_error);
  EXPECT_EQ(postgres::schema_version(*c), 999);
}

// The same tables, columns (in order), indexes and triggers as SQLite's schema.
TEST_F(PostgresTest, TheSchemaHasSQLitesTablesColumnsIndexesAndTriggers) {
  soda::test::temp_dir dir;
  const auto lite_path = (dir.path() / "schema.db").string();
  soda::server::storage::database::open(lite_path);  // migrated, then read as a plain file
  SQLite::Database lite(lite_path);
  auto c = connect();
  postgres::migrate(*c);

  std::map<std::string, std::vector<std::string>> lite_tables, pg_tables;
  SQLite::Statement tables(lite, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  while (tables.executeStep()) {
    const std::string t = tables.getColumn(0).getString();
    SQLite::Statement columns(lite, "SELECT name FROM pragma_table_info(?) ORDER BY cid");
    columns.bind(1, t);
    while (columns.executeStep()) lite_tables[t].push_back(columns.getColumn(0).getString());
  }
  for (const sql::row& r :
       c->run("SELECT table_name, column_name FROM information_schema.columns "
              "WHERE table_schema = current_schema() AND table_name <> 'schema_migrations' "
              "ORDER BY table_name, ordinal_position")
           .rows) {
    pg_tables[r.text(0)].push_back(r.text(1));
  }
  EXPECT_EQ(pg_tables, lite_tables);

  auto names = [](SQLite::Database& db, const char* type) {
    std::set<std::string> out;
    SQLite::Statement q(db, "SELECT name FROM sqlite_master WHERE type = ? AND sql IS NOT NULL");
    q.bind(1, type);
    while (q.executeStep()) out.insert(q.getColumn(0).getString());
    return out;
  };
  std::set<std::string> pg_indexes, pg_triggers;
  for (const sql::row& r :
       c->run("SELECT indexname FROM pg_indexes i WHERE schemaname = current_schema() AND NOT EXISTS "
              "(SELECT 1 FROM pg_constraint k WHERE k.conindid = "
              "(quote_ident(i.schemaname) || '.' || quote_ident(i.indexname))::regclass)")
           .rows) {
    pg_indexes.insert(r.text(0));
  }
  for (const sql::row& r : c->run("SELECT DISTINCT trigger_name FROM information_schema.triggers "
                                  "WHERE trigger_schema = current_schema()")
                               .rows) {
    pg_triggers.insert(r.text(0));
  }
  EXPECT_EQ(pg_indexes, names(lite, "index"));
  EXPECT_EQ(pg_triggers, names(lite, "trigger"));
}

TEST_F(PostgresTest, ANotificationArrivesWhenItsTransactionCommits) {
  sql::postgres_listener listener(schema->url());
  listener.listen("soda_models");
  auto c = connect();
  c->begin(sql::transaction_mode::write);
  const sql::value notice[] = {std::string("soda_models"), std::string("model 7")};
  c->run("SELECT pg_notify(?, ?)", notice);
  EXPECT_FALSE(listener.wait(100ms));  // not before the commit
  c->commit();
  const auto n = listener.wait(10s);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->channel, "soda_models");
  EXPECT_EQ(n->payload, "model 7");
  EXPECT_NE(n->sender_pid, listener.backend_pid());

  listener.notify("soda_other", "ignored");  // nobody listens there
  listener.notify("soda_models", "own");
  const auto own = listener.wait(10s);
  ASSERT_TRUE(own);
  EXPECT_EQ(own->payload, "own");
  EXPECT_EQ(own->sender_pid, listener.backend_pid());
}

TEST_F(PostgresTest, AnInterruptEndsAWait) {
  sql::postgres_listener listener(schema->url());
  listener.listen("soda_quiet");
  const auto start = std::chrono::steady_clock::now();
  std::thread stopper([&] {
    std::this_thread::sleep_for(50ms);
    listener.interrupt();
  });
  EXPECT_FALSE(listener.wait(120s));
  stopper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 60s);
}

TEST_F(PostgresTest, APoolHandsOutAtMostItsSizeAndReplacesABrokenSession) {
  sql::postgres_pool pool(schema->url(), 2);
  std::optional<sql::postgres_pool::lease> a(pool.acquire());
  auto b = pool.acquire();
  std::atomic<bool> third{false};
  std::thread waiter([&] {
    auto c = pool.acquire();
    third = true;
  });
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(third);
  a.reset();
  waiter.join();
  EXPECT_TRUE(third);

  EXPECT_EQ(kind_of([&] { b->run_script("SELECT pg_terminate_backend(pg_backend_pid())"); }),
            error_kind::busy);
  { auto moved = std::move(b); }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(pool.acquire()->run("SELECT 1").front().int64(0), 1);
}

}  // namespace
