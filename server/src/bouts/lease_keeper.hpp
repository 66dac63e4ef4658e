// Keeps this process's bout leases (storage/bouts.hpp) alive, and gives back
// the bouts whose players are gone.
//
// One thread. Every third of the lease it renews every lease this process
// holds (one statement, however many workers play), and, on a database other
// processes share, requeues the bouts whose leases ran out: any node may, at
// once with others, since each change is made only while the lease is still
// the expired one (ladder::recover_abandoned). A bout abandoned `max_claims`
// times fails instead, so a model that kills its player cannot kill the
// fleet one node at a time.
//
// At start (recover_at_start, before the workers run): on a database only
// this process uses (SQLite), every running bout is a dead process's and goes
// back at once; on a shared one (PostgreSQL), only expired leases do.
// stop(), after the workers have stopped, hands back any bout still held
// (a broadcast cut short), so another node need not wait for it to expire.
//
// Leases compare wall clocks of different machines: nodes' clocks must agree
// to well within the lease (NTP does).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "events/bus.hpp"
#include "storage/database.hpp"

namespace soda::server::bouts {

struct lease_settings {
  std::string holder;  // unique_holder(): this process, across the fleet
  std::chrono::seconds ttl{30};
  bool shared = false;  // other processes use the database
  int max_claims = 3;   // abandoned this many times: failed, not requeued
  int max_attempts = 3; // a failed leg's pairing: matches booked before it fails
};

// "name/pid/random": unique even when a restarted container reuses its host
// name and pid. An empty name is the host's.
std::string unique_holder(std::string node_name);

class lease_keeper {
 public:
  // `holding` says whether this process plays any bout now (nothing to renew
  // otherwise); called on the keeper's thread.
  lease_keeper(storage::database& db, events::bus& events, lease_settings settings,
               std::function<bool()> holding);
  ~lease_keeper();
  lease_keeper(const lease_keeper&) = delete;
  lease_keeper& operator=(const lease_keeper&) = delete;

  const lease_settings& settings() const { return settings_; }
  // The deadline a claim made now gets.
  std::string deadline_from_now() const;

  void recover_at_start();
  void start();
  // Idempotent. Call after the workers have stopped.
  void stop();

 private:
  void run();
  void tick();
  void recover(bool all);

  storage::database& db_;
  events::bus& events_;
  lease_settings settings_;
  std::function<bool()> holding_;

  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace soda::server::bouts
