#include "storage/pairings.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "storage/values.hpp"

namespace soda::server::storage::pairings {
namespace {

// A done pairing with its match and both legs; its first two parameters are
// the rule set and seconds.
constexpr char fact_select[] =
    "SELECT p.id, m.id, p.lo_id, p.hi_id, p.lo_points, p.outcome, p.engine_version, "
    "p.finished, m.a_id, b1.id, b1.score, b2.id, b2.score, "
    "EXISTS (SELECT 1 FROM rating_history h WHERE h.match_id = m.id) "
    "FROM pairings p JOIN matches m ON m.id = p.match_id "
    "JOIN bouts b1 ON b1.match_id = m.id AND b1.leg = 1 "
    "JOIN bouts b2 ON b2.match_id = m.id AND b2.leg = 2 "
    "WHERE p.status = 'done' AND p.ruleset = ? AND p.seconds = ? ";

constexpr char both_active[] =
    "AND p.lo_id IN (SELECT id FROM models WHERE retired IS NULL) "
    "AND p.hi_id IN (SELECT id FROM models WHERE retired IS NULL) ";

ladder_fact read_fact(const sql::row& q) {
  ladder_fact f;
  f.pairing_id = q.int64(0);
  f.match_id = q.int64(1);
  f.lo_id = q.int64(2);
  f.hi_id = q.int64(3);
  f.lo_points = q.int32(4);
  f.lo_score = q.real(5);
  f.engine_version = q.text(6);
  f.finished = q.opt_text(7).value_or("");
  f.a_id = q.int64(8);
  f.leg1_bout = q.int64(9);
  f.leg1_score = q.int32(10);
  f.leg2_bout = q.int64(11);
  f.leg2_score = q.int32(12);
  f.has_history = q.int64(13) != 0;
  return f;
}

std::vector<ladder_fact> read_facts(const sql::result& r) {
  std::vector<ladder_fact> out;
  out.reserve(r.rows.size());
  for (const auto& row : r.rows) out.push_back(read_fact(row));
  return out;
}

match_record read_match(const sql::row& q) {
  match_record m;
  m.id = q.int64(0);
  m.kind = stored(parse_bout_kind(q.text(1)), "match kind", q.text(1));
  m.a_id = q.int64(2);
  m.b_id = q.int64(3);
  m.status = stored(parse_match_status(q.text(4)), "match status", q.text(4));
  m.a_points = q.opt_int32(5);
  m.outcome = q.opt_real(6);
  m.a_rating_before = q.opt_real(7);
  m.a_rating_after = q.opt_real(8);
  m.b_rating_before = q.opt_real(9);
  m.b_rating_after = q.opt_real(10);
  m.a_deviation_after = q.opt_real(11);
  m.b_deviation_after = q.opt_real(12);
  m.created = q.text(13);
  m.finished = q.opt_text(14);
  return m;
}

}  // namespace

std::vector<ladder_fact> active_facts(sql::transaction& t, soda::ruleset ruleset, int seconds) {
  return read_facts(t.run(join(fact_select, both_active, "ORDER BY p.finished, m.id"),
                          {name(ruleset), std::int64_t{seconds}}));
}

std::vector<ladder_pairing> active_pairings(sql::transaction& t, soda::ruleset ruleset, int seconds) {
  std::vector<ladder_pairing> out;
  for (const auto& q : t.run(join("SELECT p.id, p.lo_id, p.hi_id, p.engine_version, p.status, "
                                  "p.attempts FROM pairings p WHERE p.status <> 'done' AND "
                                  "p.ruleset = ? AND p.seconds = ? ",
                                  both_active, "ORDER BY p.id"),
                             {name(ruleset), std::int64_t{seconds}})
                           .rows) {
    out.push_back({q.int64(0), q.int64(1), q.int64(2), q.text(3),
                   stored(parse_pairing_status(q.text(4)), "pairing status", q.text(4)), q.int32(5)});
  }
  return out;
}

std::vector<ladder_fact> facts_of(sql::transaction& t, soda::ruleset ruleset, int seconds, row_id model_id) {
  return read_facts(t.run(join(fact_select, "AND (p.lo_id = ? OR p.hi_id = ?) ORDER BY p.finished DESC, m.id DESC"),
                          {name(ruleset), std::int64_t{seconds}, model_id, model_id}));
}

std::vector<rating_point> rating_history(sql::transaction& t, row_id model_id) {
  std::vector<rating_point> out;
  for (const auto& q : t.run("SELECT h.model_id, h.match_id, h.rating, h.uncertainty, m.finished "
                             "FROM rating_history h JOIN matches m ON m.id = h.match_id "
                             "WHERE h.model_id = ? ORDER BY m.finished, h.match_id",
                             {model_id})
                           .rows) {
    out.push_back({q.int64(0), q.int64(1), q.real(2), q.real(3), q.opt_text(4).value_or("")});
  }
  return out;
}

std::vector<repeat_disagreement> repeat_disagreements(sql::transaction& t) {
  std::vector<repeat_disagreement> out;
  for (const auto& q :
       t.run("SELECT p.id, p.lo_id, p.hi_id, p.lo_points, m.id, "
             "CASE WHEN m.a_id = p.lo_id THEN m.a_points ELSE -m.a_points END "
             "FROM matches m JOIN bouts b ON b.match_id = m.id AND b.leg = 1 "
             "JOIN pairings p ON p.lo_id = CASE WHEN m.a_id < m.b_id THEN m.a_id ELSE m.b_id END "
             "AND p.hi_id = CASE WHEN m.a_id < m.b_id THEN m.b_id ELSE m.a_id END "
             "AND p.ruleset = b.ruleset AND p.seconds = b.seconds "
             "AND p.engine_version = b.engine_version AND p.status = 'done' "
             "WHERE m.status = 'done' AND m.pairing_id IS NULL "
             "AND CASE WHEN m.a_id = p.lo_id THEN m.a_points ELSE -m.a_points END <> p.lo_points "
             "ORDER BY p.id, m.id")
           .rows) {
    out.push_back({q.int64(0), q.int64(1), q.int64(2), q.int32(3), q.int64(4), q.int32(5)});
  }
  return out;
}

int unlinked_matches(sql::transaction& t) {
  return t.run("SELECT count(*) FROM matches WHERE status = 'done' AND pairing_id IS NULL").front().int32(0);
}

std::vector<match_record> matches_of(sql::transaction& t, row_id model_id, int limit) {
  std::vector<match_record> out;
  for (const auto& q :
       t.run("SELECT id, kind, a_id, b_id, status, a_points, outcome, a_rating_before, a_rating_after, "
             "b_rating_before, b_rating_after, a_deviation_after, b_deviation_after, created, finished "
             "FROM matches WHERE (a_id = ? OR b_id = ?) AND status = 'done' ORDER BY id DESC LIMIT ?",
             {model_id, model_id, std::int64_t{limit}})
           .rows) {
    out.push_back(read_match(q));
  }
  return out;
}

std::optional<row_id> book(sql::transaction& t, soda::ruleset ruleset, int seconds,
                           const std::string& engine_version, row_id lo, row_id hi) {
  // A new pairing, or one reopened after a failed attempt; anything else is
  // refused by the key (no row comes back).
  const auto r = t.run(
      "INSERT INTO pairings(ruleset, seconds, engine_version, lo_id, hi_id, status, attempts) "
      "VALUES (?, ?, ?, ?, ?, 'booked', 1) "
      "ON CONFLICT(ruleset, seconds, engine_version, lo_id, hi_id) DO UPDATE "
      "SET status = 'booked', attempts = pairings.attempts + 1 WHERE pairings.status = 'open' RETURNING id",
      {name(ruleset), std::int64_t{seconds}, engine_version, lo, hi});
  if (r.empty()) return std::nullopt;
  return r.front().int64(0);
}

void link_match(sql::transaction& t, row_id pairing_id, row_id match_id) {
  t.run("UPDATE pairings SET match_id = ? WHERE id = ?", {match_id, pairing_id});
}

void record_fact(sql::transaction& t, row_id pairing_id, row_id match_id, int lo_points,
                 double lo_outcome, const std::string& now) {
  t.run("UPDATE pairings SET status = 'done', match_id = ?, lo_points = ?, outcome = ?, finished = ? "
        "WHERE id = ? AND status = 'booked'",
        {match_id, std::int64_t{lo_points}, lo_outcome, now, pairing_id});
}

void release_after_failure(sql::transaction& t, row_id match_id, int max_attempts) {
  t.run("UPDATE pairings SET status = CASE WHEN attempts >= ? THEN 'failed' ELSE 'open' END "
        "WHERE status = 'booked' AND id = (SELECT pairing_id FROM matches WHERE id = ?)",
        {std::int64_t{max_attempts}, match_id});
}

void reopen_booked_of(sql::transaction& t, row_id model_id) {
  t.run("UPDATE pairings SET status = 'open', match_id = NULL "
        "WHERE status = 'booked' AND (lo_id = ? OR hi_id = ?)",
        {model_id, model_id});
}

int reopen_stale_bookings(sql::transaction& t, const std::string& engine_version) {
  return static_cast<int>(t.run("UPDATE pairings SET status = 'open', match_id = NULL, attempts = attempts - 1 "
                                "WHERE status = 'booked' AND engine_version <> ?",
                                {engine_version})
                              .changes);
}

void lock_match(sql::transaction& t, row_id match_id) {
  if (t.dialect() == sql::dialect::postgresql) t.run("SELECT id FROM matches WHERE id = ? FOR UPDATE", {match_id});
}

row_id insert_match(sql::transaction& t, bout_kind kind, row_id a_id, row_id b_id, row_id pairing_id) {
  return t.run("INSERT INTO matches(kind, a_id, b_id, pairing_id) VALUES (?, ?, ?, ?) RETURNING id",
               {name(kind), a_id, b_id, pairing_id})
      .front()
      .int64(0);
}

std::optional<pending_match> pending(sql::transaction& t, row_id match_id) {
  const auto r = t.run("SELECT a_id, b_id, pairing_id FROM matches WHERE id = ? AND status = 'pending'",
                       {match_id});
  if (r.empty()) return std::nullopt;
  return pending_match{r.front().int64(0), r.front().int64(1), r.front().opt_int64(2)};
}

void finish_match(sql::transaction& t, row_id match_id, int a_points, double outcome, const std::string& now) {
  t.run("UPDATE matches SET status = 'done', a_points = ?, outcome = ?, finished = ? WHERE id = ?",
        {std::int64_t{a_points}, outcome, now, match_id});
}

bool void_match(sql::transaction& t, row_id match_id, const std::string& now) {
  return t.run("UPDATE matches SET status = 'void', finished = ? WHERE id = ? AND status = 'pending'",
               {now, match_id})
             .changes > 0;
}

int void_matches_of(sql::transaction& t, row_id model_id, const std::string& now) {
  return static_cast<int>(t.run("UPDATE matches SET status = 'void', finished = ? "
                                "WHERE status = 'pending' AND (a_id = ? OR b_id = ?)",
                                {now, model_id, model_id})
                              .changes);
}

int void_matches_of_stale_bookings(sql::transaction& t, const std::string& engine_version,
                                   const std::string& now) {
  return static_cast<int>(
      t.run("UPDATE matches SET status = 'void', finished = ? WHERE status = 'pending' AND id IN "
            "(SELECT match_id FROM pairings WHERE status = 'booked' AND engine_version <> ?)",
            {now, engine_version})
          .changes);
}

void add_history(sql::transaction& t, std::span<const rating_point> points) {
  // One statement per chunk, as models::write_fit.
  constexpr std::size_t chunk = 1000;  // 4 parameters each
  for (std::size_t from = 0; from < points.size(); from += chunk) {
    const auto part = points.subspan(from, std::min(chunk, points.size() - from));
    std::string statement = "INSERT INTO rating_history(model_id, match_id, rating, uncertainty) VALUES ";
    std::vector<sql::value> params;
    params.reserve(part.size() * 4);
    for (std::size_t i = 0; i < part.size(); ++i) {
      if (i > 0) statement += ", ";
      statement += "(?, ?, ?, ?)";
      params.insert(params.end(), {part[i].model_id, part[i].match_id, part[i].rating, part[i].uncertainty});
    }
    statement += " ON CONFLICT(model_id, match_id) DO NOTHING";
    t.run(statement, params);
  }
}

}  // namespace soda::server::storage::pairings
