// The SQLite connection behind the seam and the database that lends it, on
// real files: typed values, RETURNING and change counts, the error kinds a
// caller acts on, rollback on a throw, and the migrations' version checks.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "server_fixture.hpp"
#include "storage/database.hpp"
#include "storage/sql/sqlite_connection.hpp"

namespace {

using namespace soda::server::storage;
using soda::test::temp_dir;

struct SqlConnectionTest : ::testing::Test {
  temp_dir dir;
  std::string path = (dir.path() / "sql.db").string();

  void SetUp() override { SODA_SQLITE_ONLY(); }

  sql::error_kind kind_of(sql::connection& c, std::string_view statement) {
    try {
      c.run(statement);
    } catch (const sql::error& e) {
      return e.kind();
    }
    ADD_FAILURE() << "no error from " << statement;
    return sql::error_kind::other;
  }
};

TEST_F(SqlConnectionTest, ValuesComeBackTyped) {
  sql::sqlite_connection c(path);
  c.run_script("CREATE TABLE t(id INTEGER PRIMARY KEY, n INTEGER, x REAL, s TEXT, b BLOB)");
  const std::vector<sql::value> params{std::int64_t{1} << 40, 0.1, std::string("caf\xc3\xa9"),
                                       std::monostate{}};
  const auto ins = c.run("INSERT INTO t(n, x, s, b) VALUES (?, ?, ?, ?) RETURNING id", params);
  ASSERT_EQ(ins.rows.size(), 1u);
  EXPECT_EQ(ins.front().int64(0), 1);
  EXPECT_EQ(ins.changes, 1);
  c.run("UPDATE t SET b = X'00FF' WHERE id = 1");
  const auto r = c.run("SELECT n, x, s, b, n + 0.5 FROM t").front();
  EXPECT_EQ(r.int64(0), std::int64_t{1} << 40);
  EXPECT_EQ(r.real(1), 0.1);
  EXPECT_EQ(r.text(2), "caf\xc3\xa9");
  EXPECT_EQ(r.text(3), std::string("\x00\xff", 2));  // a blob's bytes, as stored
  EXPECT_EQ(r.real(4), static_cast<double>(std::int64_t{1} << 40) + 0.5);
  EXPECT_THROW(r.text(0), sql::error);
  // A read after a write reports no changes of its own.
  EXPECT_EQ(c.run("SELECT count(*) FROM t").changes, 0);
  const std::vector<sql::value> five{std::int64_t{5}};
  EXPECT_EQ(c.run("UPDATE t SET n = n + 1 WHERE id > ?", five).changes, 0);
  EXPECT_EQ(c.run("DELETE FROM t").changes, 1);
}

TEST_F(SqlConnectionTest, ErrorsHaveTheKindACallerActsOn) {
  sql::sqlite_connection c(path);
  c.run_script(
      "CREATE TABLE p(id INTEGER PRIMARY KEY, name TEXT UNIQUE, n INTEGER CHECK (n >= 0));"
      "CREATE TABLE k(id INTEGER PRIMARY KEY, p_id INTEGER REFERENCES p(id));"
      "CREATE TRIGGER once BEFORE UPDATE OF name ON p BEGIN SELECT RAISE(ABORT, 'written once'); END;"
      "INSERT INTO p(id, name, n) VALUES (1, 'a', 1);");
  EXPECT_EQ(kind_of(c, "INSERT INTO p(name, n) VALUES ('a', 1)"), sql::error_kind::unique_violation);
  EXPECT_EQ(kind_of(c, "INSERT INTO p(id, name, n) VALUES (1, 'b', 1)"), sql::error_kind::unique_violation);
  EXPECT_EQ(kind_of(c, "INSERT INTO k(p_id) VALUES (7)"), sql::error_kind::foreign_key_violation);
  EXPECT_EQ(kind_of(c, "INSERT INTO p(name, n) VALUES ('c', -1)"), sql::error_kind::constraint);
  EXPECT_EQ(kind_of(c, "UPDATE p SET name = 'z'"), sql::error_kind::constraint);
  EXPECT_EQ(kind_of(c, "SELECT nothing FROM nowhere"), sql::error_kind::other);
  // The connection is still good after each.
  EXPECT_EQ(c.run("SELECT count(*) FROM p").front().int64(0), 1);
}

TEST_F(SqlConnectionTest, AnotherWritersLockIsBusy) {
  sql::sqlite_connection holder(path);
  holder.run_script("CREATE TABLE t(n INTEGER)");
  sql::sqlite_connection waiter(path, std::chrono::milliseconds(50));
  sql::transaction held(holder, sql::transaction_mode::write);
  held.run("INSERT INTO t VALUES (1)");
  try {
    sql::transaction t(waiter, sql::transaction_mode::write);
    ADD_FAILURE() << "took the write lock while another writer held it";
  } catch (const sql::error& e) {
    EXPECT_EQ(e.kind(), sql::error_kind::busy) << e.what();
  }
  held.commit();
  sql::transaction t(waiter, sql::transaction_mode::write);
  EXPECT_EQ(t.run("SELECT count(*) FROM t").front().int64(0), 1);
}

TEST_F(SqlConnectionTest, AThrowInsideAUnitOfWorkLeavesNothing) {
  auto db = database::open(path, {});
  db->write([](sql::transaction& t) { t.run("CREATE TABLE t(n INTEGER)"); });
  EXPECT_THROW(db->write([](sql::transaction& t) {
                 t.run("INSERT INTO t VALUES (1)");
                 throw std::runtime_error("halfway");
               }),
               std::runtime_error);
  EXPECT_EQ(db->read([](sql::transaction& t) { return t.run("SELECT count(*) FROM t").front().int64(0); }),
            0);
  // Units of work from many threads take turns on the one connection.
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&] {
      for (int j = 0; j < 25; ++j) db->write([](sql::transaction& t) { t.run("INSERT INTO t VALUES (1)"); });
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(db->read([](sql::transaction& t) { return t.run("SELECT count(*) FROM t").front().int64(0); }),
            100);
}

TEST_F(SqlConnectionTest, MigrationsRecordTheirVersionAndANewerFileIsRefused) {
  const std::vector<migration> two{{1, "0001_a.sql", "CREATE TABLE a(n INTEGER);"},
                                   {2, "0002_b.sql", "CREATE TABLE b(n INTEGER);"}};
  EXPECT_EQ(database::open(path, two)->schema_version(), 2);
  try {
    database::open(path, std::span(two).first(1));
    ADD_FAILURE() << "opened a file newer than its migrations";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this server's 1"), std::string::npos) << e.what();
  }
  // A migration that fails leaves the file at the version before it.
  const std::vector<migration> bad{two[0], two[1], {3, "0003_bad.sql", "CREATE TABLE c(n INTEGER); nonsense;"}};
  EXPECT_THROW(database::open(path, bad), std::runtime_error);
  EXPECT_EQ(database::open(path, two)->schema_version(), 2);
}

TEST_F(SqlConnectionTest, AnUnreachablePostgresServerIsOneSentenceWithoutThePassword) {
  try {
    database::open("postgresql://soda:hunter2@127.0.0.1:1/soda?connect_timeout=2");
    ADD_FAILURE() << "opened a PostgreSQL server that is not there";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot open the PostgreSQL database postgresql://soda:***@127.0.0.1:1/"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find("hunter2"), std::string::npos) << what;
  }
}

}  // namespace
