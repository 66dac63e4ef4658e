// Accepts connections and starts a session for each on its own strand. The
// acceptor lives on its own strand too; stop() closes it from any thread.
#pragma once

#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>

#include "http/http_session.hpp"

namespace soda::server::http {

class listener : public std::enable_shared_from_this<listener> {
 public:
  // Throws boost::system::system_error when the address cannot be bound.
  listener(boost::asio::io_context& ioc, boost::asio::ip::tcp::endpoint endpoint, const api& routes,
           metrics& stats, session_limits limits);
  void run();
  void stop();
  boost::asio::ip::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

 private:
  void do_accept();
  void on_accept(boost::beast::error_code ec, boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  const api& api_;
  metrics& stats_;
  session_limits limits_;
};

}  // namespace soda::server::http
