// The league half of the store (docs/leagues.md). Same rules as store.cpp:
// every public method takes the mutex and is one transaction. Times are
// SQLite's 'now' in the stored ISO 8601 form, read once per transaction so
// every decision in it sees the same instant. A fixture's bout is inserted
// and linked in the same transaction, and only while the link is still empty,
// so a round started twice (a retry, a restart) creates nothing the second time.
#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include "leagues/round_robin.hpp"
#include "storage/store.hpp"

namespace soda::server::storage {
namespace {

using SQLite::Statement;
using SQLite::Transaction;
using SQLite::TransactionBehavior;

constexpr const char* now_sql = "SELECT strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

// The due time of round current_round + 1 of the league aliased g.
constexpr const char* next_due_sql =
    "strftime('%Y-%m-%dT%H:%M:%fZ', g.start_at, '+' || (g.current_round * g.round_interval) || "
    "' seconds')";

std::optional<std::string> opt_text(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getString();
}

std::string league_select() {
  // fmt rather than std::string's operator+: GCC 12 at -O2 warns falsely
  // (-Warray-bounds) on concatenations like these.
  return fmt::format(
      "SELECT g.id, g.owner_id, a.name, g.name, g.ruleset, g.seconds, g.start_at, "
      "g.round_interval, g.recurrence, g.max_entries, g.series_id, g.previous_id, "
      "(SELECT n.id FROM leagues n WHERE n.previous_id = g.id), g.season, g.status, g.reason, "
      "g.rounds, g.current_round, "
      "(SELECT count(*) FROM league_entries e WHERE e.league_id = g.id), "
      "CASE WHEN g.status = 'open' THEN g.start_at "
      "WHEN g.status = 'running' AND g.current_round < g.rounds THEN {} "
      "END, g.created, g.started, g.finished "
      "FROM leagues g JOIN accounts a ON a.id = g.owner_id",
      next_due_sql);
}

league_record read_league(Statement& q) {
  league_record l;
  l.id = q.getColumn(0).getInt64();
  l.owner_id = q.getColumn(1).getInt64();
  l.owner_name = q.getColumn(2).getString();
  l.name = q.getColumn(3).getString();
  l.ruleset = q.getColumn(4).getString();
  l.seconds = q.getColumn(5).getInt();
  l.start_at = q.getColumn(6).getString();
  l.round_interval = q.getColumn(7).getInt();
  l.recurrence = q.getColumn(8).getString();
  l.max_entries = q.getColumn(9).getInt();
  l.series_id = q.getColumn(10).getInt64();
  if (!q.getColumn(11).isNull()) l.previous_id = q.getColumn(11).getInt64();
  if (!q.getColumn(12).isNull()) l.next_id = q.getColumn(12).getInt64();
  l.season = q.getColumn(13).getInt();
  l.status = q.getColumn(14).getString();
  l.reason = opt_text(q.getColumn(15));
  l.rounds = q.getColumn(16).getInt();
  l.current_round = q.getColumn(17).getInt();
  l.entries = q.getColumn(18).getInt();
  l.next_round_due = opt_text(q.getColumn(19));
  l.created = q.getColumn(20).getString();
  l.started = opt_text(q.getColumn(21));
  l.finished = opt_text(q.getColumn(22));
  return l;
}

std::optional<league_record> select_league(SQLite::Database& db, row_id id) {
  Statement q(db, league_select() + " WHERE g.id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  return read_league(q);
}

void bind_status(Statement& q, int index, const std::optional<std::string>& status) {
  if (status) {
    q.bind(index, *status);
  } else {
    q.bind(index);
  }
}

// A recurring season that ended (or was cancelled) is followed by the next,
// whose start is the previous start plus whole periods, the first such time
// after now. Its entries are the previous season's that are still active.
void open_next_season(SQLite::Database& db, row_id id, const std::string& now, league_progress& p) {
  Statement q(db,
              "SELECT recurrence, (julianday(?2) - julianday(start_at)) * 86400.0 FROM leagues "
              "WHERE id = ?1");
  q.bind(1, id);
  q.bind(2, now);
  if (!q.executeStep()) return;
  const std::string recurrence = q.getColumn(0).getString();
  if (recurrence == "none") return;
  const double elapsed = q.getColumn(1).getDouble();
  const std::int64_t period = recurrence == "daily" ? 86400 : 7 * 86400;
  const std::int64_t periods =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(elapsed / static_cast<double>(period))) + 1);
  q.reset();
  // ON CONFLICT: previous_id is unique, so a season is followed only once.
  Statement ins(db,
                "INSERT INTO leagues(owner_id, name, ruleset, seconds, start_at, round_interval, "
                "recurrence, max_entries, series_id, previous_id, season) "
                "SELECT owner_id, name, ruleset, seconds, "
                "strftime('%Y-%m-%dT%H:%M:%fZ', start_at, '+' || ?2 || ' seconds'), round_interval, "
                "recurrence, max_entries, series_id, id, season + 1 FROM leagues WHERE id = ?1 "
                "ON CONFLICT(previous_id) DO NOTHING RETURNING id");
  ins.bind(1, id);
  ins.bind(2, periods * period);
  if (!ins.executeStep()) return;
  const row_id next = ins.getColumn(0).getInt64();
  ins.reset();
  Statement entries(db,
                    "INSERT INTO league_entries(league_id, model_id) SELECT ?1, e.model_id "
                    "FROM league_entries e JOIN models m ON m.id = e.model_id "
                    "WHERE e.league_id = ?2 AND m.retired IS NULL");
  entries.bind(1, next);
  entries.bind(2, id);
  entries.exec();
  ++p.seasons_changed;
}

void start_season(SQLite::Database& db, row_id id, const std::string& now, league_progress& p) {
  std::vector<row_id> entrants;
  {
    Statement q(db,
                "SELECT e.model_id FROM league_entries e JOIN models m ON m.id = e.model_id "
                "WHERE e.league_id = ? AND m.retired IS NULL ORDER BY e.model_id");
    q.bind(1, id);
    while (q.executeStep()) entrants.push_back(q.getColumn(0).getInt64());
  }
  ++p.seasons_changed;
  if (entrants.size() < 2) {
    Statement q(db,
                "UPDATE leagues SET status = 'cancelled', finished = ?2, reason = ?3 WHERE id = ?1");
    q.bind(1, id);
    q.bind(2, now);
    q.bind(3, "fewer than 2 active entries at the start time (" + std::to_string(entrants.size()) +
                  ")");
    q.exec();
    open_next_season(db, id, now, p);
    return;
  }
  const auto rounds = leagues::double_round_robin(static_cast<int>(entrants.size()));
  Statement ins(db, "INSERT INTO league_fixtures(league_id, round, left_id, right_id) VALUES (?, ?, ?, ?)");
  for (std::size_t r = 0; r < rounds.size(); ++r) {
    for (const auto& pair : rounds[r]) {
      ins.reset();
      ins.bind(1, id);
      ins.bind(2, static_cast<int>(r + 1));
      ins.bind(3, entrants[static_cast<std::size_t>(pair.left)]);
      ins.bind(4, entrants[static_cast<std::size_t>(pair.right)]);
      ins.exec();
    }
  }
  Statement q(db,
              "UPDATE leagues SET status = 'running', started = ?2, rounds = ?3, current_round = 0 "
              "WHERE id = ?1");
  q.bind(1, id);
  q.bind(2, now);
  q.bind(3, static_cast<int>(rounds.size()));
  q.exec();
}

// Starts every round that is due and whose previous round is over; ends the
// season when its last round is over.
void advance_season(SQLite::Database& db, row_id id, const std::string& now, league_progress& p) {
  for (;;) {
    Statement q(db, fmt::format("SELECT g.rounds, g.current_round, {} <= ?2, (SELECT count(*) "
                                "FROM league_fixtures f JOIN bouts b ON b.id = f.bout_id WHERE "
                                "f.league_id = g.id AND b.status IN ('queued', 'running')), "
                                "g.ruleset, g.seconds FROM leagues g WHERE g.id = ?1",
                                next_due_sql));
    q.bind(1, id);
    q.bind(2, now);
    if (!q.executeStep()) return;
    const int rounds = q.getColumn(0).getInt();
    const int current = q.getColumn(1).getInt();
    const bool due = q.getColumn(2).getInt() != 0;
    const int unfinished = q.getColumn(3).getInt();
    const std::string ruleset = q.getColumn(4).getString();
    const int seconds = q.getColumn(5).getInt();
    q.reset();
    if (unfinished > 0) return;
    if (current >= rounds) {
      Statement fin(db, "UPDATE leagues SET status = 'done', finished = ?2 WHERE id = ?1");
      fin.bind(1, id);
      fin.bind(2, now);
      fin.exec();
      ++p.seasons_changed;
      open_next_season(db, id, now, p);
      return;
    }
    if (!due) return;
    const int round = current + 1;
    std::vector<std::tuple<row_id, row_id, row_id>> fixtures;
    {
      Statement f(db,
                  "SELECT id, left_id, right_id FROM league_fixtures WHERE league_id = ? AND "
                  "round = ? AND bout_id IS NULL ORDER BY id");
      f.bind(1, id);
      f.bind(2, round);
      while (f.executeStep()) {
        fixtures.emplace_back(f.getColumn(0).getInt64(), f.getColumn(1).getInt64(),
                              f.getColumn(2).getInt64());
      }
    }
    Statement bout(db,
                   "INSERT INTO bouts(kind, priority, left_id, right_id, ruleset, seconds, left_dir, "
                   "right_dir, live) VALUES ('league', ?, ?, ?, ?, ?, 'auto', 'auto', 1)");
    Statement link(db, "UPDATE league_fixtures SET bout_id = ? WHERE id = ? AND bout_id IS NULL");
    for (const auto& [fixture, left, right] : fixtures) {
      bout.reset();
      bout.bind(1, priority_league);
      bout.bind(2, left);
      bout.bind(3, right);
      bout.bind(4, ruleset);
      bout.bind(5, seconds);
      bout.exec();
      link.reset();
      link.bind(1, db.getLastInsertRowid());
      link.bind(2, fixture);
      link.exec();
      ++p.bouts_created;
    }
    Statement upd(db, "UPDATE leagues SET current_round = ?2 WHERE id = ?1");
    upd.bind(1, id);
    upd.bind(2, round);
    upd.exec();
  }
}

}  // namespace

std::optional<league_record> store::create_league(const new_league& l, int max_active) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  {
    Statement q(db_,
                "SELECT count(*) FROM leagues WHERE owner_id = ? AND status IN ('open', 'running')");
    q.bind(1, l.owner_id);
    q.executeStep();
    if (q.getColumn(0).getInt() >= max_active) return std::nullopt;
  }
  Statement ins(db_,
                "INSERT INTO leagues(owner_id, name, ruleset, seconds, start_at, round_interval, "
                "recurrence, max_entries, series_id) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 0)");
  ins.bind(1, l.owner_id);
  ins.bind(2, l.name);
  ins.bind(3, l.ruleset);
  ins.bind(4, l.seconds);
  ins.bind(5, l.start_at);
  ins.bind(6, l.round_interval);
  ins.bind(7, l.recurrence);
  ins.bind(8, l.max_entries);
  ins.exec();
  const row_id id = db_.getLastInsertRowid();
  // A first season heads its own series.
  Statement series(db_, "UPDATE leagues SET series_id = id WHERE id = ?");
  series.bind(1, id);
  series.exec();
  auto out = select_league(db_, id);
  txn.commit();
  return out;
}

std::optional<league_record> store::league(row_id id) {
  std::scoped_lock lock(mutex_);
  return select_league(db_, id);
}

std::vector<league_record> store::leagues(int offset, int limit, std::optional<std::string> status) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, league_select() +
                       " WHERE (?1 IS NULL OR g.status = ?1) ORDER BY g.id DESC LIMIT ?2 OFFSET ?3");
  bind_status(q, 1, status);
  q.bind(2, limit);
  q.bind(3, offset);
  std::vector<league_record> out;
  while (q.executeStep()) out.push_back(read_league(q));
  return out;
}

int store::count_leagues(std::optional<std::string> status) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT count(*) FROM leagues WHERE (?1 IS NULL OR status = ?1)");
  bind_status(q, 1, status);
  q.executeStep();
  return q.getColumn(0).getInt();
}

std::optional<league_detail> store::league_with_schedule(row_id id) {
  std::scoped_lock lock(mutex_);
  // Several reads that must agree with each other.
  Transaction txn(db_, TransactionBehavior::DEFERRED);
  auto league = select_league(db_, id);
  if (!league) return std::nullopt;
  league_detail out;
  out.league = std::move(*league);
  {
    Statement q(db_,
                "SELECT e.model_id, m.name, m.owner_id, a.name, e.entered, m.retired IS NOT NULL "
                "FROM league_entries e JOIN models m ON m.id = e.model_id "
                "JOIN accounts a ON a.id = m.owner_id WHERE e.league_id = ? ORDER BY e.model_id");
    q.bind(1, id);
    while (q.executeStep()) {
      out.entries.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                             q.getColumn(2).getInt64(), q.getColumn(3).getString(),
                             q.getColumn(4).getString(), q.getColumn(5).getInt() != 0});
    }
  }
  {
    Statement q(db_, "SELECT strftime('%Y-%m-%dT%H:%M:%fZ', ?1, '+' || ?2 || ' seconds')");
    for (int r = 1; r <= out.league.rounds; ++r) {
      q.reset();
      q.bind(1, out.league.start_at);
      q.bind(2, static_cast<std::int64_t>(r - 1) * out.league.round_interval);
      q.executeStep();
      out.rounds.push_back({r, q.getColumn(0).getString()});
    }
  }
  {
    Statement q(db_,
                "SELECT f.id, f.round, f.left_id, f.right_id, l.name, r.name, f.bout_id, b.status, "
                "b.score, b.winner FROM league_fixtures f JOIN models l ON l.id = f.left_id "
                "JOIN models r ON r.id = f.right_id LEFT JOIN bouts b ON b.id = f.bout_id "
                "WHERE f.league_id = ? ORDER BY f.round, f.id");
    q.bind(1, id);
    while (q.executeStep()) {
      league_fixture f;
      f.id = q.getColumn(0).getInt64();
      f.round = q.getColumn(1).getInt();
      f.left_id = q.getColumn(2).getInt64();
      f.right_id = q.getColumn(3).getInt64();
      f.left_name = q.getColumn(4).getString();
      f.right_name = q.getColumn(5).getString();
      if (!q.getColumn(6).isNull()) f.bout_id = q.getColumn(6).getInt64();
      f.bout_status = opt_text(q.getColumn(7));
      if (f.bout_status == "done") {
        f.score = q.getColumn(8).getInt();
        f.winner = q.getColumn(9).getString();
      }
      out.fixtures.push_back(std::move(f));
    }
  }
  txn.commit();
  return out;
}

std::variant<league_entry, league_entry_refusal> store::enter_league(row_id league_id,
                                                                     row_id model_id) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  {
    Statement q(db_,
                "SELECT status = 'open' AND start_at > strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), "
                "max_entries, (SELECT count(*) FROM league_entries WHERE league_id = ?1), "
                "EXISTS (SELECT 1 FROM league_entries WHERE league_id = ?1 AND model_id = ?2) "
                "FROM leagues WHERE id = ?1");
    q.bind(1, league_id);
    q.bind(2, model_id);
    if (!q.executeStep()) return league_entry_refusal::no_league;
    if (q.getColumn(0).getInt() == 0) return league_entry_refusal::started;
    if (q.getColumn(3).getInt() != 0) return league_entry_refusal::already_entered;
    if (q.getColumn(2).getInt() >= q.getColumn(1).getInt()) return league_entry_refusal::full;
  }
  Statement ins(db_, "INSERT INTO league_entries(league_id, model_id) VALUES (?, ?)");
  ins.bind(1, league_id);
  ins.bind(2, model_id);
  ins.exec();
  Statement q(db_,
              "SELECT e.model_id, m.name, m.owner_id, a.name, e.entered, m.retired IS NOT NULL "
              "FROM league_entries e JOIN models m ON m.id = e.model_id "
              "JOIN accounts a ON a.id = m.owner_id WHERE e.league_id = ? AND e.model_id = ?");
  q.bind(1, league_id);
  q.bind(2, model_id);
  q.executeStep();
  league_entry out{q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                   q.getColumn(2).getInt64(), q.getColumn(3).getString(),
                   q.getColumn(4).getString(), q.getColumn(5).getInt() != 0};
  q.reset();
  txn.commit();
  return out;
}

league_progress store::advance_leagues() {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  league_progress p;
  const std::string now = db_.execAndGet(now_sql).getString();
  std::vector<row_id> ids;
  {
    Statement q(db_, "SELECT id FROM leagues WHERE status = 'open' AND start_at <= ? ORDER BY id");
    q.bind(1, now);
    while (q.executeStep()) ids.push_back(q.getColumn(0).getInt64());
  }
  for (row_id id : ids) start_season(db_, id, now, p);
  ids.clear();
  {
    Statement q(db_, "SELECT id FROM leagues WHERE status = 'running' ORDER BY id");
    while (q.executeStep()) ids.push_back(q.getColumn(0).getInt64());
  }
  for (row_id id : ids) advance_season(db_, id, now, p);
  {
    // A round already due but waiting for the round before it is not a time
    // to wake at: that round's last result will say so.
    Statement q(db_, fmt::format("SELECT (julianday(min(due)) - julianday(?1)) * 86400.0 FROM ("
                                 "SELECT start_at AS due FROM leagues WHERE status = 'open' "
                                 "UNION ALL SELECT {} FROM leagues g WHERE g.status = 'running' "
                                 "AND g.current_round < g.rounds) WHERE due > ?1",
                                 next_due_sql));
    q.bind(1, now);
    if (q.executeStep() && !q.getColumn(0).isNull()) p.next_due_seconds = q.getColumn(0).getDouble();
  }
  txn.commit();
  return p;
}

}  // namespace soda::server::storage
