#include "bouts/replay_queue.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

namespace soda::server::bouts {

replay_queue::replay_queue(replay_queue_settings settings) : settings_(settings) {}

replay_queue::~replay_queue() { stop(); }

void replay_queue::start() {
  for (int i = 0; i < settings_.threads; ++i) threads_.emplace_back([this] { work(); });
}

bool replay_queue::try_post(job j) {
  {
    std::scoped_lock lock(mutex_);
    if (stopping_ || static_cast<int>(jobs_.size()) >= settings_.queue) return false;
    jobs_.push_back(std::move(j));
  }
  cv_.notify_one();
  return true;
}

int replay_queue::queued() const {
  std::scoped_lock lock(mutex_);
  return static_cast<int>(jobs_.size());
}

bool replay_queue::stopping() const {
  std::scoped_lock lock(mutex_);
  return stopping_;
}

void replay_queue::stop() {
  std::deque<job> left;
  {
    std::scoped_lock lock(mutex_);
    stopping_ = true;
    left.swap(jobs_);
  }
  cancel_ = true;
  cv_.notify_all();
  for (auto& j : left) {
    if (j.refuse) j.refuse();
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
}

void replay_queue::work() {
  if (settings_.nice > 0) {
    // On Linux a thread id names one thread for setpriority, so this lowers
    // the replay threads only (POSIX would lower the whole process).
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    if (::setpriority(PRIO_PROCESS, tid, ::getpriority(PRIO_PROCESS, tid) + settings_.nice) != 0) {
      spdlog::warn("replays: cannot lower the replay thread's priority");
    }
  }
  while (true) {
    job j;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      j = std::move(jobs_.front());
      jobs_.pop_front();
    }
    try {
      j.run(cancel_);
    } catch (const std::exception& e) {
      spdlog::error("replay job: {}", e.what());
    }
  }
}

}  // namespace soda::server::bouts
