// A Beast body over shared, immutable bytes: every answer with a cached replay
// points at the one copy in the cache instead of copying it (a limit-sized
// replay is tens of MB).
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <boost/asio/buffer.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/optional.hpp>

namespace soda::server::http {

struct shared_bytes_body {
  using value_type = std::shared_ptr<const std::vector<std::uint8_t>>;

  static std::uint64_t size(const value_type& v) { return v ? v->size() : 0; }

  class writer {
   public:
    using const_buffers_type = boost::asio::const_buffer;

    template <bool is_request, class Fields>
    writer(const boost::beast::http::header<is_request, Fields>&, const value_type& v) : v_(v) {}

    void init(boost::beast::error_code& ec) { ec = {}; }

    boost::optional<std::pair<const_buffers_type, bool>> get(boost::beast::error_code& ec) {
      ec = {};
      if (sent_ || !v_ || v_->empty()) return boost::none;
      sent_ = true;
      return std::make_pair(const_buffers_type(v_->data(), v_->size()), false);
    }

   private:
    const value_type& v_;
    bool sent_ = false;
  };
};

}  // namespace soda::server::http
