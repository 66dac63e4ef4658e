// The live side of the server: the bouts being broadcast, the viewers waiting
// for a bout to start, and the TV channel.
//
// Across nodes (docs/scale.md, "Live"). No frames travel between nodes: bouts
// are deterministic, so every node that shows a broadcast plays the bout
// itself and paces it from the start stored in its row (broadcast_start).
// - The worker that plays a live bout keeps its frames if this node shows
//   viewers (a role other than worker), stores the start, and holds the
//   result until start + frames / 50 s: a finisher timer then stores it.
// - Any other node that shows viewers hears broadcast_started (relayed), or
//   finds the start when a viewer asks, and plays the bout on a replay
//   thread into its own tape (`adopt`). Its broadcast waits after the last
//   frame for bout_stored; if that notification is lost it looks in the
//   database each second.
// - A broadcast shows its `result` only once its last frame is due, however
//   early the stored result arrives (another node's clock).
// So a viewer who reconnects to any node sees the same frames at the same
// moments, through to the same result.
//
// Threads: workers call has_room(), record() and on_stored(); IO threads call
// watch_bout() and watch_tv(); the relay's thread calls adopt(); replay
// threads finish adoptions. One mutex guards the maps; nothing blocking or
// CPU-bound runs under it (viewers' deliver() only queues). A waiter is
// registered before the bout's state is read, and show()/on_stored() take
// waiters under the same mutex, so a viewer is never left waiting for a
// bout that started or finished in between.
//
// Who may turn a queued bout live: only its requester and the TV
// (watch_bout's `may_turn_live`; the api decides). Anyone else waits for the
// bout as it is played and gets it as a replay, so anonymous viewers cannot
// add broadcasts (each holds a worker's result back for the bout's length).
//
// Viewers of a finished bout share: one replay broadcast per (bout, speed)
// that late joiners attach to at the latest keyframe, and one tape per bout
// for all of them, whatever their speeds. A replay broadcast stops when its
// last viewer leaves, and its tape goes with the last broadcast using it.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "bouts/broadcaster.hpp"
#include "bouts/replay_service.hpp"
#include "live/broadcast.hpp"
#include "live/tv_channel.hpp"
#include "metrics.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::live {

struct live_settings {
  int max_live_bouts = 64;  // held by this node's workers, and shown here
  int max_viewers = 10000;
  bool shows_viewers = true;       // not on a worker node, which has no viewers
  bool adopts_other_nodes = false;  // on a fleet: shows broadcasts other nodes' workers play
};

class live_service : public bouts::broadcaster {
 public:
  live_service(boost::asio::io_context& ioc, storage::database& db,
               bouts::replay_service& replays, metrics& stats, live_settings settings);

  // ---- bouts::broadcaster (worker threads)
  bool has_room() const override;
  // A frame tape (tape_recorder) that starts the bout's broadcast once
  // played; on a node without viewers, only the finisher.
  std::unique_ptr<recording> record(const storage::bout_record& b) override;

  // A bout's result (or failure) is stored: completes its broadcast, or
  // hands its waiting viewers a replay.
  void on_stored(const storage::bout_record& b);
  // A broadcast that another node's worker plays (its start is stored):
  // played here too, unless it is shown already or this node does not adopt.
  void adopt(const storage::bout_record& b);
  // Adopts every broadcast under way that this node does not show (for the
  // TV while it has nothing to show: a notification may have been missed).
  void adopt_running();

  // ---- viewers (IO threads)
  // Counts a viewer in: nothing when the server is full. The viewer leaves
  // when the last copy of its ticket goes. The count is shared rather than
  // the service's own, since a session may outlive the service (sessions go
  // with the io_context, which is destroyed after it).
  using viewer_ticket = std::shared_ptr<const void>;
  std::optional<viewer_ticket> admit();
  // The bout must exist. `speed` applies to a finished bout. A queued bout
  // is turned live only when `may_turn_live`; else the viewer waits.
  void watch_bout(storage::row_id id, double speed, std::shared_ptr<viewer> v,
                  bool may_turn_live);
  void watch_tv(std::shared_ptr<viewer> v) { tv_.add(std::move(v)); }
  // The strand a new viewer runs on: viewers share a few strands in turn, so
  // that a broadcast posts a frame once per strand (viewer_group).
  using strand_type = boost::asio::strand<boost::asio::io_context::executor_type>;
  strand_type viewer_strand();
  // For REST: how many watch the bout's broadcast; nothing if it is not live.
  std::optional<int> viewers_of(storage::row_id id) const;

  // Graceful stop: every broadcast's result is stored now and its viewers
  // are closed with 1001 (going away).
  void stop();

 private:
  friend class tv_channel;
  friend class live_recording;
  // On the worker that played it: the finisher, and the broadcast if `tape`.
  void begin(const storage::bout_record& b, const std::string& start, int frames,
             std::optional<frame_tape> tape, std::function<void()> finish);
  // A broadcast of `tape` (reads the ratings: outside mutex_).
  std::shared_ptr<broadcast> make_cast(const storage::bout_record& b, std::shared_ptr<const frame_tape> tape);
  // Under mutex_: `cast` is this node's broadcast of its bout, with the
  // viewers waiting for it; the caller then starts it, outside the lock.
  void show_locked(const std::shared_ptr<broadcast>& cast);
  void started(const std::shared_ptr<broadcast>& cast, const std::string& start);
  void adopted(const storage::bout_record& b, std::shared_ptr<const frame_tape> tape);
  // After the last frame, while no result has come: looks each second.
  void await_result(storage::row_id id);
  std::vector<std::shared_ptr<broadcast>> broadcasts() const;
  // Attaches `v` to the bout's broadcast if it has one; else leaves it waiting.
  void await(storage::row_id id, std::shared_ptr<viewer> v, std::string channel);
  void play_replay(const storage::bout_record& b, double speed, std::shared_ptr<viewer> v);
  // Under mutex_: attaches `v` to a running replay of the bout at `speed`,
  // or starts one on a tape that is still alive. False when neither exists.
  bool join_replay_locked(const storage::bout_record& b, double speed,
                          const std::shared_ptr<viewer>& v);
  std::shared_ptr<broadcast> start_replay_locked(const storage::bout_record& b, double speed,
                                                 std::shared_ptr<const frame_tape> tape);
  std::vector<std::pair<std::shared_ptr<viewer>, std::string>> take_waiters(storage::row_id id);
  double interest(const storage::bout_record& b);

  boost::asio::io_context& ioc_;
  storage::database& db_;
  bouts::replay_service& replays_;
  metrics& stats_;
  live_settings settings_;
  mutable std::mutex mutex_;
  std::map<storage::row_id, std::shared_ptr<broadcast>> live_;
  // The bouts this node's workers hold results of, until their last frame is due.
  struct finisher {
    std::shared_ptr<boost::asio::steady_timer> timer;
    std::function<void()> finish;
  };
  std::map<storage::row_id, finisher> finishers_;
  std::set<storage::row_id> adopting_;  // being played on a replay thread
  std::multimap<storage::row_id, std::pair<std::weak_ptr<viewer>, std::string>> waiting_;
  std::map<std::pair<storage::row_id, double>, std::weak_ptr<broadcast>> replays_running_;
  std::map<storage::row_id, std::weak_ptr<const frame_tape>> replay_tapes_;
  bool stopped_ = false;
  std::shared_ptr<std::atomic<int>> viewers_ = std::make_shared<std::atomic<int>>(0);
  // More strands than IO threads, so that the viewers of a big bout spread
  // over every thread; few enough that a frame is only a few posts.
  static constexpr std::size_t viewer_strand_count = 8;
  std::vector<strand_type> viewer_strands_;
  std::atomic<std::size_t> next_strand_{0};
  tv_channel tv_;
};

}  // namespace soda::server::live
