// Carries events between the nodes of a fleet on one PostgreSQL database:
// this node's events go out as notifications on one channel, and other nodes'
// come in and are published on this node's bus with origin::another_node, so
// every cache, refit and waiting viewer reacts to a write wherever it was made.
//
// Out: a subscriber of every event (bus::subscribe_all) that takes only this
// node's, encodes each (ids and kinds; a bout's whole record as well when it
// fits, since a notification carries less than 8000 bytes) and queues it; a sender thread sends the queue with
// pg_notify on a session of its own. The publisher never waits on the
// database, so the rule that IO-thread subscribers do not block holds. The
// event follows its write's commit, so a node that dies between the two loses
// the notification, not the write: other nodes' caches are also bounded by
// their polls and rebuilds (events.hpp). A queue past `max_queued` drops the
// oldest and says so once a minute.
//
// In: a listener thread on another session of its own. For bout_stored and
// broadcast_started it takes the record that came along, or reads the bout
// from the database when none did (bout_wire.hpp). If the session drops it reconnects, and publishes
// ladder_changed and bouts_queued, since what it missed is unknown.
//
// Wire form: {"node": "...", "event": "bout_stored", ...} with the event's
// fields by name (postgres_relay.cpp); decode() refuses anything else.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "events/bus.hpp"
#include "storage/database.hpp"
#include "storage/sql/postgres_listener.hpp"

namespace soda::server::events {

// The channel is "soda_events." and the schema's name: NOTIFY reaches a whole
// database, and fleets (or tests) in different schemas must not hear each other.

// A notification's payload; nothing for an event this relay does not carry.
std::string encode(const event& e, const std::string& node);
// The event a payload from another node means, and that node; nothing for a
// malformed payload. `find_bout` reads a bout as stored.
struct relayed {
  std::string node;
  event what;
};
std::optional<relayed> decode(const std::string& payload,
                              const std::function<std::optional<storage::bout_record>(storage::row_id)>& find_bout);

class postgres_relay {
 public:
  postgres_relay(storage::database& db, bus& events, std::string url, std::string node,
                 std::size_t max_queued = 10000);
  ~postgres_relay();
  postgres_relay(const postgres_relay&) = delete;
  postgres_relay& operator=(const postgres_relay&) = delete;

  // Subscribes at once: construct before anything publishes.
  // Starts both threads.
  void start();
  // Idempotent: sends what is queued, then ends both threads.
  void stop();

 private:
  void send_loop();
  void listen_loop();

  storage::database& db_;
  bus& events_;
  const std::string url_;
  const std::string node_;
  const std::size_t max_queued_;
  std::string channel_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
  std::size_t dropped_ = 0;
  bool stopping_ = false;
  std::thread sender_;
  std::thread listener_;
  storage::sql::postgres_listener* listening_ = nullptr;  // the listener thread's, under mutex_
};

}  // namespace soda::server::events
