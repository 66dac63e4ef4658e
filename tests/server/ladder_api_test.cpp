// The ladder of issue 13 on the real server: a small ladder plays its round
// robin exactly once and goes idle, and the REST views of it
// (/work/LADDER_CONTRACT.md, docs/openapi.yaml) have the contracted shapes.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "server_fixture.hpp"
#include "storage/bouts.hpp"

namespace {

using namespace soda::test;

int ladder_bouts(soda::server::app& app) {
  int n = 0;
  for (const auto& b : app.database().read(soda::server::storage::bouts::list, std::nullopt, 0, 10000)) {
    if (b.spec.kind == soda::server::storage::bout_kind::ladder ||
        b.spec.kind == soda::server::storage::bout_kind::placement) {
      ++n;
    }
  }
  return n;
}

TEST(LadderApi, ASmallLadderPlaysEachPairingOnceThenGoesIdle) {
  temp_dir dir;
  auto c = test_config(dir.path() / "ladder.db");
  c.ladder_settings.seconds = 1;
  running_server srv(std::move(c));
  const auto port = srv.port();
  const auto token = register_account(port, "alice");
  for (const auto* name : {"inchworm", "caterpillar", "box_trotter", "big_wheel", "bulldozer"}) {
    ASSERT_EQ(upload(port, token, read_text(project_model_path(name))).status, 201u) << name;
  }
  ASSERT_TRUE(wait_for([&] { return http_get(port, "/api/ladder/progress").json()["state"] == "idle"; },
                       120))
      << http_get(port, "/api/ladder/progress").body;
  const auto progress = http_get(port, "/api/ladder/progress").json();
  EXPECT_EQ(progress["active_models"], 5);
  EXPECT_EQ(progress["pairings_possible"], 10);
  EXPECT_EQ(progress["pairings_played"], 10);
  EXPECT_EQ(progress["pairings_failed"], 0);
  EXPECT_EQ(progress["pairings_wanted"], 0);
  EXPECT_EQ(progress["round_robin_limit"], 64);
  EXPECT_EQ(progress["seconds"], 1);
  EXPECT_EQ(progress["ruleset"], "arena");
  EXPECT_TRUE(progress["engine_version"].is_string());
  EXPECT_EQ(ladder_bouts(srv.app()), 20);
  // And no more, however long it waits.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  EXPECT_EQ(ladder_bouts(srv.app()), 20);
  EXPECT_EQ(srv.app().database().read(soda::server::storage::bouts::queue_depth), 0);

  const auto ladder = http_get(port, "/api/ladder").json();
  EXPECT_EQ(ladder["total"], 5);
  EXPECT_EQ(ladder["progress"]["state"], "idle");
  for (const auto& e : ladder["ladder"]) {
    EXPECT_EQ(e["facts"], 4);
    EXPECT_EQ(e["wins"].get<int>() + e["draws"].get<int>() + e["losses"].get<int>(), 4);
    EXPECT_EQ(e["stale_facts"], 0);
    EXPECT_FALSE(e["provisional"].get<bool>());
    EXPECT_GT(e["uncertainty"].get<double>(), 0);
    EXPECT_LT(e["uncertainty"].get<double>(), 400);
  }

  const auto matrix = http_get(port, "/api/ladder/matrix?top=5").json();
  ASSERT_EQ(matrix["models"].size(), 5u);
  ASSERT_EQ(matrix["cells"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(matrix["models"][i]["id"], ladder["ladder"][i]["model"]["id"]);
    for (std::size_t j = 0; j < 5; ++j) {
      const auto& cell = matrix["cells"][i][j];
      if (i == j) {
        EXPECT_TRUE(cell.is_null());
        continue;
      }
      ASSERT_TRUE(cell.is_object());
      EXPECT_EQ(cell["outcome"].get<double>(), 1 - matrix["cells"][j][i]["outcome"].get<double>());
      EXPECT_EQ(cell["points"].get<int>(), -matrix["cells"][j][i]["points"].get<int>());
      EXPECT_NEAR(cell["expected"].get<double>() + matrix["cells"][j][i]["expected"].get<double>(), 1, 1e-9);
    }
  }
  EXPECT_EQ(http_get(port, "/api/ladder/matrix").json()["models"].size(), 5u);  // top 16 of 5
  EXPECT_EQ(http_get(port, "/api/ladder/matrix?top=1").status, 400u);
  EXPECT_EQ(http_get(port, "/api/ladder/matrix?top=65").status, 400u);
  EXPECT_EQ(http_get(port, "/api/ladder/matrix?top=x").json()["error"]["where"], "top");

  const auto id = ladder["ladder"][0]["model"]["id"].get<int>();
  const auto facts = http_get(port, "/api/models/" + std::to_string(id) + "/facts").json();
  EXPECT_EQ(facts["model"]["id"], id);
  ASSERT_EQ(facts["facts"].size(), 4u);
  for (const auto& f : facts["facts"]) {
    ASSERT_EQ(f["legs"].size(), 2u);
    EXPECT_NE(f["legs"][0]["side"], f["legs"][1]["side"]);  // sides swapped
    EXPECT_EQ(f["points"].get<int>(), f["legs"][0]["score"].get<int>() + f["legs"][1]["score"].get<int>());
    const int points = f["points"].get<int>();
    EXPECT_EQ(f["outcome"], points > 0 ? "win" : points < 0 ? "loss" : "draw");
    const double score = points > 0 ? 1 : points < 0 ? 0 : 0.5;
    EXPECT_NEAR(f["surprise"].get<double>(), score - f["expected"].get<double>(), 1e-12);
    EXPECT_FALSE(f["stale"].get<bool>());
    // The legs are the real bouts.
    const auto bout = http_get(port, "/api/bouts/" + std::to_string(f["legs"][0]["bout"].get<int>())).json();
    EXPECT_EQ(bout["match"], f["match"]);
    const auto side = f["legs"][0]["side"].get<std::string>();
    EXPECT_EQ(bout[side]["id"], id);
    EXPECT_EQ(f["legs"][0]["score"].get<int>(),
              side == "left" ? bout["result"]["score"].get<int>() : -bout["result"]["score"].get<int>());
  }
  EXPECT_EQ(facts["history"].size(), 4u);
  EXPECT_LE(facts["best_wins"].size(), 5u);
  for (const auto& w : facts["best_wins"]) EXPECT_EQ(w["outcome"], "win");
  for (const auto& l : facts["worst_losses"]) EXPECT_EQ(l["outcome"], "loss");
  EXPECT_EQ(http_get(port, "/api/models/9999/facts").status, 404u);

  // Retiring one leaves four models with every pairing played: still idle.
  const auto admin_free = http_post(port, "/api/models/" + std::to_string(id) + "/retire", "", bearer(token));
  EXPECT_EQ(admin_free.status, 200u);
  ASSERT_TRUE(wait_for([&] {
    const auto p = http_get(port, "/api/ladder/progress").json();
    return p["active_models"] == 4 && p["state"] == "idle";
  }, 10));
  EXPECT_EQ(ladder_bouts(srv.app()), 20);
}

}  // namespace
