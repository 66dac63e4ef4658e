#include "import/import_service.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/ssl/host_name_verification.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <spdlog/spdlog.h>

#include "import/address_policy.hpp"

namespace soda::server::import {

namespace beast = boost::beast;
namespace beast_http = boost::beast::http;
namespace net = boost::asio;
namespace ssl = boost::asio::ssl;
using tcp = net::ip::tcp;

namespace {

constexpr std::uint32_t max_header_bytes = 16 * 1024;
constexpr const char* user_agent = "sodasumo-import/0.1 (SodaSumo model import)";

// "10 s", "1.5 s"
std::string seconds_text(std::chrono::milliseconds t) {
  const auto ms = t.count();
  if (ms % 1000 == 0) return std::to_string(ms / 1000) + " s";
  return std::to_string(ms / 1000) + "." + std::to_string(ms % 1000 / 100) + " s";
}

bool is_redirect(unsigned status) {
  return status == 301 || status == 302 || status == 303 || status == 307 || status == 308;
}

}  // namespace

// One import: its hops, its one deadline, its connection. Lives as long as an
// operation of its is pending (each holds a shared_ptr); all of it runs on
// the import thread.
class fetch_operation : public std::enable_shared_from_this<fetch_operation> {
 public:
  fetch_operation(net::io_context& ioc, ssl::context& tls, const import_settings& s, std::atomic<int>& active,
                  fetch_target first, fetch_handler done)
      : ioc_(ioc),
        tls_ctx_(tls),
        settings_(s),
        active_(active),
        resolver_(ioc),
        deadline_(ioc),
        current_(std::move(first)),
        done_(std::move(done)) {}

  ~fetch_operation() { active_.fetch_sub(1); }

  void start() {
    deadline_.expires_after(settings_.timeout);
    deadline_.async_wait([self = shared_from_this()](const beast::error_code& ec) {
      if (ec) return;  // cancelled: the fetch finished first
      self->finish(tl::unexpected(refusal{
          refusal_kind::timeout,
          "fetching " + self->first_url() + " took longer than the limit of " +
              seconds_text(self->settings_.timeout),
          "url"}));
    });
    visit();
  }

  void abort(refusal why) { finish(tl::unexpected(std::move(why))); }

 private:
  std::string where() const { return redirects_ == 0 ? "url" : "redirect " + std::to_string(redirects_); }
  std::string first_url() const { return first_url_.empty() ? current_.url : first_url_; }

  void fail(refusal_kind kind, std::string message) {
    finish(tl::unexpected(refusal{kind, std::move(message), where()}));
  }

  void visit() {
    if (first_url_.empty()) first_url_ = current_.url;
    if (!settings_.hosts.allows(current_.host)) {
      return fail(refusal_kind::host_not_allowed,
                  (redirects_ == 0 ? "the host " + current_.host + " is"
                                   : "the redirect to " + current_.url + " goes to the host " + current_.host +
                                         ", which is") +
                      " not one this server imports from");
    }
    resolver_.async_resolve(current_.host, current_.port, tcp::resolver::numeric_service,
                            beast::bind_front_handler(&fetch_operation::on_resolve, shared_from_this()));
  }

  void on_resolve(beast::error_code ec, const tcp::resolver::results_type& results) {
    if (finished_) return;
    if (ec) return fail(refusal_kind::unreachable, "the host " + current_.host + " does not resolve (" + ec.message() + ")");
    std::vector<tcp::endpoint> checked;
    const bool private_ok = settings_.hosts.allows_private(current_.host);
    for (const auto& entry : results) {
      const auto address = entry.endpoint().address();
      if (!private_ok) {
        if (const auto range = forbidden_range(address)) {
          return fail(refusal_kind::address_forbidden,
                      "the host " + current_.host + " resolves to " + address.to_string() + " (" +
                          std::string(*range) + "); imports go to public addresses only");
        }
      }
      checked.push_back(entry.endpoint());
    }
    if (checked.empty()) return fail(refusal_kind::unreachable, "the host " + current_.host + " has no address");
    tcp_.emplace(ioc_);
    tcp_->async_connect(checked, beast::bind_front_handler(&fetch_operation::on_connect, shared_from_this()));
  }

  void on_connect(beast::error_code ec, const tcp::endpoint&) {
    if (finished_) return;
    if (ec) {
      return fail(refusal_kind::unreachable,
                  "could not connect to " + current_.host + " port " + current_.port + " (" + ec.message() + ")");
    }
    if (!current_.tls) return send_request();
    tls_.emplace(std::move(*tcp_), tls_ctx_);
    tcp_.reset();
    boost::system::error_code bad_address;
    net::ip::make_address(current_.host, bad_address);
    // SNI names a host, never an address (RFC 6066).
    if (bad_address && !SSL_set_tlsext_host_name(tls_->native_handle(), current_.host.c_str())) {
      return fail(refusal_kind::tls_failed, "could not name " + current_.host + " in the TLS handshake");
    }
    tls_->set_verify_mode(ssl::verify_peer);
    tls_->set_verify_callback(ssl::host_name_verification(current_.host));
    tls_->async_handshake(ssl::stream_base::client,
                          beast::bind_front_handler(&fetch_operation::on_handshake, shared_from_this()));
  }

  void on_handshake(beast::error_code ec) {
    if (finished_) return;
    if (ec) {
      return fail(refusal_kind::tls_failed,
                  "the TLS handshake with " + current_.host + " failed (" + ec.message() + ")");
    }
    send_request();
  }

  template <class F>
  void with_stream(F&& f) {
    if (tls_) f(*tls_);
    else f(*tcp_);
  }

  void send_request() {
    request_ = {};
    request_.version(11);
    request_.method(beast_http::verb::get);
    request_.target(current_.target);
    request_.set(beast_http::field::host, current_.host_header);
    request_.set(beast_http::field::user_agent, user_agent);
    request_.set(beast_http::field::accept, "application/xml, text/xml;q=0.9, */*;q=0.1");
    request_.set(beast_http::field::connection, "close");
    with_stream([this](auto& stream) {
      beast_http::async_write(stream, request_,
                              beast::bind_front_handler(&fetch_operation::on_write, shared_from_this()));
    });
  }

  void on_write(beast::error_code ec, std::size_t) {
    if (finished_) return;
    if (ec) return fail(refusal_kind::unreachable, "could not send the request to " + current_.host + " (" + ec.message() + ")");
    buffer_.clear();
    parser_.emplace();
    parser_->body_limit(settings_.max_bytes);
    parser_->header_limit(max_header_bytes);
    with_stream([this](auto& stream) {
      beast_http::async_read(stream, buffer_, *parser_,
                             beast::bind_front_handler(&fetch_operation::on_read, shared_from_this()));
    });
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (finished_) return;
    if (ec == beast_http::error::body_limit) {
      return fail(refusal_kind::too_large, "the file at " + current_.url + " is larger than the limit of " +
                                               std::to_string(settings_.max_bytes) + " bytes");
    }
    if (ec) {
      return fail(refusal_kind::unreachable,
                  current_.host + " did not send a complete HTTP answer (" + ec.message() + ")");
    }
    auto res = parser_->release();
    const unsigned status = res.result_int();
    if (is_redirect(status)) return follow(res[beast_http::field::location]);
    if (status != 200) {
      return fail(refusal_kind::upstream_status, current_.host + " answered " + std::to_string(status) + " " +
                                                     std::string(res.reason()) + " for " + current_.url);
    }
    finish(fetched{std::move(res.body()), std::string(res[beast_http::field::content_type]), current_});
  }

  void follow(std::string_view location) {
    if (location.empty()) {
      return fail(refusal_kind::upstream_status,
                  current_.host + " answered a redirect without a Location for " + current_.url);
    }
    if (redirects_ >= settings_.max_redirects) {
      return fail(refusal_kind::too_many_redirects, first_url() + " redirects more than " +
                                                        std::to_string(settings_.max_redirects) + " times");
    }
    ++redirects_;
    auto next = resolve_redirect(current_, location, where());
    if (!next) return finish(tl::unexpected(std::move(next.error())));
    // Nothing is pending on the connection now: it can go.
    close_connection();
    tls_.reset();
    tcp_.reset();
    current_ = std::move(*next);
    visit();
  }

  // Pending operations complete with operation_aborted and find finished_.
  void close_connection() {
    resolver_.cancel();
    beast::error_code ignored;
    if (tls_) beast::get_lowest_layer(*tls_).socket().close(ignored);
    if (tcp_) tcp_->socket().close(ignored);
  }

  void finish(fetch_result result) {
    if (finished_) return;
    finished_ = true;
    deadline_.cancel();
    close_connection();
    auto done = std::move(done_);
    done(std::move(result));
  }

  net::io_context& ioc_;
  ssl::context& tls_ctx_;
  const import_settings& settings_;
  std::atomic<int>& active_;
  tcp::resolver resolver_;
  net::steady_timer deadline_;
  std::optional<beast::tcp_stream> tcp_;
  std::optional<beast::ssl_stream<beast::tcp_stream>> tls_;
  beast::flat_buffer buffer_;
  beast_http::request<beast_http::empty_body> request_;
  std::optional<beast_http::response_parser<beast_http::string_body>> parser_;
  fetch_target current_;
  std::string first_url_;
  int redirects_ = 0;
  bool finished_ = false;
  fetch_handler done_;
};

import_service::import_service(import_settings s)
    : settings_(std::move(s)), tls_(ssl::context::tls_client) {
  boost::system::error_code ec;
  tls_.set_default_verify_paths(ec);
  if (ec) throw std::runtime_error("cannot load the system's CA certificates: " + ec.message());
  if (!settings_.ca_file.empty()) {
    tls_.load_verify_file(settings_.ca_file, ec);
    if (ec) throw std::runtime_error("cannot load the CA file " + settings_.ca_file + ": " + ec.message());
  }
  tls_.set_verify_mode(ssl::verify_peer);
  work_.emplace(ioc_.get_executor());
  thread_ = std::thread([this] { run(); });
}

import_service::~import_service() { join(); }

void import_service::join() {
  stop();
  if (!thread_.joinable()) return;
  // After the aborts stop() posted; a name still resolving is left behind.
  net::post(ioc_, [this] { ioc_.stop(); });
  thread_.join();
}

void import_service::run() {
  while (true) {
    try {
      ioc_.run();
      return;
    } catch (const std::exception& e) {
      spdlog::error("import thread: {}", e.what());
    }
  }
}

void import_service::fetch(fetch_target first, fetch_handler done) {
  if (stopping_.load()) {
    return done(tl::unexpected(refusal{refusal_kind::stopping, "the server is stopping", {}}));
  }
  if (active_.fetch_add(1) >= settings_.max_concurrent) {
    active_.fetch_sub(1);
    return done(tl::unexpected(refusal{refusal_kind::busy,
                                       std::to_string(settings_.max_concurrent) +
                                           " imports are already under way; try again in a few seconds",
                                       {}}));
  }
  // The count taken above is the operation's from here; it gives it back when it ends.
  auto op = std::make_shared<fetch_operation>(ioc_, tls_, settings_, active_, std::move(first), std::move(done));
  {
    std::lock_guard lock(ops_mutex_);
    std::erase_if(ops_, [](const auto& w) { return w.expired(); });
    ops_.push_back(op);
  }
  net::post(ioc_, [op] { op->start(); });
}

void import_service::stop() {
  if (stopping_.exchange(true)) return;
  std::vector<std::shared_ptr<fetch_operation>> live;
  {
    std::lock_guard lock(ops_mutex_);
    for (const auto& w : ops_) {
      if (auto op = w.lock()) live.push_back(std::move(op));
    }
    ops_.clear();
  }
  net::post(ioc_, [live = std::move(live)] {
    for (const auto& op : live) op->abort(refusal{refusal_kind::stopping, "the server is stopping", {}});
  });
  work_.reset();
}

}  // namespace soda::server::import
