// The ladder's facts: pairings, their matches, refitted ratings and rating
// history (migration 0005, docs/ladder.md). Like store.cpp, each public
// method is one unit of work under the store's mutex.
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include "storage/store.hpp"

namespace soda::server::storage {
namespace {

using SQLite::Statement;
using SQLite::Transaction;
using SQLite::TransactionBehavior;

// A done pairing with its match and both legs. ?1 ruleset, ?2 seconds.
constexpr const char* fact_select =
    "SELECT p.id, m.id, p.lo_id, p.hi_id, p.lo_points, p.outcome, p.engine_version, "
    "p.finished, m.a_id, b1.id, b1.score, b2.id, b2.score, "
    "EXISTS (SELECT 1 FROM rating_history h WHERE h.match_id = m.id) "
    "FROM pairings p JOIN matches m ON m.id = p.match_id "
    "JOIN bouts b1 ON b1.match_id = m.id AND b1.leg = 1 "
    "JOIN bouts b2 ON b2.match_id = m.id AND b2.leg = 2 "
    "WHERE p.status = 'done' AND p.ruleset = ?1 AND p.seconds = ?2 ";

ladder_fact read_fact(Statement& q) {
  ladder_fact f;
  f.pairing_id = q.getColumn(0).getInt64();
  f.match_id = q.getColumn(1).getInt64();
  f.lo_id = q.getColumn(2).getInt64();
  f.hi_id = q.getColumn(3).getInt64();
  f.lo_points = q.getColumn(4).getInt();
  f.lo_score = q.getColumn(5).getDouble();
  f.engine_version = q.getColumn(6).getString();
  f.finished = q.getColumn(7).isNull() ? std::string() : q.getColumn(7).getString();
  f.a_id = q.getColumn(8).getInt64();
  f.leg1_bout = q.getColumn(9).getInt64();
  f.leg1_score = q.getColumn(10).getInt();
  f.leg2_bout = q.getColumn(11).getInt64();
  f.leg2_score = q.getColumn(12).getInt();
  f.has_history = q.getColumn(13).getInt() != 0;
  return f;
}

}  // namespace

ladder_state store::load_ladder() {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::DEFERRED);
  ladder_state out;
  {
    Statement q(db_,
                "SELECT m.id, m.name, m.owner_id, a.name, m.rating, m.deviation FROM models m "
                "JOIN accounts a ON a.id = m.owner_id WHERE m.retired IS NULL ORDER BY m.id");
    while (q.executeStep()) {
      out.models.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                            q.getColumn(2).getInt64(), q.getColumn(3).getString(),
                            q.getColumn(4).getDouble(), q.getColumn(5).getDouble()});
    }
  }
  const std::string active =
      "AND p.lo_id IN (SELECT id FROM models WHERE retired IS NULL) "
      "AND p.hi_id IN (SELECT id FROM models WHERE retired IS NULL) ";
  {
    Statement q(db_, std::string(fact_select) + active + "ORDER BY p.finished, m.id");
    q.bind(1, settings_.ruleset);
    q.bind(2, settings_.seconds);
    while (q.executeStep()) out.facts.push_back(read_fact(q));
  }
  {
    Statement q(db_, "SELECT p.id, p.lo_id, p.hi_id, p.engine_version, p.status, p.attempts "
                     "FROM pairings p WHERE p.status <> 'done' AND p.ruleset = ?1 AND "
                     "p.seconds = ?2 " + active + "ORDER BY p.id");
    q.bind(1, settings_.ruleset);
    q.bind(2, settings_.seconds);
    while (q.executeStep()) {
      out.pairings.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getInt64(),
                              q.getColumn(2).getInt64(), q.getColumn(3).getString(),
                              q.getColumn(4).getString(), q.getColumn(5).getInt()});
    }
  }
  txn.commit();
  return out;
}

std::optional<row_id> store::book_pairing(row_id first, row_id second, bool locating,
                                          const std::string& engine_version) {
  if (first == second) return std::nullopt;
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  {
    Statement q(db_, "SELECT count(*) FROM models WHERE id IN (?, ?) AND retired IS NULL");
    q.bind(1, first);
    q.bind(2, second);
    q.executeStep();
    if (q.getColumn(0).getInt() != 2) return std::nullopt;
  }
  // A new pairing, or one reopened after a failed attempt; anything else is
  // refused by the key (no row comes back).
  Statement p(db_,
              "INSERT INTO pairings(ruleset, seconds, engine_version, lo_id, hi_id, status, attempts) "
              "VALUES (?, ?, ?, ?, ?, 'booked', 1) "
              "ON CONFLICT(ruleset, seconds, engine_version, lo_id, hi_id) DO UPDATE "
              "SET status = 'booked', attempts = attempts + 1 WHERE status = 'open' RETURNING id");
  p.bind(1, settings_.ruleset);
  p.bind(2, settings_.seconds);
  p.bind(3, engine_version);
  p.bind(4, std::min(first, second));
  p.bind(5, std::max(first, second));
  if (!p.executeStep()) return std::nullopt;
  const row_id pairing = p.getColumn(0).getInt64();
  p.reset();

  const std::string kind = locating ? "placement" : "ladder";
  Statement m(db_, "INSERT INTO matches(kind, a_id, b_id, pairing_id) VALUES (?, ?, ?, ?)");
  m.bind(1, kind);
  m.bind(2, first);
  m.bind(3, second);
  m.bind(4, pairing);
  m.exec();
  const row_id match_id = db_.getLastInsertRowid();
  Statement link(db_, "UPDATE pairings SET match_id = ? WHERE id = ?");
  link.bind(1, match_id);
  link.bind(2, pairing);
  link.exec();
  Statement q(db_,
              "INSERT INTO bouts(kind, match_id, leg, priority, left_id, right_id, ruleset, seconds, "
              "left_dir, right_dir) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 'auto', 'auto')");
  for (int leg = 1; leg <= 2; ++leg) {
    q.reset();
    q.bind(1, kind);
    q.bind(2, match_id);
    q.bind(3, leg);
    q.bind(4, locating ? priority_placement : priority_ladder);
    q.bind(5, leg == 1 ? first : second);
    q.bind(6, leg == 1 ? second : first);
    q.bind(7, settings_.ruleset);
    q.bind(8, settings_.seconds);
    q.exec();
  }
  txn.commit();
  return match_id;
}

void store::write_fit(std::span<const model_fit> models, std::span<const rating_point> history) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  Statement u(db_,
              "UPDATE models SET rating = ?, deviation = ?, matches = ?, wins = ?, draws = ?, "
              "losses = ?, stale_facts = ? WHERE id = ?");
  for (const auto& m : models) {
    u.reset();
    u.bind(1, m.rating);
    u.bind(2, m.uncertainty);
    u.bind(3, m.facts);
    u.bind(4, m.wins);
    u.bind(5, m.draws);
    u.bind(6, m.losses);
    u.bind(7, m.stale_facts);
    u.bind(8, m.id);
    u.exec();
  }
  Statement h(db_,
              "INSERT INTO rating_history(model_id, match_id, rating, uncertainty) VALUES (?, ?, ?, ?) "
              "ON CONFLICT(model_id, match_id) DO NOTHING");
  for (const auto& p : history) {
    h.reset();
    h.bind(1, p.model_id);
    h.bind(2, p.match_id);
    h.bind(3, p.rating);
    h.bind(4, p.uncertainty);
    h.exec();
  }
  txn.commit();
}

std::vector<ladder_fact> store::facts_of(row_id model_id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string(fact_select) + "AND (p.lo_id = ?3 OR p.hi_id = ?3) "
                                              "ORDER BY p.finished DESC, m.id DESC");
  q.bind(1, settings_.ruleset);
  q.bind(2, settings_.seconds);
  q.bind(3, model_id);
  std::vector<ladder_fact> out;
  while (q.executeStep()) out.push_back(read_fact(q));
  return out;
}

std::vector<rating_point> store::rating_history(row_id model_id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "SELECT h.model_id, h.match_id, h.rating, h.uncertainty, m.finished "
              "FROM rating_history h JOIN matches m ON m.id = h.match_id "
              "WHERE h.model_id = ? ORDER BY m.finished, h.match_id");
  q.bind(1, model_id);
  std::vector<rating_point> out;
  while (q.executeStep()) {
    out.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getInt64(),
                   q.getColumn(2).getDouble(), q.getColumn(3).getDouble(),
                   q.getColumn(4).isNull() ? std::string() : q.getColumn(4).getString()});
  }
  return out;
}

int store::void_stale_bookings(const std::string& engine_version) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  const std::string stale =
      "SELECT match_id FROM pairings WHERE status = 'booked' AND engine_version <> ?1";
  Statement b(db_,
              "UPDATE bouts SET status = 'failed', error = 'cancelled: booked for another engine "
              "version', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') "
              "WHERE status IN ('queued', 'running') AND match_id IN (" + stale + ")");
  b.bind(1, engine_version);
  b.exec();
  Statement m(db_,
              "UPDATE matches SET status = 'void', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') "
              "WHERE status = 'pending' AND id IN (" + stale + ")");
  m.bind(1, engine_version);
  m.exec();
  Statement p(db_,
              "UPDATE pairings SET status = 'open', match_id = NULL, attempts = attempts - 1 "
              "WHERE status = 'booked' AND engine_version <> ?1");
  p.bind(1, engine_version);
  const int n = p.exec();
  txn.commit();
  return n;
}

std::vector<repeat_disagreement> store::repeat_disagreements() {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "SELECT p.id, p.lo_id, p.hi_id, p.lo_points, m.id, "
              "CASE WHEN m.a_id = p.lo_id THEN m.a_points ELSE -m.a_points END AS points "
              "FROM matches m JOIN bouts b ON b.match_id = m.id AND b.leg = 1 "
              "JOIN pairings p ON p.lo_id = min(m.a_id, m.b_id) AND p.hi_id = max(m.a_id, m.b_id) "
              "AND p.ruleset = b.ruleset AND p.seconds = b.seconds "
              "AND p.engine_version = b.engine_version AND p.status = 'done' "
              "WHERE m.status = 'done' AND m.pairing_id IS NULL AND points <> p.lo_points "
              "ORDER BY p.id, m.id");
  std::vector<repeat_disagreement> out;
  while (q.executeStep()) {
    out.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getInt64(), q.getColumn(2).getInt64(),
                   q.getColumn(3).getInt(), q.getColumn(4).getInt64(), q.getColumn(5).getInt()});
  }
  return out;
}

int store::unlinked_matches() {
  std::scoped_lock lock(mutex_);
  return db_
      .execAndGet("SELECT count(*) FROM matches WHERE status = 'done' AND pairing_id IS NULL")
      .getInt();
}

}  // namespace soda::server::storage
