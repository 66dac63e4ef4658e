#include "live/live_service.hpp"

#include <spdlog/spdlog.h>

#include "json_text.hpp"
#include "json_views.hpp"
#include "storage/bouts.hpp"
#include "storage/models.hpp"
#include "utc_time.hpp"

namespace soda::server::live {

namespace {

constexpr std::chrono::milliseconds frame_period{1000 / frames_per_second};

nlohmann::json live_view(const storage::bout_record& b) {
  auto j = bout_json(b);
  j["status"] = "running";
  j["result"] = nullptr;
  j["finished"] = nullptr;
  return j;
}

nlohmann::json error_json(std::string_view code, const std::string& message) {
  return {{"type", "error"}, {"error", {{"code", code}, {"message", message}}}};
}

void tell_failed(viewer& v, const storage::bout_record& b) {
  v.deliver(control_message(to_json_text(error_json("bout_failed", "bout " + std::to_string(b.id) +
                                                          " failed: " +
                                                          b.error.value_or("unknown error"))
                                )));
  v.close(1000, "bout failed");
}

}  // namespace

// The tape of a bout being played for broadcast, on the worker playing it.
class live_recording final : public bouts::broadcaster::recording {
 public:
  live_recording(live_service& live, storage::bout_record bout, bool keeps_frames)
      : live_(live), bout_(std::move(bout)), keeps_frames_(keeps_frames) {}
  void begin(const bout_setup& setup) override {
    frames_ = setup.frames;
    if (keeps_frames_) tape_.begin(setup);
  }
  void frame(const frame_view& v) override {
    if (keeps_frames_) tape_.frame(v);
  }
  void end(const bout_result& r) override {
    frames_ = r.frames;
    if (keeps_frames_) tape_.end(r);
  }
  void broadcast(const std::string& start, std::function<void()> finish) override {
    std::optional<frame_tape> tape;
    if (keeps_frames_) tape = tape_.take();
    live_.begin(bout_, start, frames_, std::move(tape), std::move(finish));
  }

 private:
  live_service& live_;
  storage::bout_record bout_;
  bool keeps_frames_;
  int frames_ = 0;
  tape_recorder tape_;
};

std::unique_ptr<bouts::broadcaster::recording> live_service::record(const storage::bout_record& b) {
  return std::make_unique<live_recording>(*this, b, settings_.shows_viewers);
}

live_service::live_service(boost::asio::io_context& ioc, storage::database& db,
                           bouts::replay_service& replays, metrics& stats, live_settings settings)
    : ioc_(ioc), db_(db), replays_(replays), stats_(stats), settings_(settings),
      tv_(ioc, *this, db) {
  for (std::size_t i = 0; i < viewer_strand_count; ++i) {
    viewer_strands_.push_back(boost::asio::make_strand(ioc));
  }
}

live_service::strand_type live_service::viewer_strand() {
  return viewer_strands_[next_strand_.fetch_add(1, std::memory_order_relaxed) %
                         viewer_strand_count];
}

bool live_service::has_room() const {
  std::scoped_lock lock(mutex_);
  return !stopped_ && static_cast<int>(finishers_.size()) < settings_.max_live_bouts;
}

double live_service::interest(const storage::bout_record& b) {
  double sum = 0;
  for (const auto id : {b.spec.left_id, b.spec.right_id}) {
    if (auto m = db_.read(storage::models::find, id)) sum += m->rating.rating;
  }
  return sum;
}

void live_service::begin(const storage::bout_record& b, const std::string& start, int frames,
                         std::optional<frame_tape> tape, std::function<void()> finish) {
  const auto at = parse_utc(start).value_or(utc_now());
  // The result is due with the last frame, wherever the bout is shown.
  const auto due = std::chrono::steady_clock::now() + (at + frame_period * frames - utc_now());
  std::shared_ptr<broadcast> cast;
  if (tape) {
    auto shown = b;
    shown.broadcast_start = start;
    cast = make_cast(shown, std::make_shared<const frame_tape>(std::move(*tape)));
  }
  bool shown_here = false;
  {
    std::scoped_lock lock(mutex_);
    if (!stopped_) {
      auto timer = std::make_shared<boost::asio::steady_timer>(ioc_, due);
      finishers_[b.id] = {timer, finish};
      timer->async_wait([this, id = b.id](const boost::system::error_code& ec) {
        if (ec) return;
        std::function<void()> f;
        {
          std::scoped_lock held(mutex_);
          auto it = finishers_.find(id);
          if (it == finishers_.end()) return;
          f = std::move(it->second.finish);
          finishers_.erase(it);
        }
        f();
      });
      // Shown already when a viewer's node adopted it from an earlier attempt
      // of this bout (a requeued broadcast): that broadcast goes on.
      if (cast && !live_.contains(b.id)) {
        show_locked(cast);
        shown_here = true;
      }
      finish = nullptr;
    }
  }
  if (finish) {
    // Stopping: nobody will watch, so the result is stored now (outside the
    // lock: storing it comes back through on_stored).
    finish();
    return;
  }
  if (shown_here) started(cast, start);
}

std::shared_ptr<broadcast> live_service::make_cast(const storage::bout_record& b,
                                                   std::shared_ptr<const frame_tape> tape) {
  broadcast_info info{b.id, b.spec.kind == storage::bout_kind::league, interest(b), live_view(b), "live", 1.0};
  const auto id = b.id;
  return std::make_shared<broadcast>(ioc_.get_executor(), std::move(info), std::move(tape),
                                     [this, id] { await_result(id); });
}

void live_service::show_locked(const std::shared_ptr<broadcast>& cast) {
  const auto id = cast->info().bout_id;
  live_[id] = cast;
  auto [first, last] = waiting_.equal_range(id);
  for (auto it = first; it != last; ++it) {
    if (auto v = it->second.first.lock()) cast->attach(v, it->second.second);
  }
  waiting_.erase(first, last);
}

void live_service::started(const std::shared_ptr<broadcast>& cast, const std::string& start) {
  stats_.add_live_bouts(1);
  cast->start(parse_utc(start));
  tv_.broadcast_started();
}

void live_service::adopt(const storage::bout_record& b) {
  if (!settings_.adopts_other_nodes || !b.broadcast_start || b.status != storage::bout_status::running) return;
  {
    std::scoped_lock lock(mutex_);
    if (stopped_ || live_.contains(b.id) || adopting_.contains(b.id)) return;
    if (static_cast<int>(live_.size() + adopting_.size()) >= settings_.max_live_bouts) {
      spdlog::warn("bout {}: not shown here, {} broadcasts are (--max-live-bouts)", b.id, live_.size());
      return;
    }
    adopting_.insert(b.id);
  }
  auto recorder = std::make_shared<tape_recorder>();
  replays_.rehearse(b, recorder, [this, b, recorder](bouts::replay_outcome out) {
    if (out.failure) {
      std::scoped_lock lock(mutex_);
      adopting_.erase(b.id);
      // Its viewers wait on: they get the result, or a replay, once it is stored.
      if (*out.failure != bouts::replay_failure::stopping) {
        spdlog::warn("bout {}: cannot play it to show it here: {}", b.id, out.message);
      }
      return;
    }
    adopted(b, std::make_shared<const frame_tape>(recorder->take()));
  });
}

void live_service::adopt_running() {
  if (!settings_.adopts_other_nodes) return;
  for (const auto& b : db_.read(storage::bouts::broadcasting, settings_.max_live_bouts)) adopt(b);
}

void live_service::adopted(const storage::bout_record& b, std::shared_ptr<const frame_tape> tape) {
  // Stored while it was being played: its viewers had their replay.
  const auto now = db_.read(storage::bouts::find, b.id);
  auto cast = make_cast(b, std::move(tape));
  {
    std::scoped_lock lock(mutex_);
    adopting_.erase(b.id);
    if (stopped_ || live_.contains(b.id) || !now || now->status != storage::bout_status::running) return;
    show_locked(cast);
  }
  spdlog::debug("bout {}: shown here from its start {}", b.id, *b.broadcast_start);
  started(cast, *b.broadcast_start);
}

void live_service::await_result(storage::row_id id) {
  auto timer = std::make_shared<boost::asio::steady_timer>(ioc_, std::chrono::seconds(1));
  timer->async_wait([this, id, timer](const boost::system::error_code& ec) {
    if (ec) return;
    {
      std::scoped_lock lock(mutex_);
      if (stopped_ || !live_.contains(id)) return;
    }
    std::optional<storage::bout_record> b;
    try {
      b = db_.read(storage::bouts::find, id);
    } catch (const std::exception& e) {
      spdlog::warn("bout {}: cannot look for its result: {}", id, e.what());
    }
    if (b && (b->status == storage::bout_status::done || b->status == storage::bout_status::failed)) {
      return on_stored(*b);
    }
    await_result(id);
  });
}

std::vector<std::pair<std::shared_ptr<viewer>, std::string>> live_service::take_waiters(
    storage::row_id id) {
  std::vector<std::pair<std::shared_ptr<viewer>, std::string>> out;
  auto [first, last] = waiting_.equal_range(id);
  for (auto it = first; it != last; ++it) {
    if (auto v = it->second.first.lock()) out.emplace_back(std::move(v), it->second.second);
  }
  waiting_.erase(first, last);
  return out;
}

void live_service::on_stored(const storage::bout_record& b) {
  std::shared_ptr<broadcast> cast;
  std::vector<std::pair<std::shared_ptr<viewer>, std::string>> waiters;
  {
    std::scoped_lock lock(mutex_);
    if (auto it = live_.find(b.id); it != live_.end()) {
      cast = it->second;
      live_.erase(it);
    }
    waiters = take_waiters(b.id);
  }
  if (!cast && waiters.empty()) return;
  const auto stored = db_.read(storage::bouts::find, b.id).value_or(b);
  if (cast) {
    stats_.add_live_bouts(-1);
    const auto id = b.id;
    cast->complete(bout_json(stored), [this, id] { tv_.broadcast_ended(id); });
  }
  for (auto& [v, channel] : waiters) {
    if (stored.status == storage::bout_status::done) {
      play_replay(stored, 1.0, v);
    } else {
      tell_failed(*v, stored);
    }
  }
}

std::optional<live_service::viewer_ticket> live_service::admit() {
  if (viewers_->fetch_add(1) >= settings_.max_viewers) {
    viewers_->fetch_sub(1);
    return std::nullopt;
  }
  stats_.add_viewers(1);
  // metrics outlives every session (it is built before the io_context).
  return viewer_ticket(nullptr, [count = viewers_, stats = &stats_](const void*) {
    count->fetch_sub(1);
    stats->add_viewers(-1);
  });
}

void live_service::await(storage::row_id id, std::shared_ptr<viewer> v, std::string channel) {
  std::scoped_lock lock(mutex_);
  if (auto it = live_.find(id); it != live_.end()) {
    it->second->attach(std::move(v), std::move(channel));
    return;
  }
  waiting_.emplace(id, std::make_pair(std::weak_ptr<viewer>(v), std::move(channel)));
}

void live_service::watch_bout(storage::row_id id, double speed, std::shared_ptr<viewer> v,
                              bool may_turn_live) {
  // Register first, read the state second: see the header comment.
  await(id, v, {});
  auto b = db_.read(storage::bouts::find, id);
  if (b && b->status == storage::bout_status::queued && !b->spec.live && may_turn_live) {
    if (!db_.write(storage::bouts::mark_live, id)) b = db_.read(storage::bouts::find, id);  // claimed meanwhile: read again
  }
  if (!b) return;
  // Started on another node before this one heard of it (or it missed the news).
  if (b->status == storage::bout_status::running && b->broadcast_start) adopt(*b);
  if (b->status == storage::bout_status::queued || b->status == storage::bout_status::running) {
    std::scoped_lock lock(mutex_);
    if (!live_.contains(id)) {
      // Still waiting (the waiter is ours to keep): say so.
      v->deliver(control_message(
          to_json_text({{"type", "waiting"}, {"bout", live_view(*b)}})));
    }
    return;
  }
  // Finished before we got here: if our waiter is still registered, take it
  // back and serve a replay; if on_stored took it, it is being served.
  bool ours = false;
  {
    std::scoped_lock lock(mutex_);
    auto [first, last] = waiting_.equal_range(id);
    for (auto it = first; it != last; ++it) {
      if (it->second.first.lock() == v) {
        waiting_.erase(it);
        ours = true;
        break;
      }
    }
  }
  if (!ours) return;
  if (b->status == storage::bout_status::done) return play_replay(*b, speed, v);
  tell_failed(*v, *b);
}

std::shared_ptr<broadcast> live_service::start_replay_locked(
    const storage::bout_record& b, double speed, std::shared_ptr<const frame_tape> tape) {
  broadcast_info info{b.id, b.spec.kind == storage::bout_kind::league, 0, bout_json(b), "replay", speed};
  // No last-frame step: the result is known, so it completes itself.
  auto cast = std::make_shared<broadcast>(ioc_.get_executor(), std::move(info), tape, nullptr);
  std::erase_if(replays_running_, [](const auto& e) { return e.second.expired(); });
  std::erase_if(replay_tapes_, [](const auto& e) { return e.second.expired(); });
  replays_running_[{b.id, speed}] = cast;
  replay_tapes_[b.id] = std::move(tape);
  return cast;
}

bool live_service::join_replay_locked(const storage::bout_record& b, double speed,
                                      const std::shared_ptr<viewer>& v) {
  if (auto it = replays_running_.find({b.id, speed}); it != replays_running_.end()) {
    if (auto cast = it->second.lock(); cast && cast->try_attach(v)) return true;
  }
  auto it = replay_tapes_.find(b.id);
  if (it == replay_tapes_.end()) return false;
  auto tape = it->second.lock();
  if (!tape) return false;
  auto cast = start_replay_locked(b, speed, std::move(tape));
  cast->attach(v);
  cast->start();
  return true;
}

void live_service::play_replay(const storage::bout_record& b, double speed,
                               std::shared_ptr<viewer> v) {
  {
    std::scoped_lock lock(mutex_);
    if (join_replay_locked(b, speed, v)) return;
  }
  replays_.fetch(b.id, [this, b, speed, v](bouts::replay_outcome out) {
    if (out.failure) {
      v->deliver(control_message(to_json_text(error_json("replay_unavailable", out.message))));
      return v->close(1011, "replay unavailable");
    }
    {
      // Another viewer's fetch may have built the tape meanwhile.
      std::scoped_lock lock(mutex_);
      if (join_replay_locked(b, speed, v)) return;
    }
    auto tape = frame_tape::from_replay_file(*out.bytes);
    if (!tape) {
      v->deliver(control_message(to_json_text(error_json("replay_unavailable", tape.error()))));
      return v->close(1011, "replay unavailable");
    }
    auto shared = std::make_shared<const frame_tape>(std::move(*tape));
    std::scoped_lock lock(mutex_);
    if (join_replay_locked(b, speed, v)) return;
    auto cast = start_replay_locked(b, speed, std::move(shared));
    cast->attach(v);
    cast->start();
  });
}

std::optional<int> live_service::viewers_of(storage::row_id id) const {
  std::scoped_lock lock(mutex_);
  if (auto it = live_.find(id); it != live_.end()) return it->second->viewers();
  return std::nullopt;
}

std::vector<std::shared_ptr<broadcast>> live_service::broadcasts() const {
  std::scoped_lock lock(mutex_);
  std::vector<std::shared_ptr<broadcast>> out;
  out.reserve(live_.size());
  for (const auto& [id, b] : live_) out.push_back(b);
  return out;
}

void live_service::stop() {
  std::map<storage::row_id, std::shared_ptr<broadcast>> casts;
  std::map<storage::row_id, finisher> finishers;
  std::multimap<storage::row_id, std::pair<std::weak_ptr<viewer>, std::string>> waiting;
  {
    std::scoped_lock lock(mutex_);
    stopped_ = true;
    casts.swap(live_);
    finishers.swap(finishers_);
    waiting.swap(waiting_);
  }
  for (auto& [id, cast] : casts) {
    cast->abort(1001, "the server is stopping");
    stats_.add_live_bouts(-1);
  }
  for (auto& [id, f] : finishers) {
    f.timer->cancel();
    f.finish();
  }
  for (auto& [id, w] : waiting) {
    if (auto v = w.first.lock()) v->close(1001, "the server is stopping");
  }
  tv_.stop();
}

}  // namespace soda::server::live
