// The rule sets a bout can be played under.
#pragma once

#include <optional>
#include <string_view>

namespace soda {

enum class ruleset {
  classic,  // the 2008 SodaSumo engine, reproduced with its quirks
  arena,    // classic model physics with fair, momentum-conserving collisions
};

std::optional<ruleset> parse_ruleset(std::string_view name);
std::string_view to_string(ruleset r);

}  // namespace soda
