#include "storage/store.hpp"

#include <unordered_map>

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include "storage/bout_rows.hpp"
#include "storage/database.hpp"

namespace soda::server::storage {
namespace {

using SQLite::Statement;
using SQLite::Transaction;
using SQLite::TransactionBehavior;

std::optional<std::string> opt_text(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getString();
}
std::optional<double> opt_real(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getDouble();
}
std::optional<int> opt_int(const SQLite::Column& c) {
  if (c.isNull()) return std::nullopt;
  return c.getInt();
}

constexpr const char* model_columns =
    "m.id, m.owner_id, a.name, m.name, m.masses, m.springs, m.muscles, m.canonical_hash, "
    "m.created, m.retired, m.rating, m.deviation, m.volatility, m.matches, m.wins, m.draws, "
    "m.losses, m.placement_remaining, m.natural_direction, m.parent_id "
    "FROM models m JOIN accounts a ON a.id = m.owner_id";

model_record read_model(Statement& q) {
  model_record m;
  m.id = q.getColumn(0).getInt64();
  m.owner_id = q.getColumn(1).getInt64();
  m.owner_name = q.getColumn(2).getString();
  m.name = q.getColumn(3).getString();
  m.masses = q.getColumn(4).getInt();
  m.springs = q.getColumn(5).getInt();
  m.muscles = q.getColumn(6).getInt();
  m.hash = q.getColumn(7).getString();
  m.created = q.getColumn(8).getString();
  m.retired = opt_text(q.getColumn(9));
  m.rating = {q.getColumn(10).getDouble(), q.getColumn(11).getDouble(),
              q.getColumn(12).getDouble()};
  m.matches = q.getColumn(13).getInt();
  m.wins = q.getColumn(14).getInt();
  m.draws = q.getColumn(15).getInt();
  m.losses = q.getColumn(16).getInt();
  m.placement_remaining = q.getColumn(17).getInt();
  m.natural_direction = opt_int(q.getColumn(18));
  if (!q.getColumn(19).isNull()) m.parent_id = q.getColumn(19).getInt64();
  return m;
}

constexpr const char* bout_columns =
    "b.id, b.kind, b.match_id, b.leg, b.priority, b.left_id, b.right_id, l.name, r.name, "
    "b.ruleset, b.seconds, b.left_dir, b.right_dir, b.requested_by, b.status, b.attempts, "
    "b.created, b.started, b.finished, b.engine_version, b.score, b.winner, b.frames, "
    "b.contact_frame, b.contact_x, b.trajectory_hash, b.left_inverted, b.left_mirrored, "
    "b.right_inverted, b.right_mirrored, b.tunnelled, b.error, b.live "
    "FROM bouts b JOIN models l ON l.id = b.left_id JOIN models r ON r.id = b.right_id";

bout_record read_bout(Statement& q) {
  bout_record b;
  b.id = q.getColumn(0).getInt64();
  b.spec.kind = q.getColumn(1).getString();
  if (!q.getColumn(2).isNull()) b.match_id = q.getColumn(2).getInt64();
  b.leg = opt_int(q.getColumn(3));
  b.priority = q.getColumn(4).getInt();
  b.spec.left_id = q.getColumn(5).getInt64();
  b.spec.right_id = q.getColumn(6).getInt64();
  b.left_name = q.getColumn(7).getString();
  b.right_name = q.getColumn(8).getString();
  b.spec.ruleset = q.getColumn(9).getString();
  b.spec.seconds = q.getColumn(10).getInt();
  b.spec.left_dir = q.getColumn(11).getString();
  b.spec.right_dir = q.getColumn(12).getString();
  if (!q.getColumn(13).isNull()) b.spec.requested_by = q.getColumn(13).getInt64();
  b.status = q.getColumn(14).getString();
  b.attempts = q.getColumn(15).getInt();
  b.created = q.getColumn(16).getString();
  b.started = opt_text(q.getColumn(17));
  b.finished = opt_text(q.getColumn(18));
  b.engine_version = opt_text(q.getColumn(19));
  if (b.status == "done") {
    stored_result r;
    r.score = q.getColumn(20).getInt();
    r.winner = q.getColumn(21).getString();
    r.frames = q.getColumn(22).getInt();
    r.contact_frame = opt_int(q.getColumn(23));
    r.contact_x = opt_real(q.getColumn(24));
    r.trajectory_hash = q.getColumn(25).getString();
    r.left_inverted = q.getColumn(26).getInt() != 0;
    r.left_mirrored = q.getColumn(27).getInt() != 0;
    r.right_inverted = q.getColumn(28).getInt() != 0;
    r.right_mirrored = q.getColumn(29).getInt() != 0;
    r.tunnelled = q.getColumn(30).getInt();
    b.result = r;
  }
  b.error = opt_text(q.getColumn(31));
  b.spec.live = q.getColumn(32).getInt() != 0;
  return b;
}

constexpr const char* match_columns =
    "id, kind, a_id, b_id, status, a_points, outcome, a_rating_before, a_rating_after, "
    "b_rating_before, b_rating_after, a_deviation_after, b_deviation_after, created, finished "
    "FROM matches";

match_record read_match(Statement& q) {
  match_record m;
  m.id = q.getColumn(0).getInt64();
  m.kind = q.getColumn(1).getString();
  m.a_id = q.getColumn(2).getInt64();
  m.b_id = q.getColumn(3).getInt64();
  m.status = q.getColumn(4).getString();
  m.a_points = opt_int(q.getColumn(5));
  m.outcome = opt_real(q.getColumn(6));
  m.a_rating_before = opt_real(q.getColumn(7));
  m.a_rating_after = opt_real(q.getColumn(8));
  m.b_rating_before = opt_real(q.getColumn(9));
  m.b_rating_after = opt_real(q.getColumn(10));
  m.a_deviation_after = opt_real(q.getColumn(11));
  m.b_deviation_after = opt_real(q.getColumn(12));
  m.created = q.getColumn(13).getString();
  m.finished = opt_text(q.getColumn(14));
  return m;
}

void bind_optional(Statement& q, int index, const std::optional<row_id>& v) {
  if (v) {
    q.bind(index, *v);
  } else {
    q.bind(index);
  }
}

}  // namespace

void bind_bout_spec(Statement& q, const bout_spec& s, int priority) {
  q.bind(1, s.kind);
  q.bind(2, priority);
  q.bind(3, s.left_id);
  q.bind(4, s.right_id);
  q.bind(5, s.ruleset);
  q.bind(6, s.seconds);
  q.bind(7, s.left_dir);
  q.bind(8, s.right_dir);
  bind_optional(q, 9, s.requested_by);
  q.bind(10, s.live ? 1 : 0);
}

store::store(const std::string& path, ladder_settings settings)
    : db_(open_database(path)), settings_(std::move(settings)) {}

// ---- accounts

std::optional<account> store::create_account(const std::string& name,
                                             const std::string& token_hash) {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "INSERT INTO accounts(name, token_hash) VALUES (?, ?) ON CONFLICT(name) DO NOTHING "
              "RETURNING id, name, created");
  q.bind(1, name);
  q.bind(2, token_hash.data(), static_cast<int>(token_hash.size()));
  if (!q.executeStep()) return std::nullopt;
  return account{q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                 q.getColumn(2).getString()};
}

std::optional<account> store::account_by_token(const std::string& token_hash) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT id, name, created FROM accounts WHERE token_hash = ?");
  q.bind(1, token_hash.data(), static_cast<int>(token_hash.size()));
  if (!q.executeStep()) return std::nullopt;
  return account{q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                 q.getColumn(2).getString()};
}

std::optional<account> store::account_by_name(const std::string& name) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT id, name, created FROM accounts WHERE name = ?");
  q.bind(1, name);
  if (!q.executeStep()) return std::nullopt;
  return account{q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                 q.getColumn(2).getString()};
}

int store::model_count(row_id owner_id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT count(*) FROM models WHERE owner_id = ?");
  q.bind(1, owner_id);
  q.executeStep();
  return q.getColumn(0).getInt();
}

// ---- models

std::variant<model_record, upload_refusal> store::insert_model(const new_model& m,
                                                               std::optional<upload_quota> quota) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  {
    Statement dup(db_, "SELECT id FROM models WHERE canonical_hash = ?");
    dup.bind(1, m.hash);
    if (dup.executeStep()) return upload_refusal{duplicate_model{dup.getColumn(0).getInt64()}};
  }
  if (quota) {
    // The oldest upload inside the window decides when the next one is allowed.
    Statement q(db_,
                "SELECT count(*), min(unixepoch(created)) FROM models "
                "WHERE owner_id = ? AND unixepoch(created) > unixepoch('now') - ?");
    q.bind(1, m.owner_id);
    q.bind(2, static_cast<std::int64_t>(quota->window.count()));
    q.executeStep();
    if (q.getColumn(0).getInt() >= quota->models) {
      const auto oldest = q.getColumn(1).getInt64();
      const auto now = db_.execAndGet("SELECT unixepoch('now')").getInt64();
      const auto wait = std::max<std::int64_t>(1, oldest + quota->window.count() - now);
      return upload_refusal{over_quota{std::chrono::seconds(wait)}};
    }
  }

  Statement ins(db_,
                "INSERT INTO models(owner_id, name, xml, canonical_hash, masses, springs, muscles, "
                "rating, deviation, volatility, placement_remaining, parent_id) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 0, 0, ?)");
  ins.bind(1, m.owner_id);
  ins.bind(2, m.name);
  ins.bind(3, m.xml);
  ins.bind(4, m.hash);
  ins.bind(5, m.masses);
  ins.bind(6, m.springs);
  ins.bind(7, m.muscles);
  ins.bind(8, settings_.initial_rating);
  ins.bind(9, settings_.initial_uncertainty);
  bind_optional(ins, 10, m.parent_id);
  ins.exec();
  const row_id id = db_.getLastInsertRowid();
  txn.commit();

  Statement q(db_, std::string("SELECT ") + model_columns + " WHERE m.id = ?");
  q.bind(1, id);
  q.executeStep();
  return read_model(q);
}

std::optional<model_record> store::model(row_id id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string("SELECT ") + model_columns + " WHERE m.id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  return read_model(q);
}

std::optional<std::string> store::model_xml(row_id id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT xml FROM models WHERE id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  return q.getColumn(0).getString();
}

std::optional<row_id> store::model_by_hash(const std::string& hash) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT id FROM models WHERE canonical_hash = ?");
  q.bind(1, hash);
  if (!q.executeStep()) return std::nullopt;
  return q.getColumn(0).getInt64();
}

std::vector<model_record> store::models(int offset, int limit, std::optional<row_id> owner) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string("SELECT ") + model_columns +
                       " WHERE (?1 IS NULL OR m.owner_id = ?1) ORDER BY m.id LIMIT ?2 OFFSET ?3");
  bind_optional(q, 1, owner);
  q.bind(2, limit);
  q.bind(3, offset);
  std::vector<model_record> out;
  while (q.executeStep()) out.push_back(read_model(q));
  return out;
}

int store::count_models(std::optional<row_id> owner) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "SELECT count(*) FROM models WHERE (?1 IS NULL OR owner_id = ?1)");
  bind_optional(q, 1, owner);
  q.executeStep();
  return q.getColumn(0).getInt();
}

std::optional<model_record> store::retire_model(row_id id) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  {
    Statement q(db_,
                "UPDATE models SET retired = strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), "
                "placement_remaining = 0 WHERE id = ? AND retired IS NULL");
    q.bind(1, id);
    q.exec();
  }
  {
    Statement q(db_,
                "UPDATE bouts SET status = 'failed', error = 'cancelled: a model in this match "
                "was retired', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') "
                "WHERE status = 'queued' AND match_id IN "
                "(SELECT id FROM matches WHERE status = 'pending' AND (a_id = ?1 OR b_id = ?1))");
    q.bind(1, id);
    q.exec();
  }
  {
    // Its booked pairings were never played: open again (a retired model
    // is off the ladder, so nothing books them).
    Statement q(db_,
                "UPDATE pairings SET status = 'open', match_id = NULL "
                "WHERE status = 'booked' AND (lo_id = ?1 OR hi_id = ?1)");
    q.bind(1, id);
    q.exec();
  }
  {
    Statement q(db_,
                "UPDATE matches SET status = 'void', finished = strftime('%Y-%m-%dT%H:%M:%fZ', "
                "'now') WHERE status = 'pending' AND (a_id = ?1 OR b_id = ?1)");
    q.bind(1, id);
    q.exec();
  }
  txn.commit();
  Statement q(db_, std::string("SELECT ") + model_columns + " WHERE m.id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  return read_model(q);
}

void store::set_natural_direction(row_id id, int direction) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "UPDATE models SET natural_direction = ? WHERE id = ?");
  q.bind(1, direction);
  q.bind(2, id);
  q.exec();
}

std::vector<match_record> store::matches_of(row_id model_id, int limit) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string("SELECT ") + match_columns +
                       " WHERE (a_id = ?1 OR b_id = ?1) AND status = 'done' "
                       "ORDER BY id DESC LIMIT ?2");
  q.bind(1, model_id);
  q.bind(2, limit);
  std::vector<match_record> out;
  while (q.executeStep()) out.push_back(read_match(q));
  return out;
}

// ---- ladder

std::vector<ladder_row> store::ladder() {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "SELECT m.id, m.name, m.owner_id, a.name, m.rating, m.deviation, m.volatility, "
              "m.matches, m.wins, m.draws, m.losses, m.stale_facts "
              "FROM models m JOIN accounts a ON a.id = m.owner_id WHERE m.retired IS NULL "
              "ORDER BY m.rating DESC, m.deviation ASC, m.id ASC");
  std::vector<ladder_row> out;
  while (q.executeStep()) {
    ladder_row r;
    r.model_id = q.getColumn(0).getInt64();
    r.name = q.getColumn(1).getString();
    r.owner_id = q.getColumn(2).getInt64();
    r.owner_name = q.getColumn(3).getString();
    r.rating = {q.getColumn(4).getDouble(), q.getColumn(5).getDouble(), q.getColumn(6).getDouble()};
    r.matches = q.getColumn(7).getInt();
    r.wins = q.getColumn(8).getInt();
    r.draws = q.getColumn(9).getInt();
    r.losses = q.getColumn(10).getInt();
    r.stale_facts = q.getColumn(11).getInt();
    r.provisional = r.matches < settings_.placement_matches;
    out.push_back(std::move(r));
  }
  return out;
}

// Called inside finish_bout's transaction once both legs are done: the
// match's outcome becomes its pairing's fact. The ratings are refitted after
// the commit (ladder::ladder_service), from all facts.
void store::complete_match(row_id match_id) {
  Statement mq(db_, "SELECT a_id, b_id, pairing_id FROM matches WHERE id = ? AND status = 'pending'");
  mq.bind(1, match_id);
  if (!mq.executeStep()) return;  // voided while its last bout ran
  const row_id a = mq.getColumn(0).getInt64();
  const row_id b = mq.getColumn(1).getInt64();
  const bool has_pairing = !mq.getColumn(2).isNull();
  const row_id pairing = has_pairing ? mq.getColumn(2).getInt64() : 0;
  mq.reset();

  // Leg 1 has a on the left, leg 2 on the right: a's points are its margin in
  // leg 1 plus its margin in leg 2.
  Statement legs(db_, "SELECT leg, score FROM bouts WHERE match_id = ? AND status = 'done'");
  legs.bind(1, match_id);
  int a_points = 0, done = 0;
  while (legs.executeStep()) {
    const int score = legs.getColumn(1).getInt();
    a_points += legs.getColumn(0).getInt() == 1 ? score : -score;
    ++done;
  }
  if (done != 2) return;
  const double outcome = a_points > 0 ? 1.0 : a_points < 0 ? 0.0 : 0.5;

  Statement fin(db_,
                "UPDATE matches SET status = 'done', a_points = ?, outcome = ?, "
                "finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  fin.bind(1, a_points);
  fin.bind(2, outcome);
  fin.bind(3, match_id);
  fin.exec();
  if (!has_pairing) return;
  const bool a_is_lo = a < b;
  Statement fact(db_,
                 "UPDATE pairings SET status = 'done', match_id = ?, lo_points = ?, outcome = ?, "
                 "finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ? AND status = 'booked'");
  fact.bind(1, match_id);
  fact.bind(2, a_is_lo ? a_points : -a_points);
  fact.bind(3, a_is_lo ? outcome : 1 - outcome);
  fact.bind(4, pairing);
  fact.exec();
}

// ---- bouts

row_id store::enqueue_bout(const bout_spec& s, int priority) {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "INSERT INTO bouts(kind, priority, left_id, right_id, ruleset, seconds, left_dir, "
              "right_dir, requested_by, live) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  bind_bout_spec(q, s, priority);
  q.exec();
  return db_.getLastInsertRowid();
}

std::optional<bout_record> store::bout(row_id id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string("SELECT ") + bout_columns + " WHERE b.id = ?");
  q.bind(1, id);
  if (!q.executeStep()) return std::nullopt;
  return read_bout(q);
}

std::vector<bout_record> store::bouts(std::optional<row_id> model_id, int offset, int limit) {
  std::scoped_lock lock(mutex_);
  std::vector<bout_record> out;
  if (model_id) {
    // Two index range scans, merged by id: faster than an OR over both columns.
    // Each side needs at most offset + limit rows for the merged page.
    Statement q(db_, std::string("SELECT ") + bout_columns +
                         " WHERE b.id IN (SELECT id FROM (SELECT id FROM bouts WHERE left_id = ?1 "
                         "ORDER BY id DESC LIMIT ?4) UNION SELECT id FROM (SELECT id FROM bouts "
                         "WHERE right_id = ?1 ORDER BY id DESC LIMIT ?4)) ORDER BY b.id DESC "
                         "LIMIT ?2 OFFSET ?3");
    q.bind(1, *model_id);
    q.bind(2, limit);
    q.bind(3, offset);
    q.bind(4, static_cast<std::int64_t>(offset) + limit);
    while (q.executeStep()) out.push_back(read_bout(q));
  } else {
    Statement q(db_, std::string("SELECT ") + bout_columns + " ORDER BY b.id DESC LIMIT ? OFFSET ?");
    q.bind(1, limit);
    q.bind(2, offset);
    while (q.executeStep()) out.push_back(read_bout(q));
  }
  return out;
}

bool store::mark_live(row_id id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_, "UPDATE bouts SET live = 1 WHERE id = ? AND status = 'queued'");
  q.bind(1, id);
  return q.exec() > 0;
}

std::optional<bout_record> store::best_queued_for_tv() {
  std::scoped_lock lock(mutex_);
  Statement q(db_, std::string("SELECT ") + bout_columns +
                       " WHERE b.status = 'queued' AND b.kind IN ('ladder', 'placement') "
                       "ORDER BY l.rating + r.rating DESC, b.id LIMIT 1");
  if (!q.executeStep()) return std::nullopt;
  return read_bout(q);
}

int store::queued_challenges(row_id account_id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "SELECT count(*) FROM bouts WHERE requested_by = ? AND status IN ('queued', 'running')");
  q.bind(1, account_id);
  q.executeStep();
  return q.getColumn(0).getInt();
}

std::optional<bout_record> store::claim_next_bout(bool live_ok) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  Statement pick(db_, std::string("UPDATE bouts SET status = 'running', attempts = attempts + 1, "
                                  "started = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = "
                                  "(SELECT id FROM bouts WHERE status = 'queued'") +
                          (live_ok ? "" : " AND live = 0") +
                          " ORDER BY priority, id LIMIT 1) RETURNING id");
  if (!pick.executeStep()) return std::nullopt;
  const row_id id = pick.getColumn(0).getInt64();
  pick.reset();
  Statement q(db_, std::string("SELECT ") + bout_columns + " WHERE b.id = ?");
  q.bind(1, id);
  q.executeStep();
  auto record = read_bout(q);
  q.reset();
  txn.commit();
  return record;
}

std::optional<finish_outcome> store::finish_bout(row_id id, const stored_result& r,
                                                 const std::string& engine_version) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  Statement q(db_,
              "UPDATE bouts SET status = 'done', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), "
              "engine_version = ?, score = ?, winner = ?, frames = ?, contact_frame = ?, "
              "contact_x = ?, trajectory_hash = ?, left_inverted = ?, left_mirrored = ?, "
              "right_inverted = ?, right_mirrored = ?, tunnelled = ? "
              "WHERE id = ? AND status = 'running' RETURNING match_id");
  q.bind(1, engine_version);
  q.bind(2, r.score);
  q.bind(3, r.winner);
  q.bind(4, r.frames);
  if (r.contact_frame) q.bind(5, *r.contact_frame); else q.bind(5);
  if (r.contact_x) q.bind(6, *r.contact_x); else q.bind(6);
  q.bind(7, r.trajectory_hash);
  q.bind(8, r.left_inverted ? 1 : 0);
  q.bind(9, r.left_mirrored ? 1 : 0);
  q.bind(10, r.right_inverted ? 1 : 0);
  q.bind(11, r.right_mirrored ? 1 : 0);
  q.bind(12, r.tunnelled);
  q.bind(13, id);
  if (!q.executeStep()) return std::nullopt;
  finish_outcome out;
  const auto match = q.getColumn(0);
  std::optional<row_id> match_id;
  if (!match.isNull()) match_id = match.getInt64();
  q.reset();
  if (match_id) {
    Statement left(db_, "SELECT count(*) FROM bouts WHERE match_id = ? AND status = 'done'");
    left.bind(1, *match_id);
    left.executeStep();
    if (left.getColumn(0).getInt() == 2) {
      complete_match(*match_id);
      out.match_completed = match_id;
    }
  }
  txn.commit();
  return out;
}

bool store::fail_bout(row_id id, const std::string& error) {
  std::scoped_lock lock(mutex_);
  Transaction txn(db_, TransactionBehavior::IMMEDIATE);
  Statement q(db_,
              "UPDATE bouts SET status = 'failed', error = ?, "
              "finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ? AND status = 'running' "
              "RETURNING match_id");
  q.bind(1, error);
  q.bind(2, id);
  if (!q.executeStep()) return false;
  const auto match = q.getColumn(0);
  std::optional<row_id> match_id;
  if (!match.isNull()) match_id = match.getInt64();
  q.reset();
  if (match_id) {
    // A match with a failed leg cannot be rated: void it and drop its other leg.
    Statement v(db_,
                "UPDATE matches SET status = 'void', finished = strftime('%Y-%m-%dT%H:%M:%fZ', "
                "'now') WHERE id = ? AND status = 'pending'");
    v.bind(1, *match_id);
    v.exec();
    Statement other(db_,
                    "UPDATE bouts SET status = 'failed', error = 'cancelled: the other bout of its "
                    "match failed', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') "
                    "WHERE match_id = ? AND status = 'queued'");
    other.bind(1, *match_id);
    other.exec();
    // Its pairing may be tried again, up to the retry limit.
    Statement retry(db_,
                    "UPDATE pairings SET status = CASE WHEN attempts >= ? THEN 'failed' ELSE 'open' "
                    "END WHERE status = 'booked' AND id = (SELECT pairing_id FROM matches WHERE id = ?)");
    retry.bind(1, settings_.max_attempts);
    retry.bind(2, *match_id);
    retry.exec();
  }
  txn.commit();
  return true;
}

int store::requeue_running() {
  std::scoped_lock lock(mutex_);
  return db_.exec("UPDATE bouts SET status = 'queued', started = NULL WHERE status = 'running'");
}

bool store::requeue(row_id id) {
  std::scoped_lock lock(mutex_);
  Statement q(db_,
              "UPDATE bouts SET status = 'queued', started = NULL WHERE id = ? AND status = 'running'");
  q.bind(1, id);
  return q.exec() == 1;
}

int store::queue_depth() {
  std::scoped_lock lock(mutex_);
  return db_.execAndGet("SELECT count(*) FROM bouts WHERE status = 'queued'").getInt();
}

}  // namespace soda::server::storage
