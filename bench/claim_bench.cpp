// claim_bench: the work queue's claim and complete transactions per second
// (issue 16's figure for docs/scale.md) on a real PostgreSQL 15 with 1, 2, 4
// and 8 client sessions, each a worker that claims the next bout with a lease
// (FOR UPDATE SKIP LOCKED) and completes it as the lease's holder, in two
// transactions, as fast as it can. The same statements on SQLite (one
// connection behind a mutex, as the server has it today, WAL and
// synchronous=NORMAL) are the baseline in the same run. Prints the median of
// the repetitions per row.
//
//   scripts/postgres.sh start        # durable: fsync on
//   build/release/bench/claim_bench "$(scripts/postgres.sh url)" [seconds] [repetitions]
#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "storage/database.hpp"
#include "storage/bouts.hpp"
#include "storage/postgres/migrations.hpp"
#include "storage/sql/postgres_connection.hpp"

namespace {

using namespace soda::server::storage;
namespace fs = std::filesystem;

// SQLiteCpp behind the seam, just enough for the queue's statements, so the
// bench holds the SQLite connection as directly as it holds PostgreSQL's.
class sqlite_bench_connection final : public sql::connection {
 public:
  explicit sqlite_bench_connection(SQLite::Database& db) : db_(db) {}
  sql::dialect dialect() const override { return sql::dialect::sqlite; }
  sql::result run(std::string_view statement, std::span<const sql::value> params) override {
    SQLite::Statement q(db_, std::string(statement));
    for (std::size_t i = 0; i < params.size(); ++i) {
      const int at = static_cast<int>(i + 1);
      if (const auto* n = std::get_if<std::int64_t>(&params[i])) {
        q.bind(at, *n);
      } else if (const auto* d = std::get_if<double>(&params[i])) {
        q.bind(at, *d);
      } else if (const auto* s = std::get_if<std::string>(&params[i])) {
        q.bind(at, *s);
      } else {
        q.bind(at);
      }
    }
    sql::result out;
    while (q.executeStep()) {
      std::vector<sql::value> cells;
      for (int c = 0; c < q.getColumnCount(); ++c) {
        const SQLite::Column col = q.getColumn(c);
        if (col.isInteger()) {
          cells.emplace_back(col.getInt64());
        } else if (col.isFloat()) {
          cells.emplace_back(col.getDouble());
        } else if (col.isNull()) {
          cells.emplace_back(std::monostate{});
        } else {
          cells.emplace_back(col.getString());
        }
      }
      out.rows.emplace_back(std::move(cells));
    }
    out.changes = db_.getChanges();
    return out;
  }
  void run_script(std::string_view statements) override { db_.exec(std::string(statements)); }
  void begin(sql::transaction_mode mode) override {
    db_.exec(mode == sql::transaction_mode::write ? "BEGIN IMMEDIATE" : "BEGIN");
  }
  void commit() override { db_.exec("COMMIT"); }
  void rollback() override {
    try {
      db_.exec("ROLLBACK");
    } catch (const SQLite::Exception&) {
      // Nothing was open.
    }
  }

 private:
  SQLite::Database& db_;
};

std::string utc_text(std::chrono::system_clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
  const std::time_t s = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms % 1000));
  return buffer;
}

// One worker's loop: claim, complete, until the time is up; returns the
// bouts it completed. `lock` is the SQLite connection's mutex (none for PostgreSQL).
long work(sql::connection& c, const std::string& holder, std::chrono::steady_clock::time_point end,
          std::mutex* lock) {
  stored_result result;
  result.score = 3;
  result.winner = soda::winner::left;
  result.frames = 501;
  result.trajectory_hash = "0123456789abcdef";
  long completed = 0;
  while (std::chrono::steady_clock::now() < end) {
    const auto now = std::chrono::system_clock::now();
    const std::string now_text = utc_text(now), deadline = utc_text(now + std::chrono::seconds(30));
    std::optional<bout_record> bout;
    {
      std::unique_lock guard = lock ? std::unique_lock(*lock) : std::unique_lock<std::mutex>();
      sql::transaction txn(c, sql::transaction_mode::write);
      bout = bouts::claim_next(txn, true, {holder, deadline}, now_text);
      txn.commit();
    }
    if (!bout) break;  // the queue ran dry: the run is too long for its queue
    {
      std::unique_lock guard = lock ? std::unique_lock(*lock) : std::unique_lock<std::mutex>();
      sql::transaction txn(c, sql::transaction_mode::write);
      if (!bouts::finish(txn, bout->id, holder, result, "bench", now_text)) {
        std::fprintf(stderr, "claim_bench: bout %lld was not %s's\n", static_cast<long long>(bout->id),
                     holder.c_str());
        std::exit(1);
      }
      txn.commit();
    }
    ++completed;
  }
  return completed;
}

// After the account (whose token hash is a BLOB or a BYTEA literal).
constexpr const char* seed_models =
    "INSERT INTO models(owner_id, name, xml, canonical_hash, masses, springs, muscles, rating, "
    "deviation, volatility) VALUES (1, 'a', '<x/>', 'h1', 3, 2, 1, 1500, 350, 0.06), "
    "(1, 'b', '<x/>', 'h2', 3, 2, 1, 1500, 350, 0.06);";

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct engine {
  std::string name;
  std::function<void(int)> refill;  // empties the queue and queues this many bouts
  std::function<std::unique_ptr<sql::connection>()> connect;
  std::mutex* lock = nullptr;
};

void measure(const engine& e, int sessions, double seconds, int repetitions, int queue) {
  std::vector<double> rates;
  for (int r = 0; r < repetitions; ++r) {
    e.refill(queue);
    std::vector<std::unique_ptr<sql::connection>> conns;
    for (int i = 0; i < sessions; ++i) conns.push_back(e.connect());
    std::atomic<long> total{0};
    const auto start = std::chrono::steady_clock::now();
    const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(seconds));
    std::vector<std::thread> threads;
    for (int i = 0; i < sessions; ++i) {
      threads.emplace_back([&, i] {
        total += work(*conns[static_cast<std::size_t>(i)], "bench:" + std::to_string(getpid()) + ":" + std::to_string(i),
                      end, e.lock);
      });
    }
    for (auto& t : threads) t.join();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (total >= queue) std::fprintf(stderr, "claim_bench: the queue ran dry; raise its size\n");
    rates.push_back(static_cast<double>(total) / elapsed);
  }
  const double m = median(rates);
  std::printf("%-10s sessions=%d  claim+complete/s median %8.0f  (transactions/s %8.0f)  [min %.0f max %.0f, %d runs of %.1f s]\n",
              e.name.c_str(), sessions, m, 2 * m, *std::min_element(rates.begin(), rates.end()),
              *std::max_element(rates.begin(), rates.end()), repetitions, seconds);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const char* url = argc > 1 ? argv[1] : std::getenv("SODASUMO_TEST_POSTGRES");
  if (!url) {
    std::fprintf(stderr, "usage: claim_bench POSTGRES_URL [seconds] [repetitions] (scripts/postgres.sh url)\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 3.0;
  const int repetitions = argc > 3 ? std::atoi(argv[3]) : 5;
  const int queue = 50000;  // more than 8 sessions claim in a run here
  try {
    // PostgreSQL: a schema of its own, dropped at the end.
    const std::string schema = "claim_bench_" + std::to_string(getpid());
    sql::postgres_connection(url).run_script("CREATE SCHEMA " + schema);
    const std::string base(url);
    const std::string schema_url = base + (base.find('?') == std::string::npos ? "?" : "&") +
                                   "options=-c%20search_path%3D" + schema;
    auto admin = sql::open_postgres(schema_url);
    postgres::migrate(*admin);
    admin->run_script("INSERT INTO accounts(name, token_hash) VALUES ('bench', '\\x00')");
    admin->run_script(seed_models);
    engine pg{"postgresql",
              [&](int n) {
                admin->run_script("TRUNCATE bouts CASCADE; INSERT INTO bouts(kind, priority, left_id, "
                                  "right_id, ruleset, seconds, left_dir, right_dir) SELECT 'ladder', "
                                  "g % 3, 1, 2, 'classic', 10, 'as-saved', 'as-saved' FROM generate_series(1, " +
                                  std::to_string(n) + ") g");
                admin->run_script("VACUUM ANALYZE bouts");  // not in the implicit transaction above
              },
              [&] { return sql::open_postgres(schema_url); }};

    // SQLite: a file in a temporary folder, the server's own settings.
    char tmpl[] = "/tmp/claim-bench-XXXXXX";
    const fs::path dir = mkdtemp(tmpl);
    const auto lite_path = (dir / "bench.db").string();
    database::open(lite_path);  // migrated; the bench then drives the file itself
    SQLite::Database lite(lite_path, SQLite::OPEN_READWRITE, 5000);
    lite.exec("PRAGMA synchronous = NORMAL");
    lite.exec("PRAGMA foreign_keys = ON");
    lite.exec("INSERT INTO accounts(name, token_hash) VALUES ('bench', x'00')");
    lite.exec(seed_models);
    std::mutex lite_lock;
    engine sqlite{"sqlite",
                  [&](int n) {
                    lite.exec("DELETE FROM bouts; INSERT INTO bouts(kind, priority, left_id, right_id, "
                              "ruleset, seconds, left_dir, right_dir) WITH RECURSIVE g(i) AS (SELECT 1 "
                              "UNION ALL SELECT i + 1 FROM g WHERE i < " + std::to_string(n) +
                              ") SELECT 'ladder', i % 3, 1, 2, 'classic', 10, 'as-saved', 'as-saved' FROM g");
                  },
                  [&] { return std::make_unique<sqlite_bench_connection>(lite); }, &lite_lock};

    for (const int sessions : {1, 2, 4, 8}) {
      measure(pg, sessions, seconds, repetitions, queue);
      measure(sqlite, sessions, seconds, repetitions, queue);
    }
    admin.reset();
    sql::postgres_connection(url).run_script("DROP SCHEMA " + schema + " CASCADE");
    fs::remove_all(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "claim_bench: %s\n", e.what());
    return 1;
  }
}
