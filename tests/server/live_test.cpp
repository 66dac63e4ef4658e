// Live bouts and the TV over real WebSockets against the real server
// in-process (docs/live.md). Bouts are short (2-4 s) so the real-time pace
// costs little; timing checks have wide margins and say only "not faster
// than real time" or "not stuck", never how fast.
#include <gtest/gtest.h>

#include <thread>

#include "bouts/bout_runner.hpp"
#include "server_fixture.hpp"
#include "soda/replay.hpp"
#include "test_websocket.hpp"

namespace {

using namespace soda::test;
using clock_type = std::chrono::steady_clock;

struct stream_log {
  std::vector<ws_message> messages;
  std::vector<int> frames;  // frame of each frame record, in order
  std::vector<std::string> controls;
  std::optional<nlohmann::json> bout_message, result;
  std::optional<clock_type::time_point> header_at, last_frame_at;
  soda::replay_stream_decoder decoder;
  std::string decode_error;
  bool trailer = false;
  int skipped = 0;
};

// Reads until the `result` message (or a close or timeout), decoding every
// binary message as a stream decoder would.
stream_log watch(ws_viewer& v, std::chrono::seconds timeout = std::chrono::seconds(30)) {
  stream_log log;
  while (auto m = v.read(timeout)) {
    log.messages.push_back(*m);
    if (m->binary) {
      std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(m->data.data()),
                                          m->data.size());
      if (!log.decoder.has_header()) {
        if (auto ok = log.decoder.accept_header(bytes); !ok) log.decode_error = ok.error().to_string();
        log.header_at = m->at;
        continue;
      }
      const auto kind = log.decoder.accept_record(bytes);
      if (!kind) {
        log.decode_error = kind.error().to_string();
        continue;
      }
      if (*kind == soda::record_kind::trailer) {
        log.trailer = true;
      } else {
        log.frames.push_back(log.decoder.frame());
        log.last_frame_at = m->at;
      }
      continue;
    }
    const auto j = m->json();
    const auto type = j.value("type", "");
    log.controls.push_back(type);
    if (type == "bout") log.bout_message = j;
    if (type == "skipped") ++log.skipped;
    if (type == "result") {
      log.result = j;
      break;
    }
  }
  return log;
}

// Reads until `n` binary messages have arrived (the header counts).
void read_binaries(ws_viewer& v, int n) {
  for (int seen = 0; seen < n;) {
    auto m = v.read();
    ASSERT_TRUE(m.has_value()) << "the stream ended after " << seen << " binary messages";
    if (m->binary) ++seen;
  }
}

struct LiveTest : ::testing::Test {
  temp_dir dir;
  std::unique_ptr<running_server> server;
  unsigned short port = 0;
  std::string token;
  std::vector<long long> models;

  void start(bool ladder = false, std::chrono::seconds lease = std::chrono::seconds(30)) {
    auto c = test_config(dir.path() / "live.db");
    c.lease = lease;
    c.ladder = ladder;
    c.ladder_settings.placement_matches = 0;
    c.ladder_settings.seconds = 2;
    server = std::make_unique<running_server>(std::move(c));
    port = server->port();
    token = register_account(port, "alice");
    for (const char* name : {"bulldozer", "crab_scuttler", "big_wheel"}) {
      const auto r = upload(port, token, read_text(project_model_path(name)));
      if (r.status != 201) throw std::runtime_error(r.body);
      models.push_back(r.json()["id"].get<long long>());
    }
  }

  long long challenge(int seconds, bool live = true, int a = 0, int b = 1) {
    const auto r = http_post(port, "/api/bouts",
                             nlohmann::json{{"left", models[static_cast<std::size_t>(a)]},
                                            {"right", models[static_cast<std::size_t>(b)]},
                                            {"seconds", seconds},
                                            {"live", live}}
                                 .dump(),
                             bearer(token));
    if (r.status != 202) throw std::runtime_error(r.body);
    return r.json()["id"].get<long long>();
  }

  nlohmann::json bout(long long id) {
    return http_get(port, "/api/bouts/" + std::to_string(id)).json();
  }

  soda::replay stored_replay(long long id) {
    const auto r = http_get(port, "/api/bouts/" + std::to_string(id) + "/replay");
    EXPECT_EQ(r.status, 200u) << r.body;
    std::vector<std::uint8_t> bytes(r.body.begin(), r.body.end());
    return soda::decode_replay(bytes).value();
  }
};

// The frames seen, 1..F with none missing, and the last one equal to the stored replay's.
void expect_whole_bout(const stream_log& log, const soda::replay& stored) {
  ASSERT_EQ(log.decode_error, "");
  ASSERT_TRUE(log.trailer);
  ASSERT_TRUE(log.result.has_value());
  const int frames = stored.header.frames;
  EXPECT_EQ(log.decoder.frame(), frames);
  EXPECT_EQ(log.decoder.positions().view().left.x[0], stored.at(frames).left.x[0]);
  EXPECT_EQ(*log.decoder.result(), stored.result);
  EXPECT_EQ((*log.result)["bout"]["result"]["trajectory_hash"],
            soda::server::bouts::hash_hex(stored.result.trajectory_hash));
}

TEST_F(LiveTest, ALiveBoutFromItsStartAtRealTimePaceWithTheResultLast) {
  start();
  const auto id = challenge(2);
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live");
  const auto log = watch(v);
  ASSERT_TRUE(log.bout_message.has_value());
  EXPECT_EQ((*log.bout_message)["mode"], "live");
  EXPECT_TRUE((*log.bout_message)["bout"]["result"].is_null());
  ASSERT_FALSE(log.frames.empty());
  EXPECT_EQ(log.frames.front(), 1);
  for (std::size_t i = 1; i < log.frames.size(); ++i) ASSERT_EQ(log.frames[i], log.frames[i - 1] + 1);
  EXPECT_EQ(log.controls.back(), "result");
  EXPECT_EQ(log.skipped, 0);
  // Real-time pace: 101 frames at 50/s take 2 s; a stream that ran faster
  // than about 90% of that is not being paced.
  const std::chrono::duration<double> took = *log.last_frame_at - *log.header_at;
  EXPECT_GT(took.count(), 0.9 * static_cast<double>(log.frames.size() - 1) / 50.0) << took.count();
  // The server closes normally after the result.
  EXPECT_FALSE(v.read(std::chrono::seconds(5)).has_value());
  EXPECT_FALSE(v.timed_out());
  EXPECT_EQ(v.close_code(), 1000);
  expect_whole_bout(log, stored_replay(id));
}

TEST_F(LiveTest, TheResultIsWithheldEverywhereUntilTheBroadcastEnds) {
  start();
  const auto id = challenge(3);
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live");
  // Read until frames flow, then ask REST while the broadcast runs.
  ASSERT_NO_FATAL_FAILURE(read_binaries(v, 25));
  const auto during = bout(id);
  EXPECT_EQ(during["status"], "running");
  EXPECT_TRUE(during["live"].get<bool>());
  EXPECT_TRUE(during["result"].is_null());
  EXPECT_GE(during["viewers"].get<int>(), 1);
  EXPECT_EQ(http_get(port, "/api/bouts/" + std::to_string(id) + "/replay").status, 409u);
  const auto log = watch(v);
  ASSERT_TRUE(log.result.has_value());
  const auto after = bout(id);
  EXPECT_EQ(after["status"], "done");
  EXPECT_EQ(after["result"], (*log.result)["bout"]["result"]);
}

// A broadcast holds its bout (running) for the bout's length; its worker's
// lease is renewed meanwhile, so no other node takes it and it is played once.
TEST_F(LiveTest, ABroadcastLongerThanItsLeaseKeepsItAndIsPlayedOnce) {
  start(false, std::chrono::seconds(3));
  const auto id = challenge(8);
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live");
  ASSERT_NO_FATAL_FAILURE(read_binaries(v, 2));
  const auto lease_of = [&] {
    const auto rows = open_raw(dir.path() / "live.db")
                          ->run("SELECT COALESCE(lease_deadline, '') FROM bouts WHERE id = " + std::to_string(id))
                          .rows;
    return rows.empty() ? std::string() : rows.front().text(0);
  };
  const std::string first = lease_of();
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(wait_for([&] { return lease_of() > first; }, 6)) << "the lease was not renewed";
  const auto log = watch(v);
  ASSERT_TRUE(log.result.has_value());
  EXPECT_EQ(bout(id)["status"], "done");
  EXPECT_EQ(query_int(*open_raw(dir.path() / "live.db"), "SELECT attempts FROM bouts WHERE id = " + std::to_string(id)),
            1);
  EXPECT_EQ(lease_of(), "");
}

TEST_F(LiveTest, ALateJoinerStartsAtAKeyframeAndGoesOnLive) {
  start();
  const auto id = challenge(4);
  ws_viewer first(port, "/api/bouts/" + std::to_string(id) + "/live");
  ASSERT_NO_FATAL_FAILURE(read_binaries(first, 90));  // about 1.8 s in
  ws_viewer late(port, "/api/bouts/" + std::to_string(id) + "/live");
  const auto log = watch(late);
  ASSERT_FALSE(log.frames.empty());
  EXPECT_EQ(log.frames.front(), 50);  // the keyframe before frame 90
  EXPECT_GE((*log.bout_message)["viewers"].get<int>(), 2);
  for (std::size_t i = 1; i < log.frames.size(); ++i) ASSERT_EQ(log.frames[i], log.frames[i - 1] + 1);
  const auto earlier = watch(first);
  ASSERT_TRUE(earlier.result.has_value());
  expect_whole_bout(log, stored_replay(id));
}

TEST_F(LiveTest, ManyViewersSharingStrandsEachGetTheWholeStreamInOrder) {
  // More viewers than the live service has viewer strands, so that several
  // share each one and a frame reaches a strand's viewers in one post.
  start();
  const auto id = challenge(3);
  const auto target = "/api/bouts/" + std::to_string(id) + "/live";
  std::vector<std::unique_ptr<ws_viewer>> viewers;
  for (int i = 0; i < 20; ++i) viewers.push_back(std::make_unique<ws_viewer>(port, target));
  ASSERT_NO_FATAL_FAILURE(read_binaries(*viewers.front(), 25));
  EXPECT_EQ(bout(id)["viewers"].get<int>(), 20);
  // The first one's header went by above: it only says when the bout is over.
  ASSERT_TRUE(watch(*viewers.front()).result.has_value());
  const auto stored = stored_replay(id);
  for (std::size_t i = 1; i < viewers.size(); ++i) {
    const auto log = watch(*viewers[i]);
    SCOPED_TRACE("viewer " + std::to_string(i));
    ASSERT_FALSE(log.frames.empty());
    EXPECT_EQ(log.skipped, 0);
    for (std::size_t f = 1; f < log.frames.size(); ++f) {
      ASSERT_EQ(log.frames[f], log.frames[f - 1] + 1);
    }
    expect_whole_bout(log, stored);
  }
}

TEST_F(LiveTest, AFinishedBoutPlaysAsAReplayAtTheAskedSpeed) {
  start();
  const auto id = challenge(4, false);
  ASSERT_TRUE(wait_for([&] { return bout(id)["status"] == "done"; }, 30));
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live?speed=4");
  const auto log = watch(v);
  ASSERT_TRUE(log.bout_message.has_value());
  EXPECT_EQ((*log.bout_message)["mode"], "replay");
  EXPECT_EQ((*log.bout_message)["speed"], 4.0);
  EXPECT_FALSE((*log.bout_message)["bout"]["result"].is_null());
  ASSERT_EQ(log.frames.size(), 201u);
  // 201 frames at 200/s: about 1 s; at speed 1 it would be 4 s.
  const std::chrono::duration<double> took = *log.last_frame_at - *log.header_at;
  EXPECT_GT(took.count(), 0.8);
  EXPECT_LT(took.count(), 3.0);
  expect_whole_bout(log, stored_replay(id));
}

TEST_F(LiveTest, SlowAndStalledViewersNeitherSlowTheBoutNorOthers) {
  start();
  // The biggest project models: about 450 bytes a frame, 270 KB in 12 s.
  const auto id = challenge(12, true, 0, 2);
  const auto target = "/api/bouts/" + std::to_string(id) + "/live";
  ws_viewer slow(port, target, 2048);     // reads nothing for 8 s, then catches up
  ws_viewer stalled(port, target, 2048);  // never reads again
  ws_viewer good(port, target);
  ASSERT_TRUE(slow.read().has_value());
  ASSERT_TRUE(stalled.read().has_value());
  stream_log log;
  std::thread reader([&] { log = watch(good); });
  std::this_thread::sleep_for(std::chrono::seconds(8));
  const auto behind = watch(slow);
  reader.join();

  EXPECT_EQ(log.skipped, 0);
  ASSERT_EQ(log.frames.size(), 601u);
  for (std::size_t i = 1; i < log.frames.size(); ++i) ASSERT_EQ(log.frames[i], log.frames[i - 1] + 1);
  const std::chrono::duration<double> took = *log.last_frame_at - *log.header_at;
  EXPECT_LT(took.count(), 12.0 + 3.0) << "the broadcast was held up";
  expect_whole_bout(log, stored_replay(id));

  // The slow one skipped ahead to a keyframe, and what it got still decodes
  // to the last frame.
  EXPECT_GE(behind.skipped, 1);
  EXPECT_EQ(behind.decode_error, "");
  EXPECT_EQ(behind.decoder.frame(), 601);
  EXPECT_TRUE(behind.result.has_value());
  EXPECT_LT(behind.frames.size(), 601u);

  // The stalled one answered no ping for 10 s and was cut off: what it finds
  // is what was in the buffers, then the end, and no result.
  const auto cut = watch(stalled, std::chrono::seconds(5));
  EXPECT_FALSE(stalled.timed_out());
  EXPECT_FALSE(cut.result.has_value());
  const auto metrics = http_get(port, "/metrics").body;
  EXPECT_EQ(metrics.find("sodasumo_viewer_skips_total 0"), std::string::npos);
}

TEST_F(LiveTest, TheRequesterWatchingAQueuedBoutTurnsItLive) {
  start();
  // Stop the workers from claiming at once: fill them with two long bouts.
  challenge(60, false, 0, 1);
  challenge(60, false, 1, 2);
  const auto id = challenge(2, false, 0, 2);
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live", 0, token);
  auto first = v.read();
  ASSERT_TRUE(first.has_value());
  // Either it was still queued (waiting, then live), or a worker had it
  // already (played straight, then a replay at speed 1).
  const auto log = watch(v, std::chrono::seconds(60));
  ASSERT_TRUE(log.result.has_value());
  ASSERT_TRUE(log.bout_message.has_value());
  if (first->type() == "waiting") {
    EXPECT_EQ((*log.bout_message)["mode"], "live");
  }
  expect_whole_bout(log, stored_replay(id));
}

TEST_F(LiveTest, AnAnonymousViewerOfAQueuedBoutWaitsForItAndGetsTheReplay) {
  start();
  challenge(60, false, 0, 1);
  challenge(60, false, 1, 2);
  const auto id = challenge(2, false, 0, 2);
  // Someone else's token counts as anonymous for this bout.
  const auto other = register_account(port, "mallory");
  ws_viewer anonymous(port, "/api/bouts/" + std::to_string(id) + "/live");
  ws_viewer stranger(port, "/api/bouts/" + std::to_string(id) + "/live", 0, other);
  for (auto* v : {&anonymous, &stranger}) {
    const auto log = watch(*v, std::chrono::seconds(120));
    ASSERT_TRUE(log.result.has_value());
    ASSERT_TRUE(log.bout_message.has_value());
    EXPECT_EQ((*log.bout_message)["mode"], "replay");
    expect_whole_bout(log, stored_replay(id));
  }
  EXPECT_FALSE(bout(id)["live"].get<bool>());
}

TEST_F(LiveTest, ViewersOfAFinishedBoutShareOneReplayThatStopsWhenTheyLeave) {
  start();
  const auto id = challenge(4, false);
  ASSERT_TRUE(wait_for([&] { return bout(id)["status"] == "done"; }, 60));
  const auto target = "/api/bouts/" + std::to_string(id) + "/live?speed=0.25";
  {
    // The second joins the first's broadcast late: the viewer count says so.
    ws_viewer first(port, target);
    read_binaries(first, 30);
    ws_viewer second(port, target);
    std::optional<ws_message> hello;
    while ((hello = second.read()) && hello->binary) {
    }
    ASSERT_TRUE(hello.has_value());
    EXPECT_EQ(hello->json()["type"], "bout");
    EXPECT_EQ(hello->json()["viewers"], 2);
  }
  // Both left: the broadcast stops, so a newcomer starts a broadcast of its own.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ws_viewer third(port, target);
  auto hello = third.read();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ(hello->json()["viewers"], 1);
  read_binaries(third, 5);
}

TEST_F(LiveTest, AnIdleTvSaysSoOnceAndThenEveryFewSeconds) {
  start();  // no ladder: nothing to show
  ws_viewer tv(port, "/api/tv");
  int idle = 0;
  const auto until = clock_type::now() + std::chrono::milliseconds(1500);
  while (clock_type::now() < until) {
    auto m = tv.read(std::chrono::duration_cast<std::chrono::milliseconds>(until - clock_type::now()));
    if (!m) break;
    if (!m->binary && m->json().value("type", "") == "idle") ++idle;
  }
  EXPECT_EQ(idle, 1);
}

TEST_F(LiveTest, TheTvShowsOneBoutAfterAnother) {
  start(true);
  // The ladder of three models is three matches and then idle (each pairing
  // is played once, docs/ladder.md): a live challenge before each bout the
  // test watches keeps the TV busy.
  ws_viewer tv(port, "/api/tv");
  challenge(4, true, 0, 1);
  const auto one = watch(tv, std::chrono::seconds(60));
  ASSERT_TRUE(one.result.has_value());
  ASSERT_TRUE(one.bout_message.has_value());
  EXPECT_EQ((*one.bout_message)["channel"], "tv");
  EXPECT_EQ(one.decode_error, "");
  const auto first_id = (*one.result)["bout"]["id"];
  // The channel stays open and goes on with the next bout.
  ws_viewer* same = &tv;
  challenge(4, true, 1, 2);
  const auto two = watch(*same, std::chrono::seconds(60));
  ASSERT_TRUE(two.result.has_value());
  EXPECT_NE((*two.result)["bout"]["id"], first_id);
  EXPECT_EQ(two.decode_error, "");
  // The CLI's tv, told to stop after one bout, prints that bout's JSON.
  challenge(4, true, 2, 0);
  const auto cli = run_cli(dir.path(), "http://127.0.0.1:" + std::to_string(port),
                           "tv --bouts 1 --json");
  EXPECT_EQ(cli.code, 0) << cli.err;
  EXPECT_EQ(nlohmann::json::parse(cli.out)["status"], "done") << cli.out;
}

TEST_F(LiveTest, BadRequestsAreHttpErrors) {
  start();
  const auto id = challenge(2, false);
  const auto plain = http_get(port, "/api/bouts/" + std::to_string(id) + "/live");
  EXPECT_EQ(plain.status, 426u);
  EXPECT_EQ(plain.json()["error"]["code"], "upgrade_required");
  EXPECT_EQ(http_get(port, "/api/tv").status, 426u);
  EXPECT_THROW(ws_viewer(port, "/api/bouts/999999/live"), boost::system::system_error);
  EXPECT_THROW(ws_viewer(port, "/api/bouts/" + std::to_string(id) + "/live?speed=100"),
               boost::system::system_error);
  EXPECT_EQ(http_get(port, "/healthz").status, 200u);
}

TEST_F(LiveTest, AGracefulStopStoresTheResultOfABoutBeingBroadcast) {
  start();
  const auto id = challenge(20);
  ws_viewer v(port, "/api/bouts/" + std::to_string(id) + "/live");
  ASSERT_NO_FATAL_FAILURE(read_binaries(v, 10));
  server->stop();
  // The close frame (1001, going away) arrives; the TCP teardown after it may
  // not finish, as the stopped server's IO threads are gone by then.
  while (v.read(std::chrono::seconds(3))) {
  }
  EXPECT_EQ(v.close_code(), 1001);
  auto c = test_config(dir.path() / "live.db");
  c.ladder = false;
  server = std::make_unique<running_server>(std::move(c));
  port = server->port();
  EXPECT_EQ(bout(id)["status"], "done");
}

TEST_F(LiveTest, TheCliWatchesALiveBoutWithProgressLinesWhenNotOnATerminal) {
  start();
  const auto id = challenge(2);
  const auto url = "http://127.0.0.1:" + std::to_string(port);
  const auto r = run_cli(dir.path(), url, "watch " + std::to_string(id));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("bout " + std::to_string(id) + ": Bulldozer (left) v Crab Scuttler (right), live"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  2 s  frame 100/101"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result: "), std::string::npos) << r.out;
  // A finished bout, as a replay, in JSON: its stored object.
  const auto j = run_cli(dir.path(), url, "watch " + std::to_string(id) + " --speed 8 --json");
  EXPECT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["result"], bout(id)["result"]);
  const auto missing = run_cli(dir.path(), url, "watch 999999");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("there is no bout 999999"), std::string::npos) << missing.err;
}

}  // namespace
