#include "storage/models.hpp"

#include <algorithm>

#include "storage/accounts.hpp"
#include "storage/values.hpp"

namespace soda::server::storage::models {
namespace {

constexpr char model_select[] =
    "SELECT m.id, m.owner_id, a.name, m.name, m.masses, m.springs, m.muscles, m.canonical_hash, "
    "m.created, m.retired, m.rating, m.deviation, m.volatility, m.matches, m.wins, m.draws, "
    "m.losses, m.placement_remaining, m.natural_direction, m.parent_id "
    "FROM models m JOIN accounts a ON a.id = m.owner_id ";

model_record read_model(const sql::row& q) {
  model_record m;
  m.id = q.int64(0);
  m.owner_id = q.int64(1);
  m.owner_name = q.text(2);
  m.name = q.text(3);
  m.masses = q.int32(4);
  m.springs = q.int32(5);
  m.muscles = q.int32(6);
  m.hash = q.text(7);
  m.created = q.text(8);
  m.retired = q.opt_text(9);
  m.rating = {q.real(10), q.real(11), q.real(12)};
  m.matches = q.int32(13);
  m.wins = q.int32(14);
  m.draws = q.int32(15);
  m.losses = q.int32(16);
  m.placement_remaining = q.int32(17);
  m.natural_direction = q.opt_int32(18);
  m.parent_id = q.opt_int64(19);
  return m;
}

}  // namespace

std::variant<model_record, upload_refusal> insert(sql::transaction& t, const new_model& m,
                                                  std::optional<upload_quota> quota,
                                                  rating_prior prior, utc_ms now) {
  if (const auto dup = by_hash(t, m.hash)) return upload_refusal{duplicate_model{*dup}};
  if (quota) {
    accounts::lock(t, m.owner_id);  // the count and the insert are one step
    // The oldest upload inside the window decides when the next one is allowed.
    const auto since = format_utc(now - quota->window);
    const auto r = t.run("SELECT count(*), min(created) FROM models WHERE owner_id = ? AND created > ?",
                         {m.owner_id, since})
                       .front();
    if (r.int32(0) >= quota->models) {
      const auto oldest = parse_utc(r.opt_text(1).value_or(since)).value_or(now);
      const auto wait = std::chrono::ceil<std::chrono::seconds>(oldest + quota->window - now);
      return upload_refusal{over_quota{std::max(std::chrono::seconds(1), wait)}};
    }
  }
  // The same creature uploaded at the same moment on another connection
  // (PostgreSQL) gets past the check above: the conflict makes it a duplicate
  // here too, where a failed statement would have ended the transaction.
  const auto inserted = t.run("INSERT INTO models(owner_id, name, xml, canonical_hash, masses, springs, "
                              "muscles, rating, deviation, volatility, placement_remaining, parent_id, created) "
                              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 0, 0, ?, ?) "
                              "ON CONFLICT(canonical_hash) DO NOTHING RETURNING id",
                              {m.owner_id, m.name, m.xml, m.hash, std::int64_t{m.masses},
                               std::int64_t{m.springs}, std::int64_t{m.muscles}, prior.rating,
                               prior.uncertainty, nullable(m.parent_id), format_utc(now)});
  if (inserted.empty()) {
    if (const auto dup = by_hash(t, m.hash)) return upload_refusal{duplicate_model{*dup}};
    throw sql::error(sql::error_kind::unique_violation, "the model's hash conflicted with a row that is gone");
  }
  return *find(t, inserted.front().int64(0));
}

std::optional<model_record> find(sql::transaction& t, row_id id) {
  const auto r = t.run(join(model_select, "WHERE m.id = ?"), {id});
  if (r.empty()) return std::nullopt;
  return read_model(r.front());
}

std::optional<std::string> xml(sql::transaction& t, row_id id) {
  const auto r = t.run("SELECT xml FROM models WHERE id = ?", {id});
  if (r.empty()) return std::nullopt;
  return r.front().text(0);
}

std::optional<row_id> by_hash(sql::transaction& t, const std::string& hash) {
  const auto r = t.run("SELECT id FROM models WHERE canonical_hash = ?", {hash});
  if (r.empty()) return std::nullopt;
  return r.front().int64(0);
}

std::vector<model_record> list(sql::transaction& t, int offset, int limit, std::optional<row_id> owner) {
  const auto r = owner ? t.run(join(model_select, "WHERE m.owner_id = ? ORDER BY m.id LIMIT ? OFFSET ?"),
                               {*owner, std::int64_t{limit}, std::int64_t{offset}})
                       : t.run(join(model_select, "ORDER BY m.id LIMIT ? OFFSET ?"),
                               {std::int64_t{limit}, std::int64_t{offset}});
  std::vector<model_record> out;
  out.reserve(r.rows.size());
  for (const auto& row : r.rows) out.push_back(read_model(row));
  return out;
}

int count(sql::transaction& t, std::optional<row_id> owner) {
  const auto r = owner ? t.run("SELECT count(*) FROM models WHERE owner_id = ?", {*owner})
                       : t.run("SELECT count(*) FROM models");
  return r.front().int32(0);
}

bool both_active(sql::transaction& t, row_id a, row_id b) {
  return t.run("SELECT count(*) FROM models WHERE id IN (?, ?) AND retired IS NULL", {a, b})
             .front()
             .int32(0) == 2;
}

bool set_retired(sql::transaction& t, row_id id, const std::string& now) {
  return t.run("UPDATE models SET retired = ?, placement_remaining = 0 WHERE id = ? AND retired IS NULL",
               {now, id})
             .changes > 0;
}

void set_natural_direction(sql::transaction& t, row_id id, int direction) {
  t.run("UPDATE models SET natural_direction = ? WHERE id = ?", {std::int64_t{direction}, id});
}

model_family family_of(sql::transaction& t, row_id model_id, int max_children) {
  model_family f;
  const auto parent = t.run("SELECT p.id, p.name FROM models m JOIN models p ON p.id = m.parent_id "
                            "WHERE m.id = ?",
                            {model_id});
  if (!parent.empty()) f.parent = model_link{parent.front().int64(0), parent.front().text(1)};
  for (const auto& row : t.run("SELECT id, name FROM models WHERE parent_id = ? ORDER BY id DESC LIMIT ?",
                               {model_id, std::int64_t{max_children}})
                             .rows) {
    f.children.push_back({row.int64(0), row.text(1)});
  }
  return f;
}

std::vector<ladder_row> ladder(sql::transaction& t) {
  const auto r = t.run(
      "SELECT m.id, m.name, m.owner_id, a.name, m.rating, m.deviation, m.volatility, "
      "m.matches, m.wins, m.draws, m.losses, m.stale_facts "
      "FROM models m JOIN accounts a ON a.id = m.owner_id WHERE m.retired IS NULL "
      "ORDER BY m.rating DESC, m.deviation ASC, m.id ASC");
  std::vector<ladder_row> out;
  out.reserve(r.rows.size());
  for (const auto& q : r.rows) {
    ladder_row row;
    row.model_id = q.int64(0);
    row.name = q.text(1);
    row.owner_id = q.int64(2);
    row.owner_name = q.text(3);
    row.rating = {q.real(4), q.real(5), q.real(6)};
    row.matches = q.int32(7);
    row.wins = q.int32(8);
    row.draws = q.int32(9);
    row.losses = q.int32(10);
    row.stale_facts = q.int32(11);
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<ladder_model> active(sql::transaction& t) {
  std::vector<ladder_model> out;
  for (const auto& q : t.run("SELECT m.id, m.name, m.owner_id, a.name, m.rating, m.deviation FROM models m "
                             "JOIN accounts a ON a.id = m.owner_id WHERE m.retired IS NULL ORDER BY m.id")
                           .rows) {
    out.push_back({q.int64(0), q.text(1), q.int64(2), q.text(3), q.real(4), q.real(5)});
  }
  return out;
}

void write_fit(sql::transaction& t, std::span<const model_fit> models) {
  // One statement per chunk rather than per model: a refit writes every
  // model, and on a fleet each statement is a round trip to the database.
  // The casts type the VALUES for PostgreSQL; SQLite reads them as affinities.
  constexpr std::size_t chunk = 500;  // 8 parameters each, well inside both engines' limits
  constexpr std::string_view row = "(CAST(? AS BIGINT), CAST(? AS DOUBLE PRECISION), CAST(? AS DOUBLE PRECISION), "
                                   "CAST(? AS BIGINT), CAST(? AS BIGINT), CAST(? AS BIGINT), CAST(? AS BIGINT), "
                                   "CAST(? AS BIGINT))";
  for (std::size_t from = 0; from < models.size(); from += chunk) {
    const auto part = models.subspan(from, std::min(chunk, models.size() - from));
    std::string statement = "WITH v(id, rating, deviation, matches, wins, draws, losses, stale_facts) AS (VALUES ";
    std::vector<sql::value> params;
    params.reserve(part.size() * 8);
    for (std::size_t i = 0; i < part.size(); ++i) {
      const auto& m = part[i];
      if (i > 0) statement += ", ";
      statement += row;
      params.insert(params.end(), {m.id, m.rating, m.uncertainty, std::int64_t{m.facts}, std::int64_t{m.wins},
                                   std::int64_t{m.draws}, std::int64_t{m.losses}, std::int64_t{m.stale_facts}});
    }
    statement +=
        ") UPDATE models SET rating = v.rating, deviation = v.deviation, matches = v.matches, wins = v.wins, "
        "draws = v.draws, losses = v.losses, stale_facts = v.stale_facts FROM v WHERE models.id = v.id";
    t.run(statement, params);
  }
}

}  // namespace soda::server::storage::models
