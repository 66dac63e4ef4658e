// A bout record as JSON, for the relay's notifications (postgres_relay.hpp):
// the whole row, so a node that hears of a stored bout need not read it back
// (with N nodes, one bout stored would otherwise cost N - 1 reads of its
// row). Enums travel by their stored names and are parsed once here; a
// field missing, of the wrong type or naming no enum value refuses the whole
// record, and the receiver reads the row instead.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "storage/records.hpp"

namespace soda::server::events {

nlohmann::json bout_to_wire(const storage::bout_record& b);
std::optional<storage::bout_record> bout_from_wire(const nlohmann::json& j);

}  // namespace soda::server::events
