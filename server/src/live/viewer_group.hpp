// A broadcast's viewers that run on one strand. The broadcast posts each
// message once per group rather than once per viewer, and the group hands it
// to its members there: a frame costs one post per group, and each viewer's
// copy is queued on the thread that writes it.
//
// Every member function is called on the broadcast's strand and posts once to
// the group's strand, where the members live; posts from one strand keep their
// order, so each member sees the stream in order. `count` is the broadcast's
// viewer count: the group adds a member when it joins and takes away the ones
// it finds gone.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/any_io_executor.hpp>

#include "live/viewer.hpp"

namespace soda::server::live {

class viewer_group : public std::enable_shared_from_this<viewer_group> {
 public:
  viewer_group(boost::asio::any_io_executor ex, std::shared_ptr<std::atomic<int>> count);

  const boost::asio::any_io_executor& executor() const { return ex_; }

  // `v` gets `catch_up` first, then whatever the group is sent after.
  void join(std::shared_ptr<viewer> v, std::vector<outgoing> catch_up);
  void send(outgoing m);
  // The last messages, then bout_over(); the group is empty afterwards.
  void finish(std::vector<outgoing> last);
  void close(int code, std::string reason);

 private:
  template <typename F>
  void for_each_member(F&& f);

  boost::asio::any_io_executor ex_;
  std::shared_ptr<std::atomic<int>> count_;
  std::vector<std::weak_ptr<viewer>> members_;
};

}  // namespace soda::server::live
