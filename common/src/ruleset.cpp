#include "soda/ruleset.hpp"

namespace soda {

std::optional<ruleset> parse_ruleset(std::string_view name) {
  if (name == "classic") return ruleset::classic;
  if (name == "arena") return ruleset::arena;
  return std::nullopt;
}

std::string_view to_string(ruleset r) {
  switch (r) {
    case ruleset::classic:
      return "classic";
    case ruleset::arena:
      return "arena";
  }
  return "?";
}

}  // namespace soda
