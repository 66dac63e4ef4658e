// The TV: a channel that always shows a bout, one after another, never
// switching in the middle (docs/live.md, "The TV's choice"). Its viewers are
// attached to the chosen broadcast like any late joiner; when it ends they
// stay, and the channel attaches them to the next.
//
// All state is on the channel's strand. It looks again once a second while
// it has nothing to show, and at once when a broadcast starts or ends. On a
// fleet every api node shows every broadcast (live_service adopts them), so
// every node's TV makes the same choice; an idle look also adopts any
// broadcast this node missed the news of.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "live/broadcast.hpp"
#include "live/viewer.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::live {

class live_service;

class tv_channel {
 public:
  tv_channel(boost::asio::io_context& ioc, live_service& live, storage::database& db);

  void add(std::shared_ptr<viewer> v);
  void broadcast_started();
  void broadcast_ended(storage::row_id id);
  void stop();

 private:
  // True when it told every viewer that the channel is idle.
  bool choose();
  void schedule_look();
  void prune();

  boost::asio::strand<boost::asio::io_context::executor_type> strand_;
  boost::asio::steady_timer timer_;
  live_service& live_;
  storage::database& db_;
  std::vector<std::weak_ptr<viewer>> viewers_;
  std::shared_ptr<broadcast> current_;
  std::optional<storage::row_id> requested_;
  int idle_ticks_ = 0;
  bool looking_ = false;
  bool stopped_ = false;
};

}  // namespace soda::server::live
