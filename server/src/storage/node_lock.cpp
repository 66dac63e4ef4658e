#include "storage/node_lock.hpp"

#include <spdlog/spdlog.h>

namespace soda::server::storage {

node_lock::node_lock(database& db, std::int32_t key, std::string name, std::chrono::milliseconds recheck)
    : db_(db), key_(key), name_(std::move(name)), recheck_(recheck), shared_(db.shared()) {}

node_lock::~node_lock() { release(); }

bool node_lock::held(bool* taken) {
  if (taken) *taken = false;
  if (!shared_) return true;
  std::scoped_lock lock(mutex_);
  if (released_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now - checked_ < recheck_) return held_;
  checked_ = now;
  try {
    if (!session_) session_ = db_.open_session();
    if (held_) {
      session_->run("SELECT 1");
      return true;
    }
    const sql::value key[] = {std::int64_t{key_}};
    held_ = session_->run("SELECT CASE WHEN pg_try_advisory_lock(CAST(? AS integer), hashtext(current_schema())) "
                          "THEN 1 ELSE 0 END",
                          key)
                .front()
                .int64(0) != 0;
    if (held_) {
      spdlog::info("this node now runs the {}", name_);
      if (taken) *taken = true;
    }
  } catch (const std::exception& e) {
    // The session is gone, and the lock with it.
    if (held_) spdlog::warn("this node no longer runs the {}: {}", name_, e.what());
    held_ = false;
    session_.reset();
  }
  return held_;
}

void node_lock::release() {
  std::scoped_lock lock(mutex_);
  released_ = true;
  held_ = false;
  session_.reset();  // the session's end lets go of the lock
}

}  // namespace soda::server::storage
