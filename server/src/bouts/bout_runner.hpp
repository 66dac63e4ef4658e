// Turning a stored bout into an engine call and the engine's result into what
// storage keeps. Pure functions over values, so the worker pool and the
// replay regeneration play a bout from its row in exactly the same way.
#pragma once

#include <string>
#include <string_view>

#include "bouts/model_cache.hpp"
#include "soda/bout.hpp"
#include "soda/frame_sink.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

// Bumped whenever the engine's results can change for the same inputs: a
// stored bout replays only on the engine version that played it.
inline constexpr std::string_view engine_version = "sodasumo-engine/1";

soda::bout_settings settings_for(const storage::bout_spec& spec, const cached_model& left,
                                 const cached_model& right);

storage::stored_result to_stored(const soda::bout_result& r);

// 16 lowercase hex digits.
std::string hash_hex(std::uint64_t h);

// Plays the bout described by `spec`.
soda::bout_result play(const storage::bout_spec& spec, const cached_model& left,
                       const cached_model& right, soda::frame_sink* sink = nullptr);

}  // namespace soda::server::bouts
