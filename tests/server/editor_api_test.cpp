// The editor's and the breeders' routes (issues 14 and 15) on the real server
// over loopback HTTP: POST /api/models/validate, POST /api/preview, uploads
// with a parent and GET /api/models/{id}'s family, GET /api/ladder?q=, and
// POST /api/evaluate. Previews and evaluations are checked against run_bout
// played here directly: the same trajectory hash, bit for bit.
#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "server_fixture.hpp"
#include "soda/bout.hpp"
#include "soda/model_xml.hpp"
#include "soda/replay.hpp"

namespace {

using namespace soda::test;

std::string xml_of(const std::string& name) { return read_text(project_model_path(name)); }

soda::model model_of(const std::string& name) { return soda::load_model(xml_of(name)).value(); }

void expect_editor_error(const http_result& r, unsigned status, const std::string& code,
                  const std::string& where = {}) {
  EXPECT_EQ(r.status, status) << r.body;
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["error"]["code"], code) << r.body;
  EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
  if (!where.empty()) {
    EXPECT_EQ(j["error"]["where"], where) << r.body;
  }
}

soda::replay decoded(const http_result& r) {
  const std::vector<std::uint8_t> bytes(r.body.begin(), r.body.end());
  auto rp = soda::decode_replay(bytes);
  EXPECT_TRUE(rp.has_value()) << (rp ? "" : rp.error().to_string());
  return rp ? *rp : soda::replay{};
}

soda::bout_settings settings(soda::ruleset rules, int seconds, soda::direction left,
                             soda::direction right) {
  soda::bout_settings s;
  s.rules = rules;
  s.seconds = seconds;
  s.left = left;
  s.right = right;
  return s;
}

// The previewed (left) model's centroid x after the last frame less frame 0's.
double left_walk(const soda::replay& rp) {
  auto centroid = [&](int f) {
    const auto v = rp.at(f);
    double sum = 0;
    for (double x : v.left.x) sum += x;
    return sum / static_cast<double>(v.left.x.size());
  };
  return centroid(rp.header.frames) - centroid(0);
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

struct EditorApiTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;

  soda::server::config config() {
    auto c = test_config(dir.path() / "editor.db");
    c.ladder = false;
    c.ladder_settings.placement_matches = 0;
    return c;
  }
  void start(soda::server::config c) {
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
  }
  void start() { start(config()); }
  http_result post_xml(const std::string& target, const std::string& body, header_map h = {}) {
    h["Content-Type"] = "application/xml";
    return http_post(port, target, body, h);
  }
  int upload_id(const std::string& token, const std::string& xml, const std::string& target = "/api/models") {
    auto h = bearer(token);
    h["Content-Type"] = "application/xml";
    const auto r = http_post(port, target, xml, h);
    EXPECT_EQ(r.status, 201u) << r.body;
    return r.json()["id"].get<int>();
  }
};

// ---- POST /api/models/validate

TEST_F(EditorApiTest, ValidateGivesCountsHashAndDuplicateOrTheLoadersLocatedError) {
  start();
  const auto m = model_of("inchworm");
  auto r = post_xml("/api/models/validate", xml_of("inchworm"));
  ASSERT_EQ(r.status, 200u) << r.body;
  auto j = r.json();
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["name"], m.name);
  EXPECT_EQ(j["masses"], m.masses.size());
  EXPECT_EQ(j["springs"], m.springs.size());
  EXPECT_EQ(j["muscles"], m.muscles.size());
  EXPECT_EQ(j["hash"].get<std::string>().size(), 32u);
  EXPECT_TRUE(j["duplicate_of"].is_null());

  const auto token = register_account(port, "vera");
  const int id = upload_id(token, xml_of("inchworm"));
  EXPECT_EQ(post_xml("/api/models/validate", xml_of("inchworm")).json()["duplicate_of"], id);

  std::string broken = xml_of("inchworm");
  const auto at = broken.find("refid=\"Mass#5\"");
  ASSERT_NE(at, std::string::npos);
  broken.replace(at, 14, "refid=\"Mass#999\"");
  r = post_xml("/api/models/validate", broken);
  ASSERT_EQ(r.status, 200u) << r.body;
  j = r.json();
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["error"]["code"], "invalid_model");
  const auto expected = soda::load_model(broken).error();
  EXPECT_EQ(j["error"]["where"], expected.where);
  EXPECT_EQ(j["error"]["message"], expected.to_string());

  expect_editor_error(post_xml("/api/models/validate", ""), 400, "bad_parameter", "body");
  expect_editor_error(post_xml("/api/models/validate", "<model>\xff</model>"), 400, "bad_parameter", "body");
  expect_editor_error(post_xml("/api/models/validate", std::string((1 << 20) + 1, ' ')), 413, "payload_too_large");
}

TEST_F(EditorApiTest, ValidateIsRateLimitedPerAddress) {
  auto c = config();
  c.costly_per_minute = 2;
  start(std::move(c));
  EXPECT_EQ(post_xml("/api/models/validate", xml_of("inchworm")).status, 200u);
  EXPECT_EQ(post_xml("/api/models/validate", xml_of("inchworm")).status, 200u);
  const auto r = post_xml("/api/models/validate", xml_of("inchworm"));
  expect_editor_error(r, 429, "rate_limited");
  EXPECT_FALSE(r.header("retry-after").empty());
}

// ---- POST /api/preview

TEST_F(EditorApiTest, SoloPreviewIsTheReplayOfTheModelAgainstNobody) {
  start();
  const auto m = model_of("inchworm");
  const auto r = post_xml("/api/preview?seconds=4", xml_of("inchworm"));
  EXPECT_EQ(r.header("cache-control"), "no-store");
  ASSERT_EQ(r.status, 200u) << r.body;
  EXPECT_EQ(r.header("content-type"), "application/vnd.sodasumo.replay");
  const auto rp = decoded(r);
  EXPECT_EQ(rp.header.ruleset, "arena");
  EXPECT_EQ(rp.header.seconds, 4);
  EXPECT_EQ(rp.header.left.masses, static_cast<int>(m.masses.size()));
  EXPECT_EQ(rp.header.right.masses, 0);  // nobody: the model walks alone
  EXPECT_FALSE(rp.header.left.flipped());  // as saved by default when alone
  EXPECT_FALSE(rp.header.right.flipped());
  EXPECT_EQ(rp.header.right.name, "");
  const auto direct = soda::run_bout(m, soda::model{},
                                     settings(soda::ruleset::arena, 4, soda::direction::as_saved,
                                              soda::direction::as_saved));
  EXPECT_EQ(rp.result.trajectory_hash, direct.trajectory_hash);
  EXPECT_EQ(r.header("x-soda-natural-direction"), soda::natural_direction(m) > 0 ? "right" : "left");
  EXPECT_NEAR(std::stod(r.header("x-soda-distance")), left_walk(rp), 2 * soda::replay_max_error);
}

TEST_F(EditorApiTest, PreviewAgainstAStoredModelMatchesRunBoutAndItsDistanceIsTheSoloOne) {
  start();
  const auto token = register_account(port, "otto");
  const int subject = upload_id(token, xml_of("pocket_tripod"));
  const int opponent = upload_id(token, xml_of("inchworm"));
  const auto target = "/api/preview?model=" + std::to_string(subject) +
                      "&opponent=" + std::to_string(opponent) + "&ruleset=classic&seconds=3";
  const auto r = http_post(port, target, "");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto rp = decoded(r);
  EXPECT_EQ(rp.header.ruleset, "classic");
  EXPECT_EQ(rp.header.right.masses, static_cast<int>(model_of("inchworm").masses.size()));
  const auto direct = soda::run_bout(model_of("pocket_tripod"), model_of("inchworm"),
                                     settings(soda::ruleset::classic, 3, soda::direction::automatic,
                                              soda::direction::automatic));
  EXPECT_EQ(rp.result.trajectory_hash, direct.trajectory_hash);
  EXPECT_EQ(rp.result.score, direct.score);

  // With an opponent the distance comes from a solo run of its own; alone,
  // from the preview itself: the two agree exactly.
  const auto alone = post_xml("/api/preview?ruleset=classic&seconds=3", xml_of("pocket_tripod"));
  ASSERT_EQ(alone.status, 200u) << alone.body;
  EXPECT_EQ(alone.header("x-soda-distance"), r.header("x-soda-distance"));
  EXPECT_EQ(alone.header("x-soda-natural-direction"), r.header("x-soda-natural-direction"));

  // Directions as POST /api/bouts takes them.
  const auto mirrored = http_post(port, target + "&left=mirrored&right=as-saved", "");
  ASSERT_EQ(mirrored.status, 200u) << mirrored.body;
  const auto rm = decoded(mirrored);
  EXPECT_TRUE(rm.header.left.mirrored);
  EXPECT_FALSE(rm.header.right.flipped());
}

TEST_F(EditorApiTest, PreviewRefusesBadParametersUnknownModelsAndInvalidFiles) {
  auto c = config();
  c.previews_per_minute = 100;  // more refusals than the default allows an address
  start(std::move(c));
  const auto token = register_account(port, "pia");
  const int id = upload_id(token, xml_of("inchworm"));
  const auto good = xml_of("inchworm");
  expect_editor_error(post_xml("/api/preview?seconds=0", good), 400, "bad_parameter", "seconds");
  expect_editor_error(post_xml("/api/preview?seconds=21", good), 400, "bad_parameter", "seconds");
  expect_editor_error(post_xml("/api/preview?seconds=ten", good), 400, "bad_parameter", "seconds");
  expect_editor_error(post_xml("/api/preview?ruleset=judo", good), 400, "bad_parameter", "ruleset");
  expect_editor_error(post_xml("/api/preview?left=sideways", good), 400, "bad_parameter", "left");
  expect_editor_error(post_xml("/api/preview?model=" + std::to_string(id), good), 400, "bad_parameter", "body");
  expect_editor_error(post_xml("/api/preview", ""), 400, "bad_parameter", "body");
  expect_editor_error(post_xml("/api/preview?model=abc", ""), 400, "bad_parameter", "model");
  expect_editor_error(post_xml("/api/preview?model=999", ""), 404, "not_found", "model");
  expect_editor_error(post_xml("/api/preview?opponent=999", good), 404, "not_found", "opponent");
  expect_editor_error(post_xml("/api/preview", std::string((1 << 20) + 1, ' ')), 413, "payload_too_large");
  std::string broken = good;
  broken.replace(broken.find("refid=\"Mass#5\""), 14, "refid=\"Mass#999\"");
  const auto bad = post_xml("/api/preview", broken);
  expect_editor_error(bad, 422, "invalid_model", soda::load_model(broken).error().where);
  expect_editor_error(post_xml("/api/preview", good, bearer("sst_wrong")), 401, "unauthorized");
}

TEST_F(EditorApiTest, PreviewsAreLimitedPerAddressWithoutATokenAndPerAccountWithOne) {
  auto c = config();
  c.previews_per_minute = 2;
  c.account_previews_per_minute = 3;
  start(std::move(c));
  const auto xml = xml_of("pocket_tripod");
  EXPECT_EQ(post_xml("/api/preview?seconds=1", xml).status, 200u);
  EXPECT_EQ(post_xml("/api/preview?seconds=1", xml).status, 200u);
  const auto anonymous = post_xml("/api/preview?seconds=1", xml);
  expect_editor_error(anonymous, 429, "rate_limited");
  EXPECT_FALSE(anonymous.header("retry-after").empty());
  // The address is out of anonymous previews; an account has its own.
  const auto token = register_account(port, "quinn");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(post_xml("/api/preview?seconds=1", xml, bearer(token)).status, 200u) << i;
  }
  const auto account = post_xml("/api/preview?seconds=1", xml, bearer(token));
  expect_editor_error(account, 429, "rate_limited");
  EXPECT_NE(account.json()["error"]["message"].get<std::string>().find("account"), std::string::npos);
  EXPECT_FALSE(account.header("retry-after").empty());
  // Another account is not affected.
  EXPECT_EQ(post_xml("/api/preview?seconds=1", xml, bearer(register_account(port, "rosa"))).status, 200u);
}

TEST_F(EditorApiTest, PreviewsBeyondTheQueueAreBusyAndQueuedOnesAreAnsweredStoppingOnStop) {
  auto c = config();
  // No preview thread: a job stays queued until the stop, whatever the
  // machine's speed (with one thread a quiet machine finished the first
  // preview before the stop and the test saw no `stopping`).
  c.preview_workers = 0;
  c.preview_queue = 1;
  start(std::move(c));
  const auto token = register_account(port, "sam");
  const int big = upload_id(token, xml_of("bulldozer"));
  const auto target = "/api/preview?model=" + std::to_string(big) + "&seconds=2";
  // Whichever arrives first takes the queue's only place and the other three
  // are refused at once; once they are in, the stop answers the queued one.
  std::vector<std::future<http_result>> sent;
  for (int i = 0; i < 4; ++i) {
    sent.push_back(std::async(std::launch::async, [&] { return http_post(port, target, ""); }));
  }
  const auto ready = [&] {
    int n = 0;
    for (auto& f : sent) n += f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    return n;
  };
  ASSERT_TRUE(wait_for([&] { return ready() >= 3; }, 30));
  server->stop();
  ASSERT_TRUE(wait_for([&] { return ready() == 4; }, 30));
  std::map<std::string, int> codes;
  for (auto& f : sent) {
    const auto r = f.get();
    EXPECT_EQ(r.status, 503u) << r.body;
    EXPECT_FALSE(r.header("retry-after").empty());
    ++codes[r.status == 503 ? r.json()["error"]["code"].get<std::string>() : std::to_string(r.status)];
  }
  EXPECT_EQ(codes["busy"], 3);
  EXPECT_EQ(codes["stopping"], 1);
}

// ---- parents, families and the ladder's search

TEST_F(EditorApiTest, UploadRecordsItsParentAndTheModelShowsItsFamily) {
  start();
  const auto token = register_account(port, "tess");
  const int parent = upload_id(token, xml_of("inchworm"));
  const int child = upload_id(token, xml_of("pocket_tripod"), "/api/models?parent=" + std::to_string(parent));
  const int grandchild =
      upload_id(token, xml_of("tumbling_cube"), "/api/models?name=cube&parent=" + std::to_string(child));
  const int second = upload_id(token, xml_of("hoop_roller"), "/api/models?parent=" + std::to_string(parent));

  auto p = http_get(port, "/api/models/" + std::to_string(parent)).json();
  EXPECT_TRUE(p["parent_id"].is_null());
  EXPECT_TRUE(p["family"]["parent"].is_null());
  ASSERT_EQ(p["family"]["children"].size(), 2u);
  EXPECT_EQ(p["family"]["children"][0]["id"], second);  // newest first
  EXPECT_EQ(p["family"]["children"][1]["id"], child);
  auto c = http_get(port, "/api/models/" + std::to_string(child)).json();
  EXPECT_EQ(c["parent_id"], parent);
  EXPECT_EQ(c["family"]["parent"]["id"], parent);
  EXPECT_EQ(c["family"]["parent"]["name"], p["name"]);
  ASSERT_EQ(c["family"]["children"].size(), 1u);
  EXPECT_EQ(c["family"]["children"][0]["name"], "cube");
  EXPECT_EQ(http_get(port, "/api/models?owner=tess").json()["models"][2]["parent_id"], child);
  EXPECT_EQ(grandchild, c["family"]["children"][0]["id"]);

  auto h = bearer(token);
  expect_editor_error(http_post(port, "/api/models?parent=abc", xml_of("jelly_blob"), h), 400, "bad_parameter",
               "parent");
  expect_editor_error(http_post(port, "/api/models?parent=999", xml_of("jelly_blob"), h), 404, "not_found",
               "parent");
}

TEST_F(EditorApiTest, LadderSearchFiltersByNameOrOwnerIgnoringCase) {
  start();
  const auto ulla = register_account(port, "ulla");
  const auto vik = register_account(port, "Viktor");
  upload_id(ulla, xml_of("inchworm"), "/api/models?name=Alpha%20Worm");
  upload_id(ulla, xml_of("pocket_tripod"), "/api/models?name=beta");
  upload_id(vik, xml_of("tumbling_cube"), "/api/models?name=gamma");
  // Each upload refits the ladder a moment later, so a rank is only comparable
  // with one of the same generation (the same snapshot of the ladder).
  nlohmann::json all, q;
  ASSERT_TRUE(wait_for(
      [&] {
        all = http_get(port, "/api/ladder").json();
        q = http_get(port, "/api/ladder?q=ALPHA").json();
        return all["generation"] == q["generation"];
      },
      10));
  ASSERT_EQ(all["total"], 3);
  EXPECT_EQ(q["total"], 1);
  ASSERT_EQ(q["ladder"].size(), 1u);
  EXPECT_EQ(q["ladder"][0]["model"]["name"], "Alpha Worm");
  for (const auto& e : all["ladder"]) {
    if (e["model"]["name"] == "Alpha Worm") {
      EXPECT_EQ(q["ladder"][0]["rank"], e["rank"]) << all.dump() << "\n" << q.dump();  // on the whole ladder
    }
  }
  q = http_get(port, "/api/ladder?q=viktor").json();
  EXPECT_EQ(q["total"], 1);
  EXPECT_EQ(q["ladder"][0]["model"]["owner"]["name"], "Viktor");
  q = http_get(port, "/api/ladder?q=a&limit=1&offset=1").json();  // every name or owner has an "a"
  EXPECT_EQ(q["total"], 3);
  EXPECT_EQ(q["ladder"].size(), 1u);
  EXPECT_EQ(http_get(port, "/api/ladder?q=nobody").json()["total"], 0);
  expect_editor_error(http_get(port, "/api/ladder?q=" + std::string(65, 'x')), 400, "bad_parameter", "q");
}

// ---- POST /api/evaluate

TEST_F(EditorApiTest, EvaluatePlaysEachCandidateAgainstEachOpponentOnBothSides) {
  start();
  const auto token = register_account(port, "wren");
  const int a = upload_id(token, xml_of("inchworm"));
  const int b = upload_id(token, xml_of("tumbling_cube"));
  const nlohmann::json body{{"candidates", {xml_of("pocket_tripod"), xml_of("stilt_strider")}},
                            {"opponents", {a, b}},
                            {"ruleset", "classic"},
                            {"seconds", 2}};
  const auto r = http_post(port, "/api/evaluate", body.dump(), bearer(token));
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto j = r.json();
  ASSERT_EQ(j["results"].size(), 2u);
  ASSERT_EQ(j["points"].size(), 2u);
  const std::vector<std::string> candidates{"pocket_tripod", "stilt_strider"};
  const std::vector<std::string> opponents{"inchworm", "tumbling_cube"};
  const auto auto_dir = soda::direction::automatic;
  for (std::size_t c = 0; c < 2; ++c) {
    const auto& res = j["results"][c];
    EXPECT_EQ(res["candidate"], c);
    EXPECT_EQ(res["hash"].get<std::string>().size(), 32u);
    ASSERT_EQ(res["opponents"].size(), 2u);
    int total = 0;
    for (std::size_t o = 0; o < 2; ++o) {
      const auto& per = res["opponents"][o];
      EXPECT_EQ(per["id"], o == 0 ? a : b);
      const auto leg1 = soda::run_bout(model_of(candidates[c]), model_of(opponents[o]),
                                       settings(soda::ruleset::classic, 2, auto_dir, auto_dir));
      const auto leg2 = soda::run_bout(model_of(opponents[o]), model_of(candidates[c]),
                                       settings(soda::ruleset::classic, 2, auto_dir, auto_dir));
      ASSERT_EQ(per["bouts"].size(), 2u);
      EXPECT_EQ(per["bouts"][0]["side"], "left");
      EXPECT_EQ(per["bouts"][0]["score"], leg1.score);
      EXPECT_EQ(per["bouts"][0]["winner"], std::string(to_string(leg1.result)));
      EXPECT_EQ(per["bouts"][0]["trajectory_hash"], hex(leg1.trajectory_hash));
      EXPECT_EQ(per["bouts"][1]["side"], "right");
      EXPECT_EQ(per["bouts"][1]["trajectory_hash"], hex(leg2.trajectory_hash));
      EXPECT_EQ(per["points"], leg1.score - leg2.score);
      total += leg1.score - leg2.score;
    }
    EXPECT_EQ(j["points"][c], total);
  }
}

TEST_F(EditorApiTest, EvaluateRefusesWhatItCannotPlayAndIsLimitedPerAccount) {
  auto c = config();
  c.evaluations_per_hour = 2;
  start(std::move(c));
  const auto token = register_account(port, "xena");
  const int a = upload_id(token, xml_of("inchworm"));
  const auto h = bearer(token);
  const auto good = xml_of("pocket_tripod");
  auto post = [&](const nlohmann::json& body, const header_map& headers) {
    return http_post(port, "/api/evaluate", body.dump(), headers);
  };
  const nlohmann::json ok{{"candidates", {good}}, {"opponents", {a}}, {"seconds", 1}};
  expect_editor_error(post(ok, {}), 401, "unauthorized");
  expect_editor_error(http_post(port, "/api/evaluate", "not json", h), 400, "bad_request");
  expect_editor_error(post({{"candidates", nlohmann::json::array()}, {"opponents", {a}}}, h), 400, "bad_parameter",
               "candidates");
  expect_editor_error(post({{"candidates", std::vector<std::string>(17, good)}, {"opponents", {a}}}, h), 400,
               "bad_parameter", "candidates");
  expect_editor_error(post({{"candidates", {good, 5}}, {"opponents", {a}}}, h), 400, "bad_parameter",
               "candidates[1]");
  expect_editor_error(post({{"candidates", {good}}, {"opponents", std::vector<int>(17, a)}}, h), 400,
               "bad_parameter", "opponents");
  expect_editor_error(post({{"candidates", {good}}, {"opponents", {a, "x"}}}, h), 400, "bad_parameter", "opponents[1]");
  expect_editor_error(post({{"candidates", {good}}, {"opponents", {a}}, {"seconds", 61}}, h), 400, "bad_parameter",
               "seconds");
  expect_editor_error(post({{"candidates", {good}}, {"opponents", {a}}, {"ruleset", "judo"}}, h), 400,
               "bad_parameter", "ruleset");
  expect_editor_error(post({{"candidates", {good}}, {"opponents", {a, 999}}}, h), 404, "not_found", "opponents[1]");
  std::string broken = good;
  broken.replace(broken.find("refid=\"Mass#1\""), 14, "refid=\"Mass#999\"");
  const auto where = soda::load_model(broken).error().where;
  expect_editor_error(post({{"candidates", {good, broken}}, {"opponents", {a}}}, h), 422, "invalid_model",
               "candidates[1]: " + where);
  // Only evaluations that are played count against the account's budget.
  EXPECT_EQ(post(ok, h).status, 200u);
  EXPECT_EQ(post(ok, h).status, 200u);
  const auto over = post(ok, h);
  expect_editor_error(over, 429, "rate_limited");
  EXPECT_FALSE(over.header("retry-after").empty());
  // A body past the server's limit is refused before it is read.
  expect_editor_error(http_post(port, "/api/evaluate", std::string((1 << 20) + 1, ' '), h), 413,
               "payload_too_large");
}

TEST_F(EditorApiTest, AnEvaluationWithNoRoomInItsQueueIsBusy) {
  auto c = config();
  c.evaluate_queue = 0;  // every playable evaluation finds the queue full
  start(std::move(c));
  const auto token = register_account(port, "yuri");
  const int a = upload_id(token, xml_of("inchworm"));
  const auto r = http_post(port, "/api/evaluate",
                           nlohmann::json{{"candidates", {xml_of("pocket_tripod")}}, {"opponents", {a}}, {"seconds", 1}}
                               .dump(),
                           bearer(token));
  expect_editor_error(r, 503, "busy");
  EXPECT_FALSE(r.header("retry-after").empty());
}

}  // namespace
