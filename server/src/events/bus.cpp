#include "events/bus.hpp"

#include <stdexcept>
#include <string>

namespace soda::server::events {

void bus::add(std::size_t index, handler h) {
  if (published_.load(std::memory_order_acquire)) {
    throw std::logic_error("events::bus: a subscription after the first publish");
  }
  handlers_[index].push_back(std::move(h));
}

void bus::subscribe_all(std::function<void(const event&, origin)> f) {
  for (std::size_t i = 0; i < handlers_.size(); ++i) add(i, f);
}

void bus::publish(const event& e, origin from) const {
  if (!published_.load(std::memory_order_relaxed)) published_.store(true, std::memory_order_release);
  for (const auto& h : handlers_[e.index()]) {
    try {
      h(e, from);
    } catch (const std::exception& x) {
      if (on_failure_) on_failure_(name_of(e), x.what());
    } catch (...) {
      if (on_failure_) on_failure_(name_of(e), "an exception that is not a std::exception");
    }
  }
}

}  // namespace soda::server::events
