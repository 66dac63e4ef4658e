#include "events/postgres_relay.hpp"

#include <array>
#include <utility>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "events/bout_wire.hpp"
#include "storage/bouts.hpp"

namespace soda::server::events {
namespace {

using nlohmann::json;

// Each enum's wire names, in its declaration order.
constexpr std::array<std::string_view, 3> model_changes = {"uploaded", "retired", "natural_direction"};
constexpr std::array<std::string_view, 3> league_changes = {"created", "entered", "advanced"};
constexpr std::array<std::string_view, 2> ladder_changes = {"refit", "booked"};

template <class E, std::size_t N>
std::string_view wire(E value, const std::array<std::string_view, N>& names) {
  return names.at(static_cast<std::size_t>(value));
}

template <class E, std::size_t N>
std::optional<E> unwire(const json& j, const std::array<std::string_view, N>& names) {
  if (!j.is_string()) return std::nullopt;
  for (std::size_t i = 0; i < N; ++i) {
    if (j.get<std::string>() == names[i]) return static_cast<E>(i);
  }
  return std::nullopt;
}

std::optional<storage::row_id> id_of(const json& j) {
  if (!j.is_number_integer() || j.get<std::int64_t>() <= 0) return std::nullopt;
  return j.get<std::int64_t>();
}

// NOTIFY refuses payloads from 8000 bytes; a record that would not leave
// room goes as its id alone, and the receivers read the row.
constexpr std::size_t max_payload = 7500;

// The bout the notification names: its record when it came along, else as
// read from the database.
std::optional<storage::bout_record> bout_of(
    const json& j, storage::row_id id,
    const std::function<std::optional<storage::bout_record>(storage::row_id)>& find_bout) {
  if (const auto it = j.find("record"); it != j.end()) {
    if (auto b = bout_from_wire(*it); b && b->id == id) return b;
  }
  return find_bout(id);
}

}  // namespace

std::string encode(const event& e, const std::string& node) {
  json j{{"node", node}, {"event", name_of(e)}};
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bout_stored>) {
          j["bout"] = x.bout.id;
          j["match_completed"] = x.match_completed;
          j["record"] = bout_to_wire(x.bout);
        } else if constexpr (std::is_same_v<T, broadcast_started>) {
          j["bout"] = x.bout.id;
          j["record"] = bout_to_wire(x.bout);
        } else if constexpr (std::is_same_v<T, bouts_queued>) {
          j["count"] = x.count;
        } else if constexpr (std::is_same_v<T, model_changed>) {
          j["model"] = x.model_id;
          j["change"] = wire(x.change, model_changes);
        } else if constexpr (std::is_same_v<T, league_changed>) {
          j["league"] = x.league_id ? json(*x.league_id) : json(nullptr);
          j["change"] = wire(x.change, league_changes);
        } else {
          static_assert(std::is_same_v<T, ladder_changed>, "every event has a wire form");
          j["change"] = wire(x.change, ladder_changes);
        }
      },
      e);
  auto text = j.dump();
  if (text.size() > max_payload && j.contains("record")) {
    j.erase("record");
    text = j.dump();
  }
  return text;
}

std::optional<relayed> decode(const std::string& payload,
                              const std::function<std::optional<storage::bout_record>(storage::row_id)>& find_bout) {
  const json j = json::parse(payload, nullptr, false);
  if (!j.is_object() || !j.contains("node") || !j["node"].is_string() || !j.contains("event") ||
      !j["event"].is_string()) {
    return std::nullopt;
  }
  relayed out{j["node"].get<std::string>(), bouts_queued{}};
  const auto kind = j["event"].get<std::string>();
  if (kind == "bout_stored") {
    const auto id = id_of(j.value("bout", json()));
    if (!id || !j.value("match_completed", json()).is_boolean()) return std::nullopt;
    auto bout = bout_of(j, *id, find_bout);
    if (!bout) return std::nullopt;
    out.what = bout_stored{std::move(*bout), j["match_completed"].get<bool>()};
  } else if (kind == "broadcast_started") {
    const auto id = id_of(j.value("bout", json()));
    if (!id) return std::nullopt;
    auto bout = bout_of(j, *id, find_bout);
    // Stored before it was told, so a bout without a start is not this event.
    if (!bout || !bout->broadcast_start) return std::nullopt;
    out.what = broadcast_started{std::move(*bout)};
  } else if (kind == "bouts_queued") {
    const auto count = j.value("count", json());
    if (!count.is_number_integer() || count.get<int>() < 1) return std::nullopt;
    out.what = bouts_queued{count.get<int>()};
  } else if (kind == "model_changed") {
    const auto id = id_of(j.value("model", json()));
    const auto change = unwire<model_change>(j.value("change", json()), model_changes);
    if (!id || !change) return std::nullopt;
    out.what = model_changed{*id, *change};
  } else if (kind == "league_changed") {
    const auto league = j.value("league", json());
    const auto change = unwire<league_change>(j.value("change", json()), league_changes);
    if (!change || !(league.is_null() || id_of(league))) return std::nullopt;
    out.what = league_changed{league.is_null() ? std::nullopt : id_of(league), *change};
  } else if (kind == "ladder_changed") {
    const auto change = unwire<ladder_change>(j.value("change", json()), ladder_changes);
    if (!change) return std::nullopt;
    out.what = ladder_changed{*change};
  } else {
    return std::nullopt;
  }
  return out;
}

postgres_relay::postgres_relay(storage::database& db, bus& events, std::string url, std::string node,
                               std::size_t max_queued)
    : db_(db), events_(events), url_(std::move(url)), node_(std::move(node)), max_queued_(max_queued) {
  channel_ = "soda_events." + db_.read([](storage::sql::transaction& t) {
    return t.run("SELECT current_schema()").front().text(0);
  });
  events_.subscribe_all([this](const event& e, origin from) {
    if (from != origin::this_node) return;  // relayed once, never on again
    auto payload = encode(e, node_);
    {
      std::scoped_lock lock(mutex_);
      if (stopping_ && !sender_.joinable()) return;
      if (queue_.size() >= max_queued_) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back(std::move(payload));
    }
    cv_.notify_all();
  });
}

postgres_relay::~postgres_relay() { stop(); }

void postgres_relay::start() {
  sender_ = std::thread([this] { send_loop(); });
  listener_ = std::thread([this] { listen_loop(); });
}

void postgres_relay::stop() {
  {
    std::scoped_lock lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    if (listening_) listening_->interrupt();
  }
  cv_.notify_all();
  if (sender_.joinable()) sender_.join();
  if (listener_.joinable()) listener_.join();
}

void postgres_relay::send_loop() {
  std::unique_ptr<storage::sql::connection> session;
  auto last_drop_warning = std::chrono::steady_clock::time_point{};
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and all sent
    if (dropped_ > 0 && std::chrono::steady_clock::now() - last_drop_warning > std::chrono::minutes(1)) {
      spdlog::warn("relay: {} events were not sent to other nodes (the queue was full)", dropped_);
      dropped_ = 0;
      last_drop_warning = std::chrono::steady_clock::now();
    }
    std::string payload = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      if (!session) session = db_.open_session();
      const storage::sql::value params[] = {channel_, payload};
      session->run("SELECT pg_notify(?, ?)", params);
    } catch (const std::exception& e) {
      // This event is lost to the other nodes (their polls cover it); the
      // next one opens a new session.
      spdlog::warn("relay: cannot notify other nodes: {}", e.what());
      session.reset();
    }
    lock.lock();
  }
}

void postgres_relay::listen_loop() {
  const auto find_bout = [this](storage::row_id id) { return db_.read(storage::bouts::find, id); };
  bool reconnecting = false;
  while (true) {
    {
      std::scoped_lock lock(mutex_);
      if (stopping_) return;
    }
    try {
      storage::sql::postgres_listener listener(url_);
      listener.listen(channel_);
      {
        std::scoped_lock lock(mutex_);
        if (stopping_) return;
        listening_ = &listener;
      }
      if (reconnecting) {
        spdlog::info("relay: listening again; caches refresh, since what was missed is unknown");
        events_.publish(ladder_changed{ladder_change::refit}, origin::another_node);
        events_.publish(bouts_queued{1}, origin::another_node);
      }
      struct unlisten {
        postgres_relay& r;
        ~unlisten() {
          std::scoped_lock lock(r.mutex_);
          r.listening_ = nullptr;
        }
      } on_exit{*this};
      while (true) {
        const auto n = listener.wait(std::chrono::seconds(1));
        {
          std::scoped_lock lock(mutex_);
          if (stopping_) return;
        }
        if (!n) continue;
        const auto r = decode(n->payload, find_bout);
        if (!r) {
          spdlog::warn("relay: a notification that is not an event: {}", n->payload.substr(0, 200));
          continue;
        }
        if (r->node == node_) continue;
        spdlog::trace("relay: {} from {}", name_of(r->what), r->node);
        events_.publish(r->what, origin::another_node);
      }
    } catch (const std::exception& e) {
      spdlog::warn("relay: the listening session failed ({}); trying again in 1 s", e.what());
      reconnecting = true;
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
}

}  // namespace soda::server::events
