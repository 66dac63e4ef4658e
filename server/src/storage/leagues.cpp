#include "storage/leagues.hpp"

#include <chrono>

#include "storage/postgres/migrations.hpp"
#include "storage/values.hpp"
#include "utc_time.hpp"

namespace soda::server::storage::leagues {
namespace {

constexpr char league_select[] =
    "SELECT g.id, g.owner_id, a.name, g.name, g.ruleset, g.seconds, g.start_at, "
    "g.round_interval, g.recurrence, g.max_entries, g.series_id, g.previous_id, "
    "(SELECT n.id FROM leagues n WHERE n.previous_id = g.id), g.season, g.status, g.reason, "
    "g.rounds, g.current_round, "
    "(SELECT count(*) FROM league_entries e WHERE e.league_id = g.id), "
    "g.created, g.started, g.finished "
    "FROM leagues g JOIN accounts a ON a.id = g.owner_id ";

constexpr char entry_select[] =
    "SELECT e.model_id, m.name, m.owner_id, a.name, e.entered, "
    "CASE WHEN m.retired IS NULL THEN 0 ELSE 1 END "
    "FROM league_entries e JOIN models m ON m.id = e.model_id "
    "JOIN accounts a ON a.id = m.owner_id ";

league_record read_league(const sql::row& q) {
  league_record l;
  l.id = q.int64(0);
  l.owner_id = q.int64(1);
  l.owner_name = q.text(2);
  l.name = q.text(3);
  l.ruleset = stored(soda::parse_ruleset(q.text(4)), "rule set", q.text(4));
  l.seconds = q.int32(5);
  l.start_at = q.text(6);
  l.round_interval = q.int32(7);
  l.recurrence = stored(parse_recurrence(q.text(8)), "recurrence", q.text(8));
  l.max_entries = q.int32(9);
  l.series_id = q.int64(10);
  l.previous_id = q.opt_int64(11);
  l.next_id = q.opt_int64(12);
  l.season = q.int32(13);
  l.status = stored(parse_league_status(q.text(14)), "league status", q.text(14));
  l.reason = q.opt_text(15);
  l.rounds = q.int32(16);
  l.current_round = q.int32(17);
  l.entries = q.int32(18);
  l.created = q.text(19);
  l.started = q.opt_text(20);
  l.finished = q.opt_text(21);
  if (l.status == league_status::open) {
    l.next_round_due = l.start_at;
  } else if (l.status == league_status::running && l.current_round < l.rounds) {
    l.next_round_due = round_due(l.start_at, l.round_interval, l.current_round + 1);
  }
  return l;
}

std::vector<league_record> read_leagues(const sql::result& r) {
  std::vector<league_record> out;
  out.reserve(r.rows.size());
  for (const auto& row : r.rows) out.push_back(read_league(row));
  return out;
}

league_entry read_entry(const sql::row& q) {
  return {q.int64(0), q.text(1), q.int64(2), q.text(3), q.text(4), q.int64(5) != 0};
}

std::vector<row_id> ids(const sql::result& r) {
  std::vector<row_id> out;
  out.reserve(r.rows.size());
  for (const auto& row : r.rows) out.push_back(row.int64(0));
  return out;
}

}  // namespace

std::string round_due(const std::string& start_at, int round_interval, int round) {
  const auto start = parse_utc(start_at);
  if (!start) return start_at;  // stored by format_utc: does not happen
  return format_utc(*start + std::chrono::seconds(std::int64_t{round - 1} * round_interval));
}

void lock_seasons(sql::transaction& t) {
  if (t.dialect() == sql::dialect::postgresql)
    t.run("SELECT pg_advisory_xact_lock(?)", {postgres::season_lock_key});
}

void lock_seasons_for_bout(sql::transaction& t, row_id bout_id) {
  if (t.dialect() == sql::dialect::postgresql) {
    t.run("SELECT pg_advisory_xact_lock(?) FROM bouts WHERE id = ? AND kind = 'league'",
          {postgres::season_lock_key, bout_id});
  }
}

std::optional<league_record> create(sql::transaction& t, const new_league& l, int max_active) {
  if (t.run("SELECT count(*) FROM leagues WHERE owner_id = ? AND status IN ('open', 'running')", {l.owner_id})
          .front()
          .int32(0) >= max_active) {
    return std::nullopt;
  }
  const auto id = t.run("INSERT INTO leagues(owner_id, name, ruleset, seconds, start_at, round_interval, "
                        "recurrence, max_entries, series_id) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 0) RETURNING id",
                        {l.owner_id, l.name, name(l.ruleset), std::int64_t{l.seconds}, l.start_at,
                         std::int64_t{l.round_interval}, name(l.recurrence), std::int64_t{l.max_entries}})
                      .front()
                      .int64(0);
  // A first season heads its own series.
  t.run("UPDATE leagues SET series_id = id WHERE id = ?", {id});
  return find(t, id);
}

std::optional<league_record> find(sql::transaction& t, row_id id) {
  const auto r = t.run(join(league_select, "WHERE g.id = ?"), {id});
  if (r.empty()) return std::nullopt;
  return read_league(r.front());
}

std::vector<league_record> list(sql::transaction& t, int offset, int limit,
                                std::optional<league_status> status) {
  if (status) {
    return read_leagues(t.run(join(league_select, "WHERE g.status = ? ORDER BY g.id DESC LIMIT ? OFFSET ?"),
                              {name(*status), std::int64_t{limit}, std::int64_t{offset}}));
  }
  return read_leagues(t.run(join(league_select, "ORDER BY g.id DESC LIMIT ? OFFSET ?"),
                            {std::int64_t{limit}, std::int64_t{offset}}));
}

int count(sql::transaction& t, std::optional<league_status> status) {
  const auto r = status ? t.run("SELECT count(*) FROM leagues WHERE status = ?", {name(*status)})
                        : t.run("SELECT count(*) FROM leagues");
  return r.front().int32(0);
}

std::optional<league_detail> detail(sql::transaction& t, row_id id) {
  auto league = find(t, id);
  if (!league) return std::nullopt;
  league_detail out;
  out.league = std::move(*league);
  for (const auto& q : t.run(join(entry_select, "WHERE e.league_id = ? ORDER BY e.model_id"), {id}).rows) {
    out.entries.push_back(read_entry(q));
  }
  for (int r = 1; r <= out.league.rounds; ++r) {
    out.rounds.push_back({r, round_due(out.league.start_at, out.league.round_interval, r)});
  }
  for (const auto& q : t.run("SELECT f.id, f.round, f.left_id, f.right_id, l.name, r.name, f.bout_id, b.status, "
                             "b.score, b.winner FROM league_fixtures f JOIN models l ON l.id = f.left_id "
                             "JOIN models r ON r.id = f.right_id LEFT JOIN bouts b ON b.id = f.bout_id "
                             "WHERE f.league_id = ? ORDER BY f.round, f.id",
                             {id})
                           .rows) {
    league_fixture f;
    f.id = q.int64(0);
    f.round = q.int32(1);
    f.left_id = q.int64(2);
    f.right_id = q.int64(3);
    f.left_name = q.text(4);
    f.right_name = q.text(5);
    f.bout_id = q.opt_int64(6);
    if (const auto status = q.opt_text(7)) f.bout_status = stored(parse_bout_status(*status), "bout status", *status);
    if (f.bout_status == bout_status::done) {
      f.score = q.int32(8);
      f.winner = stored(parse_winner(q.text(9)), "winner", q.text(9));
    }
    out.fixtures.push_back(std::move(f));
  }
  return out;
}

std::variant<league_entry, league_entry_refusal> enter(sql::transaction& t, row_id league_id,
                                                       row_id model_id, const std::string& now) {
  const auto r = t.run("SELECT CASE WHEN status = 'open' AND start_at > ? THEN 1 ELSE 0 END, max_entries, "
                       "(SELECT count(*) FROM league_entries WHERE league_id = ?), "
                       "(SELECT count(*) FROM league_entries WHERE league_id = ? AND model_id = ?) "
                       "FROM leagues WHERE id = ?",
                       {now, league_id, league_id, model_id, league_id});
  if (r.empty()) return league_entry_refusal::no_league;
  const auto& q = r.front();
  if (q.int64(0) == 0) return league_entry_refusal::started;
  if (q.int64(3) != 0) return league_entry_refusal::already_entered;
  if (q.int64(2) >= q.int64(1)) return league_entry_refusal::full;
  t.run("INSERT INTO league_entries(league_id, model_id, entered) VALUES (?, ?, ?)", {league_id, model_id, now});
  return read_entry(
      t.run(join(entry_select, "WHERE e.league_id = ? AND e.model_id = ?"), {league_id, model_id}).front());
}

std::vector<row_id> open_due(sql::transaction& t, const std::string& now) {
  return ids(t.run("SELECT id FROM leagues WHERE status = 'open' AND start_at <= ? ORDER BY id", {now}));
}

std::vector<row_id> running(sql::transaction& t) {
  return ids(t.run("SELECT id FROM leagues WHERE status = 'running' ORDER BY id"));
}

std::vector<league_record> active(sql::transaction& t) {
  return read_leagues(
      t.run(join(league_select, "WHERE g.status IN ('open', 'running') ORDER BY g.id")));
}

std::vector<row_id> active_entrants(sql::transaction& t, row_id league_id) {
  return ids(t.run("SELECT e.model_id FROM league_entries e JOIN models m ON m.id = e.model_id "
                   "WHERE e.league_id = ? AND m.retired IS NULL ORDER BY e.model_id",
                   {league_id}));
}

void insert_fixture(sql::transaction& t, row_id league_id, int round, row_id left_id, row_id right_id) {
  t.run("INSERT INTO league_fixtures(league_id, round, left_id, right_id) VALUES (?, ?, ?, ?)",
        {league_id, std::int64_t{round}, left_id, right_id});
}

void set_running(sql::transaction& t, row_id league_id, int rounds, const std::string& now) {
  t.run("UPDATE leagues SET status = 'running', started = ?, rounds = ?, current_round = 0 WHERE id = ?",
        {now, std::int64_t{rounds}, league_id});
}

void set_cancelled(sql::transaction& t, row_id league_id, const std::string& reason, const std::string& now) {
  t.run("UPDATE leagues SET status = 'cancelled', finished = ?, reason = ? WHERE id = ?", {now, reason, league_id});
}

void set_done(sql::transaction& t, row_id league_id, const std::string& now) {
  t.run("UPDATE leagues SET status = 'done', finished = ? WHERE id = ?", {now, league_id});
}

void set_current_round(sql::transaction& t, row_id league_id, int round) {
  t.run("UPDATE leagues SET current_round = ? WHERE id = ?", {std::int64_t{round}, league_id});
}

int unfinished_bouts(sql::transaction& t, row_id league_id) {
  return t.run("SELECT count(*) FROM league_fixtures f JOIN bouts b ON b.id = f.bout_id "
               "WHERE f.league_id = ? AND b.status IN ('queued', 'running')",
               {league_id})
      .front()
      .int32(0);
}

std::vector<unbooked_fixture> unbooked_fixtures(sql::transaction& t, row_id league_id, int round) {
  std::vector<unbooked_fixture> out;
  for (const auto& q : t.run("SELECT id, left_id, right_id FROM league_fixtures WHERE league_id = ? AND "
                             "round = ? AND bout_id IS NULL ORDER BY id",
                             {league_id, std::int64_t{round}})
                           .rows) {
    out.push_back({q.int64(0), q.int64(1), q.int64(2)});
  }
  return out;
}

bool link_fixture(sql::transaction& t, row_id fixture_id, row_id bout_id) {
  return t.run("UPDATE league_fixtures SET bout_id = ? WHERE id = ? AND bout_id IS NULL", {bout_id, fixture_id})
             .changes > 0;
}

std::optional<row_id> insert_next_season(sql::transaction& t, row_id previous, const std::string& start_at) {
  const auto r = t.run("INSERT INTO leagues(owner_id, name, ruleset, seconds, start_at, round_interval, "
                       "recurrence, max_entries, series_id, previous_id, season) "
                       "SELECT owner_id, name, ruleset, seconds, ?, round_interval, recurrence, max_entries, "
                       "series_id, id, season + 1 FROM leagues WHERE id = ? "
                       "ON CONFLICT(previous_id) DO NOTHING RETURNING id",
                       {start_at, previous});
  if (r.empty()) return std::nullopt;
  return r.front().int64(0);
}

void copy_active_entries(sql::transaction& t, row_id from, row_id to) {
  t.run("INSERT INTO league_entries(league_id, model_id) SELECT ?, e.model_id "
        "FROM league_entries e JOIN models m ON m.id = e.model_id "
        "WHERE e.league_id = ? AND m.retired IS NULL",
        {to, from});
}

}  // namespace soda::server::storage::leagues
