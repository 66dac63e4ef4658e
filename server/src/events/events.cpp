#include "events/events.hpp"

#include <array>

namespace soda::server::events {

std::string_view name_of(const event& e) {
  static constexpr std::array<std::string_view, std::variant_size_v<event>> names = {
      "bout_stored", "bouts_queued", "model_changed", "league_changed", "ladder_changed",
      "broadcast_started"};
  return names[e.index()];
}

}  // namespace soda::server::events
