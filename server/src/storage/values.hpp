// Parameters for the table modules' statements: optional values as NULL,
// booleans as 0/1, enums as their stored text (connection.hpp's subset).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "storage/kinds.hpp"
#include "storage/records.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage {

inline sql::value nullable(const std::optional<std::int64_t>& v) {
  return v ? sql::value(*v) : sql::value();
}
inline sql::value nullable(const std::optional<int>& v) {
  return v ? sql::value(std::int64_t{*v}) : sql::value();
}
inline sql::value nullable(const std::optional<double>& v) { return v ? sql::value(*v) : sql::value(); }
inline sql::value nullable(const std::optional<std::string>& v) {
  return v ? sql::value(*v) : sql::value();
}
inline sql::value flag(bool b) { return std::int64_t{b ? 1 : 0}; }
inline sql::value text(std::string_view s) { return std::string(s); }
template <class E>
sql::value name(E e) {
  using soda::to_string;
  using storage::to_string;
  return std::string(to_string(e));
}

// A statement's text joined from literals at compile time (a shared SELECT
// and its WHERE clause): no allocation per call, and GCC 12's false
// -Warray-bounds on std::string concatenation at -O2 never fires.
template <std::size_t... N>
struct joined_sql {
  std::array<char, (N + ...) - sizeof...(N) + 1> text{};
  constexpr operator std::string_view() const { return {text.data(), text.size() - 1}; }
};
template <std::size_t... N>
constexpr joined_sql<N...> join(const char (&... parts)[N]) {
  joined_sql<N...> out;
  std::size_t at = 0;
  ((std::copy_n(parts, N - 1, out.text.begin() + static_cast<std::ptrdiff_t>(at)), at += N - 1), ...);
  return out;
}

}  // namespace soda::server::storage
