// What the storage tests share: a real SQLite file in a temporary folder,
// rows shaped like the ones the upload handler and the workers write, and
// `test_store`, the units of work the server runs (each one transaction on
// the real database, through the real table modules, ladder/ and leagues/),
// under short names so a test reads as a sequence of them.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "ladder/ladder_settings.hpp"
#include "ladder/match_completion.hpp"
#include "leagues/season_machine.hpp"
#include "server_fixture.hpp"
#include "storage/accounts.hpp"
#include "storage/bouts.hpp"
#include "storage/database.hpp"
#include "storage/leagues.hpp"
#include "storage/models.hpp"
#include "storage/pairings.hpp"
#include "utc_time.hpp"

namespace soda::test {

struct test_store {
  std::unique_ptr<server::storage::database> db;
  server::ladder::ladder_settings settings;
  std::string holder = "test-node/1/00000000";

  explicit test_store(const std::string& path, server::ladder::ladder_settings s = {})
      : db(server::storage::database::open(test_database(path), server::storage::embedded_migrations(),
                                           {4})),
        settings(s) {}

  auto create_account(const std::string& name, const std::string& hash) {
    return db->write(server::storage::accounts::create, name, hash);
  }
  auto account_by_token(const std::string& hash) { return db->read(server::storage::accounts::by_token, hash); }
  auto account_by_name(const std::string& name) { return db->read(server::storage::accounts::by_name, name); }
  auto insert_model(const server::storage::new_model& m, std::optional<server::storage::upload_quota> q) {
    return db->write(server::storage::models::insert, m, q, settings.prior(), server::utc_now());
  }
  auto model(server::storage::row_id id) { return db->read(server::storage::models::find, id); }
  auto bout(server::storage::row_id id) { return db->read(server::storage::bouts::find, id); }
  auto ladder() {
    auto rows = db->read(server::storage::models::ladder);
    for (auto& r : rows) r.provisional = r.matches < settings.placement_matches;
    return rows;
  }
  // This fixture plays as one worker, `holder`, with leases far from ending.
  auto claim_next_bout(bool live_ok = true) {
    return db->write([&](server::storage::sql::transaction& t) {
      return server::storage::bouts::claim_next(t, live_ok, {holder, "9999-12-31T00:00:00.000Z"},
                                                server::utc_now_text());
    });
  }
  auto enqueue_bout(const server::storage::bout_spec& spec, int priority) {
    return db->write(server::storage::bouts::insert, server::storage::new_bout{spec, priority},
                     server::utc_now_text());
  }
  auto finish_bout(server::storage::row_id id, const server::storage::stored_result& r, const std::string& e) {
    return server::ladder::finish_bout(*db, id, holder, r, e);
  }
  auto fail_bout(server::storage::row_id id, const std::string& error) {
    return server::ladder::fail_bout(*db, id, holder, error, settings.max_attempts);
  }
  auto book_pairing(server::storage::row_id a, server::storage::row_id b, bool locating, const std::string& e) {
    return server::ladder::book_pairing(*db, settings, a, b, locating, e);
  }
  auto retire_model(server::storage::row_id id) { return server::ladder::retire_model(*db, id); }
  int requeue_running() { return db->write(server::storage::bouts::requeue_abandoned, std::nullopt); }
  int queue_depth() { return db->read(server::storage::bouts::queue_depth); }
  auto matches_of(server::storage::row_id id, int limit) {
    return db->read(server::storage::pairings::matches_of, id, limit);
  }
  auto rating_history(server::storage::row_id id) { return db->read(server::storage::pairings::rating_history, id); }
  int unlinked_matches() { return db->read(server::storage::pairings::unlinked_matches); }
  auto repeat_disagreements() { return db->read(server::storage::pairings::repeat_disagreements); }
  server::storage::ladder_state load_ladder() {
    return db->read([&](server::storage::sql::transaction& t) {
      server::storage::ladder_state s;
      s.models = server::storage::models::active(t);
      s.facts = server::storage::pairings::active_facts(t, settings.ruleset, settings.seconds);
      s.pairings = server::storage::pairings::active_pairings(t, settings.ruleset, settings.seconds);
      return s;
    });
  }
};

struct store_fixture : ::testing::Test {
  temp_dir dir;
  std::string db = (dir.path() / "test.db").string();

  static server::storage::new_model fake_model(server::storage::row_id owner, int n) {
    return {owner, "m" + std::to_string(n), "<xml/>", "hash" + std::to_string(n), 3, 2, 1};
  }
  static server::storage::stored_result result(int score) {
    server::storage::stored_result r;
    r.score = score;
    r.winner = score > 0 ? soda::winner::left : score < 0 ? soda::winner::right : soda::winner::draw;
    r.frames = 501;
    r.trajectory_hash = "0123456789abcdef";
    return r;
  }
};

}  // namespace soda::test
