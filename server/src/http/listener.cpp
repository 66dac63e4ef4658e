#include "http/listener.hpp"

#include <boost/asio/dispatch.hpp>
#include <spdlog/spdlog.h>

namespace soda::server::http {

namespace beast = boost::beast;
namespace net = boost::asio;

listener::listener(net::io_context& ioc, net::ip::tcp::endpoint endpoint, const api& routes,
                   metrics& stats, session_limits limits)
    : ioc_(ioc), acceptor_(net::make_strand(ioc)), api_(routes), stats_(stats), limits_(limits) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
}

void listener::run() { do_accept(); }

void listener::stop() {
  net::dispatch(acceptor_.get_executor(), [self = shared_from_this()] {
    beast::error_code ec;
    self->acceptor_.close(ec);
  });
}

void listener::do_accept() {
  acceptor_.async_accept(net::make_strand(ioc_),
                         beast::bind_front_handler(&listener::on_accept, shared_from_this()));
}

void listener::on_accept(beast::error_code ec, net::ip::tcp::socket socket) {
  if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;
  if (ec) {
    spdlog::warn("accept: {}", ec.message());
  } else {
    std::make_shared<http_session>(std::move(socket), api_, stats_, limits_)->run();
  }
  do_accept();
}

}  // namespace soda::server::http
