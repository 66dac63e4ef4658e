// Reading and writing SodaConstructor v2 XML (com.sodaplay.soda.constructor2).
// No I/O: callers hand over the file's bytes and get text back.
#pragma once

#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "soda/limits.hpp"
#include "soda/model.hpp"

namespace soda {

// Why a file was refused. `where` locates it: "line 12", "Spring#7", ...
struct load_error {
  std::string where;
  std::string message;
  std::string to_string() const { return where.empty() ? message : where + ": " + message; }
};

tl::expected<model, load_error> load_model(std::string_view xml,
                                           const model_limits& limits = default_limits);

// Writes a file that SodaConstructor and load_model both read. Doubles are written
// in shortest round-trip form, so load_model(export_model(m)) == m exactly.
std::string export_model(const model& m);

}  // namespace soda
