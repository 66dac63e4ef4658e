// One bout released to its viewers at a steady pace, on its own strand: frame
// f goes out at start + f * period (20 ms at speed 1), computed from the
// clock each tick, so a late timer catches up rather than slowing the bout.
// The frames are already on the tape; the broadcast only decides when each
// leaves. Each frame is handed to every viewer as the same shared buffer.
//
// A live broadcast starts from the stored start time (on every node alike),
// so a broadcast built late releases at once the frames already due.
// complete() (the result is stored) sends the trailer and the `result`
// message, but never before the last frame is due: a result that arrives
// early waits for it. If the last frame goes out first, the broadcast calls
// `on_last_frame` (which looks for the result) and waits for complete().
// Without an `on_last_frame` (a replay: the result is known) it completes
// itself with `info.bout`.
// The viewers are kept in groups by the strand they run on (viewer_group):
// a frame is posted once per group, not once per viewer.
// A replay (no `on_last_frame`) stops as soon as it has no viewers: nobody
// is owed its result. Its tape is shared (a finished bout's viewers at any
// speed share one tape; live_service), so a stopped replay frees only itself.
// All state below is touched only on the strand, except what accept_mutex_
// guards; viewers() and the constants may be read from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <nlohmann/json.hpp>

#include "live/frame_tape.hpp"
#include "live/viewer.hpp"
#include "live/viewer_group.hpp"
#include "storage/records.hpp"
#include "utc_time.hpp"

namespace soda::server::live {

struct broadcast_info {
  storage::row_id bout_id = 0;
  bool league = false;
  double interest = 0;  // the two ratings added: the TV prefers higher
  nlohmann::json bout;  // the REST object as the `bout` message shows it
  std::string mode = "live";  // live | replay
  double speed = 1;
};

class broadcast : public std::enable_shared_from_this<broadcast> {
 public:
  broadcast(boost::asio::any_io_executor ex, broadcast_info info, frame_tape tape,
            std::function<void()> on_last_frame);
  broadcast(boost::asio::any_io_executor ex, broadcast_info info,
            std::shared_ptr<const frame_tape> tape, std::function<void()> on_last_frame);

  // Frame f goes out at `at` + f * period; without `at`, from now.
  void start(std::optional<utc_ms> at = std::nullopt);
  // From any thread. A viewer who joins after frame 0 gets the latest
  // keyframe and the deltas since, then goes on live.
  void attach(std::shared_ptr<viewer> v, std::string channel = {});
  // As attach, unless the broadcast is over (ended, or a replay that stopped
  // for want of viewers): then false, and the caller starts another.
  bool try_attach(std::shared_ptr<viewer> v, std::string channel = {});
  // The result is stored: the trailer and `result` go out, then bout_over(),
  // then `after` runs (on the strand, once they are posted to every group,
  // so whatever `after` leads to reaches a viewer behind them).
  void complete(nlohmann::json final_bout, std::function<void()> after = {});
  // Stopping: close every viewer with `code`.
  void abort(int code, std::string reason);

  const broadcast_info& info() const { return info_; }
  int viewers() const { return viewer_count_->load(std::memory_order_relaxed); }
  std::chrono::steady_clock::time_point started() const { return started_; }
  int frames() const { return tape_->frames(); }
  const std::shared_ptr<const frame_tape>& tape() const { return tape_; }

 private:
  void tick();
  void send_frame(int f);
  void finish(const nlohmann::json& final_bout, const std::function<void()>& after);
  std::vector<outgoing> catch_up(const std::string& channel) const;
  viewer_group& group_of(const viewer& v);
  // On the strand: the broadcast is over; no viewer may attach any more.
  void end_accepting();

  boost::asio::strand<boost::asio::any_io_executor> strand_;
  boost::asio::steady_timer timer_;
  broadcast_info info_;
  std::shared_ptr<const frame_tape> tape_;
  std::function<void()> on_last_frame_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point started_;
  int released_ = -1;  // frames sent; -1 before start
  bool last_frame_reported_ = false;
  bool over_ = false;
  // A result that came before the last frame was due.
  std::optional<std::pair<nlohmann::json, std::function<void()>>> early_result_;
  std::vector<std::shared_ptr<viewer_group>> groups_;
  std::shared_ptr<std::atomic<int>> viewer_count_ = std::make_shared<std::atomic<int>>(0);
  std::mutex accept_mutex_;
  bool accepting_ = true;  // accept_mutex_
  int attaching_ = 0;      // accept_mutex_: attached, not yet counted on the strand
};

}  // namespace soda::server::live
