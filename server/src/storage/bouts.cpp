#include "storage/bouts.hpp"

#include <algorithm>

#include "storage/accounts.hpp"
#include "storage/values.hpp"

namespace soda::server::storage::bouts {
namespace {

constexpr char bout_select[] =
    "SELECT b.id, b.kind, b.match_id, b.leg, b.priority, b.left_id, b.right_id, l.name, r.name, "
    "b.ruleset, b.seconds, b.left_dir, b.right_dir, b.requested_by, b.status, b.attempts, "
    "b.created, b.started, b.finished, b.engine_version, b.score, b.winner, b.frames, "
    "b.contact_frame, b.contact_x, b.trajectory_hash, b.left_inverted, b.left_mirrored, "
    "b.right_inverted, b.right_mirrored, b.tunnelled, b.error, b.live, b.broadcast_start "
    "FROM bouts b JOIN models l ON l.id = b.left_id JOIN models r ON r.id = b.right_id ";

bout_record read_bout(const sql::row& q) {
  bout_record b;
  b.id = q.int64(0);
  b.spec.kind = stored(parse_bout_kind(q.text(1)), "bout kind", q.text(1));
  b.match_id = q.opt_int64(2);
  b.leg = q.opt_int32(3);
  b.priority = q.int32(4);
  b.spec.left_id = q.int64(5);
  b.spec.right_id = q.int64(6);
  b.left_name = q.text(7);
  b.right_name = q.text(8);
  b.spec.ruleset = stored(soda::parse_ruleset(q.text(9)), "rule set", q.text(9));
  b.spec.seconds = q.int32(10);
  b.spec.left_dir = stored(soda::parse_direction(q.text(11)), "direction", q.text(11));
  b.spec.right_dir = stored(soda::parse_direction(q.text(12)), "direction", q.text(12));
  b.spec.requested_by = q.opt_int64(13);
  b.status = stored(parse_bout_status(q.text(14)), "bout status", q.text(14));
  b.attempts = q.int32(15);
  b.created = q.text(16);
  b.started = q.opt_text(17);
  b.finished = q.opt_text(18);
  b.engine_version = q.opt_text(19);
  if (b.status == bout_status::done) {
    stored_result r;
    r.score = q.int32(20);
    r.winner = stored(parse_winner(q.text(21)), "winner", q.text(21));
    r.frames = q.int32(22);
    r.contact_frame = q.opt_int32(23);
    r.contact_x = q.opt_real(24);
    r.trajectory_hash = q.text(25);
    // Rows from before these columns were written have them NULL.
    r.left_inverted = q.opt_int64(26).value_or(0) != 0;
    r.left_mirrored = q.opt_int64(27).value_or(0) != 0;
    r.right_inverted = q.opt_int64(28).value_or(0) != 0;
    r.right_mirrored = q.opt_int64(29).value_or(0) != 0;
    r.tunnelled = q.opt_int32(30).value_or(0);
    b.result = r;
  }
  b.error = q.opt_text(31);
  b.spec.live = q.int64(32) != 0;
  b.broadcast_start = q.opt_text(33);
  return b;
}

std::vector<bout_record> read_bouts(const sql::result& r) {
  std::vector<bout_record> out;
  out.reserve(r.rows.size());
  for (const auto& row : r.rows) out.push_back(read_bout(row));
  return out;
}

std::optional<ended> first_match(const sql::result& r) {
  if (r.empty()) return std::nullopt;
  return ended{r.front().opt_int64(0)};
}

// The first column of every row, ascending (RETURNING has no order).
std::vector<row_id> ids_of(const sql::result& r) {
  std::vector<row_id> ids;
  ids.reserve(r.rows.size());
  for (const auto& row : r.rows) ids.push_back(row.int64(0));
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

row_id insert(sql::transaction& t, const new_bout& b, const std::string& now) {
  const auto& s = b.spec;
  return t.run("INSERT INTO bouts(kind, match_id, leg, priority, left_id, right_id, ruleset, seconds, "
               "left_dir, right_dir, requested_by, live, created) "
               "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id",
               {name(s.kind), nullable(b.match_id), nullable(b.leg), std::int64_t{b.priority}, s.left_id,
                s.right_id, name(s.ruleset), std::int64_t{s.seconds}, name(s.left_dir), name(s.right_dir),
                nullable(s.requested_by), flag(s.live), now})
      .front()
      .int64(0);
}

std::optional<row_id> insert_within(sql::transaction& t, const new_bout& b, int max_queued,
                                    const std::string& now) {
  // One write transaction holds the check and the insert together (the
  // requester's row is held meanwhile, see accounts::lock).
  if (b.spec.requested_by) {
    accounts::lock(t, *b.spec.requested_by);
    if (active_of_requester(t, *b.spec.requested_by) >= max_queued) return std::nullopt;
  }
  return insert(t, b, now);
}

std::optional<bout_record> find(sql::transaction& t, row_id id) {
  const auto r = t.run(join(bout_select, "WHERE b.id = ?"), {id});
  if (r.empty()) return std::nullopt;
  return read_bout(r.front());
}

std::vector<bout_record> list(sql::transaction& t, std::optional<row_id> model_id, int offset, int limit) {
  if (!model_id) {
    return read_bouts(t.run(join(bout_select, "ORDER BY b.id DESC LIMIT ? OFFSET ?"),
                            {std::int64_t{limit}, std::int64_t{offset}}));
  }
  // Two index range scans, merged by id: faster than an OR over both columns.
  // Each side needs at most offset + limit rows for the merged page.
  const std::int64_t side = std::int64_t{offset} + limit;
  static constexpr auto of_model =
      join(bout_select,
           "WHERE b.id IN (SELECT id FROM (SELECT id FROM bouts WHERE left_id = ? "
           "ORDER BY id DESC LIMIT ?) AS by_left UNION SELECT id FROM (SELECT id FROM bouts "
           "WHERE right_id = ? ORDER BY id DESC LIMIT ?) AS by_right) ORDER BY b.id DESC LIMIT ? OFFSET ?");
  return read_bouts(t.run(of_model,
                          {*model_id, side, *model_id, side, std::int64_t{limit}, std::int64_t{offset}}));
}

int active_of_requester(sql::transaction& t, row_id account_id) {
  return t.run("SELECT count(*) FROM bouts WHERE requested_by = ? AND status IN ('queued', 'running')",
               {account_id})
      .front()
      .int32(0);
}

int queue_depth(sql::transaction& t) {
  return t.run("SELECT count(*) FROM bouts WHERE status = 'queued'").front().int32(0);
}

std::optional<bout_record> claim_next(sql::transaction& t, bool live_ok, const lease& l,
                                      const std::string& now) {
  // PostgreSQL: the inner SELECT skips the rows other sessions' claims hold,
  // so concurrent workers never wait on, or take, the same bout. SQLite's
  // write transaction already runs one claim at a time.
  static constexpr char pick[] =
      "UPDATE bouts SET status = 'running', attempts = attempts + 1, started = ?, lease_holder = ?, "
      "lease_deadline = ? WHERE id = (SELECT id FROM bouts WHERE status = 'queued' ";
  static constexpr char tail[] = "ORDER BY priority, id LIMIT 1) RETURNING id";
  static constexpr char pg_tail[] = "ORDER BY priority, id LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING id";
  static constexpr auto any = join(pick, tail);
  static constexpr auto not_live = join(pick, "AND live = 0 ", tail);
  static constexpr auto pg_any = join(pick, pg_tail);
  static constexpr auto pg_not_live = join(pick, "AND live = 0 ", pg_tail);
  const bool pg = t.dialect() == sql::dialect::postgresql;
  const std::string_view statement = pg ? (live_ok ? std::string_view(pg_any) : pg_not_live)
                                        : (live_ok ? std::string_view(any) : not_live);
  const auto picked = t.run(statement, {now, l.holder, l.deadline});
  if (picked.empty()) return std::nullopt;
  return find(t, picked.front().int64(0));
}

int renew_leases(sql::transaction& t, const std::string& holder, const std::string& deadline) {
  return static_cast<int>(
      t.run("UPDATE bouts SET lease_deadline = ? WHERE status = 'running' AND lease_holder = ?",
            {deadline, holder})
          .changes);
}

bool mark_live(sql::transaction& t, row_id id) {
  return t.run("UPDATE bouts SET live = 1 WHERE id = ? AND status = 'queued'", {id}).changes > 0;
}

std::optional<std::string> start_broadcast(sql::transaction& t, row_id id, const std::string& holder,
                                           const std::string& now) {
  const auto r = t.run(
      "UPDATE bouts SET broadcast_start = COALESCE(broadcast_start, ?) WHERE id = ? AND status = 'running' "
      "AND lease_holder = ? AND live = 1 RETURNING broadcast_start",
      {now, id, holder});
  if (r.empty()) return std::nullopt;
  return r.front().text(0);
}

std::vector<bout_record> broadcasting(sql::transaction& t, int limit) {
  static constexpr auto running = join(bout_select,
                                       "WHERE b.status = 'running' AND b.broadcast_start IS NOT NULL "
                                       "ORDER BY b.id LIMIT ?");
  return read_bouts(t.run(running, {std::int64_t{limit}}));
}

std::optional<bout_record> best_queued_for_tv(sql::transaction& t) {
  static constexpr auto best = join(bout_select,
                                    "WHERE b.status = 'queued' AND b.kind IN ('ladder', 'placement') "
                                    "ORDER BY l.rating + r.rating DESC, b.id LIMIT 1");
  const auto r = t.run(best);
  if (r.empty()) return std::nullopt;
  return read_bout(r.front());
}

std::optional<ended> finish(sql::transaction& t, row_id id, const std::string& holder, const stored_result& r,
                            const std::string& engine_version, const std::string& now) {
  return first_match(t.run(
      "UPDATE bouts SET status = 'done', finished = ?, engine_version = ?, score = ?, winner = ?, "
      "frames = ?, contact_frame = ?, contact_x = ?, trajectory_hash = ?, left_inverted = ?, "
      "left_mirrored = ?, right_inverted = ?, right_mirrored = ?, tunnelled = ?, lease_holder = NULL, "
      "lease_deadline = NULL WHERE id = ? AND status = 'running' AND lease_holder = ? RETURNING match_id",
      {now, engine_version, std::int64_t{r.score}, name(r.winner), std::int64_t{r.frames},
       nullable(r.contact_frame), nullable(r.contact_x), r.trajectory_hash, flag(r.left_inverted),
       flag(r.left_mirrored), flag(r.right_inverted), flag(r.right_mirrored), std::int64_t{r.tunnelled},
       id, holder}));
}

std::optional<ended> fail(sql::transaction& t, row_id id, const std::string& holder, const std::string& error,
                          const std::string& now) {
  // A row from before leases has no holder; only its recovery (holder "")
  // fails it.
  return first_match(t.run("UPDATE bouts SET status = 'failed', error = ?, finished = ?, lease_holder = NULL, "
                           "lease_deadline = NULL WHERE id = ? AND status = 'running' AND "
                           "COALESCE(lease_holder, '') = ? RETURNING match_id",
                           {error, now, id, holder}));
}

std::vector<std::pair<int, int>> done_legs(sql::transaction& t, row_id match_id) {
  std::vector<std::pair<int, int>> out;
  for (const auto& row :
       t.run("SELECT leg, score FROM bouts WHERE match_id = ? AND status = 'done' ORDER BY leg", {match_id})
           .rows) {
    out.emplace_back(row.int32(0), row.int32(1));
  }
  return out;
}

std::vector<row_id> fail_queued_of_match(sql::transaction& t, row_id match_id, const std::string& error,
                                         const std::string& now) {
  return ids_of(t.run("UPDATE bouts SET status = 'failed', error = ?, finished = ? "
                      "WHERE match_id = ? AND status = 'queued' RETURNING id",
                      {error, now, match_id}));
}

std::vector<row_id> fail_queued_of_model_matches(sql::transaction& t, row_id model_id, const std::string& error,
                                                 const std::string& now) {
  return ids_of(
      t.run("UPDATE bouts SET status = 'failed', error = ?, finished = ? WHERE status = 'queued' AND "
            "match_id IN (SELECT id FROM matches WHERE status = 'pending' AND (a_id = ? OR b_id = ?)) "
            "RETURNING id",
            {error, now, model_id, model_id}));
}

int fail_active_of_stale_bookings(sql::transaction& t, const std::string& engine_version,
                                  const std::string& error, const std::string& now) {
  return static_cast<int>(
      t.run("UPDATE bouts SET status = 'failed', error = ?, finished = ?, lease_holder = NULL, "
            "lease_deadline = NULL WHERE status IN ('queued', 'running') AND match_id IN "
            "(SELECT match_id FROM pairings WHERE status = 'booked' AND engine_version <> ?)",
            {error, now, engine_version})
          .changes);
}

std::vector<abandoned_bout> abandoned(sql::transaction& t, const std::optional<std::string>& before,
                                      int min_attempts) {
  const auto rows =
      before ? t.run("SELECT id, COALESCE(lease_holder, ''), attempts FROM bouts WHERE status = 'running' "
                     "AND (lease_deadline < ? OR lease_deadline IS NULL) AND attempts >= ? ORDER BY id",
                     {*before, std::int64_t{min_attempts}})
             : t.run("SELECT id, COALESCE(lease_holder, ''), attempts FROM bouts WHERE status = 'running' "
                     "AND attempts >= ? ORDER BY id",
                     {std::int64_t{min_attempts}});
  std::vector<abandoned_bout> out;
  out.reserve(rows.rows.size());
  for (const auto& row : rows.rows) out.push_back({row.int64(0), row.text(1), row.int32(2)});
  return out;
}

int requeue_abandoned(sql::transaction& t, const std::optional<std::string>& before) {
  static constexpr char requeue[] =
      "UPDATE bouts SET status = 'queued', started = NULL, lease_holder = NULL, lease_deadline = NULL "
      "WHERE status = 'running' ";
  static constexpr auto expired = join(requeue, "AND (lease_deadline < ? OR lease_deadline IS NULL)");
  return static_cast<int>(before ? t.run(expired, {*before}).changes : t.run(requeue).changes);
}

int release_leases(sql::transaction& t, const std::string& holder) {
  return static_cast<int>(t.run("UPDATE bouts SET status = 'queued', started = NULL, lease_holder = NULL, "
                                "lease_deadline = NULL WHERE status = 'running' AND lease_holder = ?",
                                {holder})
                              .changes);
}

}  // namespace soda::server::storage::bouts
