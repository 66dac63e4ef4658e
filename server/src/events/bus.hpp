// The one place events go through: publishers hand an event to publish(),
// which calls every subscriber of its type, in the order they subscribed,
// once each, then returns. app.cpp wires every subscription once, before
// anything publishes; a publisher knows the bus, not who listens.
//
// Threads. publish() runs the subscribers on the publisher's own thread,
// synchronously, so the wiring in app.cpp reads as what happens next:
// - bout_stored, ladder_changed: on the worker that stored the result (or
//   the thread stopping the pool, at shutdown). Subscribers may do CPU work
//   and store calls there (the ladder's refit does), as a worker may.
// - broadcast_started: on the worker that started the broadcast. Its
//   subscriber (live_service::adopt) only queues a replay job.
// - model_changed, league_changed, bouts_queued: on an IO thread (a
//   handler), the import thread, the league scheduler's thread or a worker.
//   Subscribers must be quick and must not block: set a flag, drop a
//   snapshot, notify a condition variable. No store calls, no waiting.
// - from another node (events/postgres_relay): a notification listener decodes each
//   notification into the same event and publishes it with
//   origin::another_node on its own thread. Subscribers do not change; the
//   same rules hold, since that thread is neither an IO thread nor a worker.
//
// The subscriber lists are fixed before the first publish (subscribe()
// afterwards throws std::logic_error), so publish() takes no lock and any
// number of threads may publish at once. A subscriber that throws is logged
// and counted (the failure hook) and the others still run: the change is
// stored already, and one listener's bug must not fail the write's reply.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "events/events.hpp"

namespace soda::server::events {

enum class origin {
  this_node,
  another_node,  // relayed by a notification listener; never relayed on again
};

class bus {
 public:
  // Called, on the publisher's thread, for each subscriber that threw.
  using failure_hook = std::function<void(std::string_view event, std::string_view what)>;
  explicit bus(failure_hook on_failure = {}) : on_failure_(std::move(on_failure)) {}
  bus(const bus&) = delete;
  bus& operator=(const bus&) = delete;

  template <class E>
  void subscribe(std::function<void(const E&)> f) {
    add(index_of<E>(), [f = std::move(f)](const event& e, origin) { f(std::get<E>(e)); });
  }
  // Every event with where it came from: for a relay to other nodes, which
  // forwards this node's events only.
  void subscribe_all(std::function<void(const event&, origin)> f);

  void publish(const event& e, origin from = origin::this_node) const;

 private:
  using handler = std::function<void(const event&, origin)>;
  template <class E, std::size_t I = 0>
  static constexpr std::size_t index_of() {
    if constexpr (std::is_same_v<E, std::variant_alternative_t<I, event>>) {
      return I;
    } else {
      return index_of<E, I + 1>();
    }
  }
  void add(std::size_t index, handler h);

  failure_hook on_failure_;
  std::array<std::vector<handler>, std::variant_size_v<event>> handlers_;
  mutable std::atomic<bool> published_{false};
};

}  // namespace soda::server::events
